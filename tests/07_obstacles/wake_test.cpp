// The wake's measurement (chapters/07_obstacles/wake.h) on signals whose frequency is known: a
// sine after a start-up of another tone, about a non-zero mean, sampled at a step that does not
// divide its period; the Reynolds numbers against the numbers worked by hand; the probe behind
// the cylinder and the velocity across its motion on a field whose value is known everywhere;
// Williamson's fit against the validation notes' table; and the street the book shows, the
// probe's record checked in from a run too long for the tests (book/measured/07-street.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app/scene.h"
#include "gl/paths.h"
#include "obstacles_cpu.h"
#include "support/csv.h"
#include "wake.h"

namespace {

const double kPi = std::acos(-1.0);

// A probe's record: a start-up (a slower tone, larger) until tStart, then the street's tone f,
// both about the mean `offset`; sampled every dt from t = 0.013 (no sample on a crossing).
wake::Signal shedding(double f, double tStart, double offset, double dt, double tEnd) {
  wake::Signal s;
  for (double t = 0.013; t < tEnd; t += dt)
    s.add(t, offset + (t < tStart ? 3 * std::sin(2 * kPi * 0.31 * f * t) : 0.4 * std::sin(2 * kPi * f * t + 0.7)));
  return s;
}

}  // namespace

TEST(Wake, CrossingsGiveTheFrequencyOfASine) {
  const double f = 3.7;  // Hz; 12 periods after the start-up
  const wake::Signal s = wake::afterStart(shedding(f, 2.0, 0.25, 0.0071, 2.0 + 12 / f), 2.0);
  // The mean is taken away: the record swings about zero.
  double mean = 0;
  for (double v : s.value) mean += v;
  EXPECT_NEAR(mean / double(s.value.size()), 0, 1e-12);
  // Two crossings a period; each at a zero of the sine, to the linear interpolation's error
  // (the curvature over one sample: (2 pi f dt)^2 / 8 of a period at most).
  const std::vector<double> at = wake::zeroCrossings(s);
  ASSERT_GE(at.size(), 22u);
  ASSERT_LE(at.size(), 25u);
  for (size_t k = 1; k < at.size(); ++k) EXPECT_NEAR(at[k] - at[k - 1], 0.5 / f, 0.02 / f) << "crossing " << k;
  EXPECT_NEAR(wake::crossingFrequency(s), f, 0.01 * f);
}

TEST(Wake, SpectralPeakGivesTheFrequencyOfASine) {
  const double f = 3.7;
  const wake::Signal s = wake::afterStart(shedding(f, 2.0, 0.25, 0.0071, 2.0 + 12 / f), 2.0);
  // The grid of frequencies is (10 - 0.5) / 999 Hz apart; the window's peak is the tone's.
  EXPECT_NEAR(wake::spectralPeak(s, 0.5, 10, 1000), f, 0.01 * f);
  // With the start-up left in, its larger, slower tone is the peak: afterStart is what removes it.
  const wake::Signal all = wake::afterStart(shedding(f, 2.0, 0.25, 0.0071, 2.0 + 12 / f), 0);
  EXPECT_LT(std::abs(wake::spectralPeak(all, 0.5, 10, 1000) - 0.31 * f), 0.3 * f);
}

TEST(Wake, TooFewCrossingsReadNoFrequency) {
  // Half a period: one crossing, no period to measure (a wake that does not shed).
  const wake::Signal s = wake::afterStart(shedding(1.0, 0, 0, 0.01, 0.6), 0);
  EXPECT_EQ(wake::crossingFrequency(s), 0);
  EXPECT_EQ(wake::strouhal(0.5, 0.1, 0.25), 0.2);
}

TEST(Wake, ReynoldsAddsTheFetchsViscosity) {
  // U = 0.1, D = 0.0625, nu = 1e-4, dx = 1/256, dt = 0.005: C = U dt/dx = 0.128,
  // nu_fetch = U dx (1 - C)/2 = 1.703125e-4.
  const wake::Reynolds re = wake::reynolds(0.1, 0.0625, 1e-4, 1.0 / 256, 0.005, false);
  EXPECT_NEAR(re.physical, 62.5, 1e-9);
  EXPECT_NEAR(re.effective, 0.1 * 0.0625 / (1e-4 + 1.703125e-4), 1e-9);
  // The cubic fetch: no numerical viscosity counted.
  const wake::Reynolds cubic = wake::reynolds(0.1, 0.0625, 1e-4, 1.0 / 256, 0.005, true);
  EXPECT_NEAR(cubic.effective, cubic.physical, 1e-9);
}

TEST(Wake, ProbeRidesBehindAndReadsAcross) {
  // Moving towards -x: behind is +x.
  const wake::Vec2 p = wake::probePoint({0.6f, 0.5f}, {-0.2f, 0}, 0.15);
  EXPECT_NEAR(p.x, 0.75, 1e-6);
  EXPECT_NEAR(p.y, 0.5, 1e-6);
  // A field linear in x and y, which bilinear interpolation reproduces: u = x, v = 2 y + x.
  const int n = 32;
  advection::Velocity u{sf::cpu::Grid(n, n), sf::cpu::Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
      u.u(j, i) = x;
      u.v(j, i) = 2 * y + x;
    }
  // Across the motion -x is -y: (-v_y, v_x)/|v| = (0, -1), so the reading is -v(p).
  EXPECT_NEAR(wake::transverseVelocity(u, p, {-0.2f, 0}), -(2 * 0.5 + 0.75), 1e-5);
  // Across +y is -x: the reading is -u(p).
  EXPECT_NEAR(wake::transverseVelocity(u, p, {0, 0.3f}), -0.75, 1e-5);
}

TEST(Wake, WilliamsonsFitIsTheValidationNotesTable) {
  // book/reference/validation.md's table, to its three digits.
  EXPECT_NEAR(wake::williamson1988(50), 0.123, 5e-4);
  EXPECT_NEAR(wake::williamson1988(100), 0.164, 5e-4);
  EXPECT_NEAR(wake::williamson1988(150), 0.183, 5e-4);
}

// The measurement the book shows (book/measured/07-street.csv, the full benchmark's cylinder row
// on the default scene): the wake sheds, and at the laminar curve's frequency. Read again here
// from the record with the scene's own D, U and nu: at least 8 crossings after the start-up (the
// run: 10), and St within 10 % of Williamson's fit at U D / nu (the run: 0.166 against 0.164;
// the validation notes expect 10-20 % from a coarse grid in a closed box). It fails when the record
// shows no street, when it is not the default scene's (another D or U moves St), or when the
// record was cut short.
TEST(Wake, TheBooksStreetShedsOnTheLaminarCurve) {
  const sf::test::Csv record = sf::test::readCsv(sf::sourceRoot() / "book/measured/07-street.csv");
  const std::vector<double> t = record.numbers("t"), v = record.numbers("transverse_velocity"), in = record.numbers("measured");
  wake::Signal measured;
  for (size_t k = 0; k < t.size(); ++k)
    if (in[k] == 1) measured.add(t[k], v[k]);
  ASSERT_GT(measured.t.size(), 100u) << "the record has no measured part";
  const wake::Signal centred = wake::afterStart(measured, measured.t.front());

  const sf::app::Scene scene = sf::app::Scene::load(sf::sourceRoot() / "chapters/07_obstacles/scenes/smoke_past_cylinder.toml");
  const std::vector<obstacles::Shape> shapes = obstacles::readObstacles(scene, 256);
  ASSERT_EQ(shapes.size(), 1u);
  const obstacles::Shape& cylinder = shapes[0];
  const obstacles::Vec2 velocity = obstacles::velocityAt(cylinder, 0);
  const double d = 2 * cylinder.radius, u = std::hypot(velocity.x, velocity.y);
  const double re = u * d / scene.table()["params"]["nu"].value_or(0.0);
  const double st = wake::strouhal(wake::crossingFrequency(centred), d, u);
  const size_t crossings = wake::zeroCrossings(centred).size();
  std::printf("the book's street: %zu crossings, St %.4f at Re %.1f (Williamson %.4f)\n", crossings, st, re, wake::williamson1988(re));
  EXPECT_GE(crossings, 8u) << "the record should show the street shedding for several periods";
  EXPECT_NEAR(st, wake::williamson1988(re), 0.1 * wake::williamson1988(re)) << "the street's Strouhal number at Re " << re;
  // The record ends where the scene's turn does (a record cut short would read fewer periods).
  EXPECT_NEAR(t.back(), cylinder.period, 0.01 * cylinder.period);
}
