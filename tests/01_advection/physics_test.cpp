// Chapter 01 against answers that do not come from its code: the flows of their papers, the
// closed-form departure point of a rotation and the midpoint rule's h^3 error per step, the dye a
// quarter turn on, the convergence order of each scheme, the limiter's local bound, exact
// transport of linear fields, and the value the clamped wall implies. The CPU twin
// (advection_test.cpp) checks that the GPU does what the CPU does; these check the physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "advection.h"
#include "support/gl_environment.h"
#include "support/grids.h"
#include "support/moments.h"
#include "support/solver_fixture.h"

using namespace advection;
using sf::cpu::Grid;

namespace {

constexpr double kPi = 3.141592653589793;

using Fixture = sf::test::ChapterFixture<Advection, declareParameters>;

using sf::test::sampled;

std::vector<Grid> velocityOf(Advection& sim) {
  return sf::cpu::splitChannels(sim.velocity().download(), sim.width(), sim.height(), 2);
}

// LeVeque 1996's stream function; the velocity is (dpsi/dy, -dpsi/dx), taken here by central
// differences in double (truncation ~1e-12, rounding ~1e-10: nothing beside fp32).
double psi(double x, double y) { return std::pow(std::sin(kPi * x) * std::sin(kPi * y), 2) / kPi; }
void vortex(double x, double y, double* u, double* v) {
  const double e = 1e-6;
  *u = (psi(x, y + e) - psi(x, y - e)) / (2 * e);
  *v = -(psi(x + e, y) - psi(x - e, y)) / (2 * e);
}

// A Gaussian of width sigma centred at (cx, cy).
double gaussian(double x, double y, double cx, double cy, double sigma) {
  return std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * sigma * sigma));
}

}  // namespace

// ---- the velocity pass: each flow as its formula says -----------------------------------------

// At a handful of cells (centres (i + 1/2)/n), the texture against the flow written from its
// definition: translation the parameters; rotation counter-clockwise about the centre at
// omega = 2 pi / T; LeVeque's vortex from its stream function; the deformation the vortex times
// cos(pi t / T) at the middle of the step (so it runs backwards after T/2). fp32 sin/cos and
// products of speeds up to 2.2: a few ulps (measured 1.6e-7), 2e-6. A rotation the wrong way,
// the stream function's other sign or a swapped axis is off by O(1).
TEST(FlowPhysics, VelocityPassIsTheClosedFormFlow) {
  const int n = 64;
  const int cells[][2] = {{5, 40}, {32, 10}, {48, 32}, {50, 50}, {63, 0}, {20, 33}, {0, 63}};
  auto check = [&](Advection& sim, const std::string& what, auto flow) {
    const auto vel = velocityOf(sim);
    for (const auto& c : cells) {
      double u = 0, v = 0;
      flow((c[0] + 0.5) / n, (c[1] + 0.5) / n, &u, &v);
      EXPECT_NEAR(vel[0](c[1], c[0]), u, 2e-6) << what << " u at cell (" << c[0] << ", " << c[1] << ")";
      EXPECT_NEAR(vel[1](c[1], c[0]), v, 2e-6) << what << " v at cell (" << c[0] << ", " << c[1] << ")";
    }
  };
  {
    Fixture f({"flow=translation", "translation_u=0.3", "translation_v=-0.7"});
    auto sim = f.make();
    sim->step();
    check(*sim, "translation", [](double, double, double* u, double* v) { *u = 0.3, *v = -0.7; });
  }
  {
    Fixture f({"flow=rotation", "period=2"});
    auto sim = f.make();
    sim->step();
    const double omega = 2 * kPi / 2;
    // Counter-clockwise: right of the centre the fluid moves up, above it to the left.
    check(*sim, "rotation", [&](double x, double y, double* u, double* v) { *u = -omega * (y - 0.5), *v = omega * (x - 0.5); });
    EXPECT_GT(velocityOf(*sim)[1](32, 48), 0.5f) << "right of the centre the rotation goes up";
  }
  {
    Fixture f({"flow=vortex", "period=2"});
    auto sim = f.make();
    sim->step();
    check(*sim, "vortex", vortex);
  }
  {
    // Every step of one period: the texture holds the flow at the step's middle time.
    Fixture f({"flow=deformation", "period=2", "cfl=4"});  // 32 steps
    auto sim = f.make();
    const int steps = sim->stepsPerPeriod();
    std::vector<Grid> first, last;
    for (int s = 1; s <= steps; ++s) {
      sim->step();
      const double t = sim->time() - 0.5 * sim->dt();
      check(*sim, "deformation at t = " + std::to_string(t), [&](double x, double y, double* u, double* v) {
        vortex(x, y, u, v);
        *u *= std::cos(kPi * t / 2), *v *= std::cos(kPi * t / 2);
      });
      if (s == 1) first = velocityOf(*sim);
      if (s == steps) last = velocityOf(*sim);
    }
    // The first step's middle is dt/2 after 0, the last one's dt/2 before T: cos(pi t/T) is
    // odd about T/2, so the whole field is reversed (to the same few ulps).
    EXPECT_LT((first[0] + last[0]).abs().maxCoeff(), 2e-6f) << "the flow reverses about T/2";
    EXPECT_LT((first[1] + last[1]).abs().maxCoeff(), 2e-6f) << "the flow reverses about T/2";
  }
}

// ---- semi-Lagrangian: the backtrace -----------------------------------------------------------

// One step of a coordinate field (dye = x, then dye = y) reads, at each cell, the coordinate of
// its departure point: bilinear sampling reproduces a linear field exactly, and the rotation's
// velocity is linear too, so nothing but the backtrace is measured. The exact departure point
// of a solid rotation by theta = omega dt is the cell centre turned by -theta about the centre.
// The midpoint rule's error is theta^3/6 r per step (from sin theta = theta - theta^3/6 ...),
// Euler's theta^2/2 r: halving dt divides the first by 8, the second by 4. A backtrace that
// turns the wrong way is off by 2 theta r.
TEST(SemiLagrangianPhysics, RotationBacktraceHasTheMidpointRulesThirdOrderError) {
  const int n = 64;
  std::vector<double> thetas, errors;
  for (const char* cfl : {"cfl=8", "cfl=4", "cfl=2"}) {
    Fixture f({"scheme=semi-lagrangian", "flow=rotation", cfl});  // T = 2 pi: omega = 1
    auto sim = f.make();
    const double theta = sim->dt() * 2 * kPi / f.params.number("period");
    sim->dye().upload(sampled(n, [](double x, double) { return x; }));
    sim->step();
    const Grid fromX = sim->dye().downloadChannel(0);
    sim->dye().upload(sampled(n, [](double, double y) { return y; }));
    sim->step();
    const Grid fromY = sim->dye().downloadChannel(0);
    // The largest error per unit radius, over cells between 0.1 and 0.3 from the centre: their
    // departure points stay well inside the grid, and fp32 positions (~1e-7) are < 1 % of the
    // smallest error measured here (theta^3/6 r = 1.5e-5 r at cfl 2).
    double worst = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, r = std::hypot(x, y);
        if (r < 0.1 || r > 0.3) continue;
        const double x0 = std::cos(theta) * x + std::sin(theta) * y, y0 = -std::sin(theta) * x + std::cos(theta) * y;
        worst = std::max(worst, std::hypot(fromX(j, i) - 0.5 - x0, fromY(j, i) - 0.5 - y0) / r);
      }
    thetas.push_back(theta), errors.push_back(worst);
    // The midpoint rule's error is theta^3/6 r to within theta^2/16 relative; 5 % leaves room
    // for the fp32 positions at the smallest theta (measured 0.03 %, 0.06 %, 1.2 %).
    EXPECT_NEAR(worst, std::pow(theta, 3) / 6, 0.05 * std::pow(theta, 3) / 6) << cfl << ", theta " << theta;
  }
  for (size_t k = 1; k < thetas.size(); ++k) {
    const double order = std::log(errors[k - 1] / errors[k]) / std::log(thetas[k - 1] / thetas[k]);
    // Local order 3 (global 2); Euler's is 2. 2.7 to 3.3: fp32 and the next term move it by
    // < 0.1 (measured 2.999, 2.984).
    EXPECT_NEAR(order, 3.0, 0.3) << "error per step ~ dt^order between theta " << thetas[k - 1] << " and " << thetas[k];
  }
}

// ---- every scheme: a quarter turn, and the order of convergence --------------------------------

namespace {

struct QuarterTurn {
  double l2 = 0;          // sqrt(sum (dye - exact)^2 dx^2)
  double relative = 0;    // l2 / ||exact||
  sf::test::Moments dye;  // of the result
  double cx = 0, cy = 0;  // where the exact bump is
};

// A Gaussian of width 0.07 starting at (0.5, 0.7), turned for the whole steps nearest a
// `fraction` of the period at cfl 1, against the same Gaussian turned counter-clockwise by the
// angle 2 pi t/T about the centre. It stays 4.3 widths from every wall (tails below 1e-4).
QuarterTurn turn(const std::string& scheme, int n, bool limiter, double fraction) {
  Fixture f({"scheme=" + scheme, "flow=rotation", "cfl=1", "resolution=" + std::to_string(n),
             std::string("limiter=") + (limiter ? "true" : "false")});
  auto sim = f.make();
  const double sigma = 0.07, r = 0.2;
  sim->dye().upload(sampled(n, [&](double x, double y) { return gaussian(x, y, 0.5, 0.5 + r, sigma); }));
  const int steps = int(std::lround(sim->stepsPerPeriod() * fraction));
  for (int s = 0; s < steps; ++s) sim->step();
  const double angle = 2 * kPi * sim->time() / f.params.number("period");
  QuarterTurn q;
  q.cx = 0.5 - r * std::sin(angle), q.cy = 0.5 + r * std::cos(angle);
  const Grid exact = sampled(n, [&](double x, double y) { return gaussian(x, y, q.cx, q.cy, sigma); });
  const Grid dye = sim->dye().downloadChannel(0);
  q.l2 = std::sqrt((dye - exact).square().cast<double>().sum()) / n;
  q.relative = q.l2 / (std::sqrt(exact.square().cast<double>().sum()) / n);
  q.dye = sf::test::moments(dye);
  return q;
}

}  // namespace

// Every scheme, limiter on as a user runs it, on 64^2 (70 steps): the dye is where the exact
// solution is, and looks like it. Turned the wrong way it would be at (0.7, 0.5), 26 cells off,
// with a relative L2 error of sqrt 2.
TEST(AdvectionPhysics, QuarterTurnLandsOnTheExactlyRotatedBump) {
  // Measured relative L2 errors 0.26, 0.049, 0.022: bounds half as large again.
  const std::map<std::string, double> bound = {{"semi-lagrangian", 0.4}, {"maccormack", 0.075}, {"bfecc", 0.035}};
  for (const auto& [scheme, most] : bound) {
    const QuarterTurn q = turn(scheme, 64, true, 0.25);
    // The centre of mass: bilinear blur is symmetric and the backtrace lags by 70 theta^3/6 r
    // = 0.002 cell over the quarter turn (measured <= 0.01 cell): a tenth of a cell.
    EXPECT_NEAR(q.dye.x, q.cx, 0.1 / 64) << scheme;
    EXPECT_NEAR(q.dye.y, q.cy, 0.1 / 64) << scheme;
    EXPECT_LT(q.relative, most) << scheme;
    // Far from the walls each scheme carries the mass 2 pi sigma^2 nearly unchanged (the
    // limiter and the interpolation are not exactly conservative: measured <= 0.14 %; 0.5 %).
    EXPECT_NEAR(q.dye.mass, 2 * kPi * 0.07 * 0.07, 0.005 * 2 * kPi * 0.07 * 0.07) << scheme;
  }
}

// Halving dx and dt together (cfl fixed) on the smooth bump, over an eighth of a turn: semi-
// Lagrangian is first order at a fixed cfl (an O(dx^2) interpolation error in each of O(1/dx)
// steps), so its error halves; MacCormack and BFECC cancel the leading error and are second
// order, so theirs drops ~4x. Measured 32^2 -> 64^2: 1.70, 3.69, 4.34 (and 1.82, 3.93, 4.18 from
// 64^2 to 128^2, too slow for the suite). The limiter is off: at the smooth maximum it clips the
// correction and costs some order.
TEST(AdvectionPhysics, CorrectedSchemesConvergeAtSecondOrder) {
  std::map<std::string, double> ratio;
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"}) {
    const double coarse = turn(scheme, 32, false, 0.125).l2, fine = turn(scheme, 64, false, 0.125).l2;
    ratio[scheme] = coarse / fine;
    std::printf("eighth of a turn, %s: L2 %.3g on 32^2, %.3g on 64^2, ratio %.2f\n", scheme, coarse, fine, ratio[scheme]);
  }
  // 2.9 separates orders 1 and 2 (ratios 2 and 4) with room for the pre-asymptotic drift seen.
  EXPECT_GT(ratio["semi-lagrangian"], 1.4) << "first order";
  EXPECT_LT(ratio["semi-lagrangian"], 2.9) << "first order";
  EXPECT_GT(ratio["maccormack"], 2.9) << "second order";
  EXPECT_GT(ratio["bfecc"], 2.9) << "second order";
}

// ---- the limiter, exact linear transport and the walls, on a translation -----------------------

namespace {

// Translation (0.5, 0.25) over T = 1 on 64^2 at cfl 1: 36 steps, each moving the dye by
// (0.889, 0.444) cells. The backtrace of a uniform flow is exact: every cell's departure point is
// its centre minus that shift, in closed form.
Fixture translation(const std::string& scheme, bool limiter) {
  return Fixture({"scheme=" + scheme, "flow=translation", "translation_u=0.5", "translation_v=0.25", "period=1", "cfl=1",
                  std::string("limiter=") + (limiter ? "true" : "false")});
}

}  // namespace

// With the limiter each corrected value lies within the smallest and largest of the four cells
// around its departure point: those at floor(i - shift) and the next, clamped at the walls. On
// random dye the unlimited correction leaves that range often.
TEST(AdvectionPhysics, LimiterKeepsEachValueWithinTheFourCellsAtItsDeparture) {
  const int n = 64;
  const Grid start = (Grid::Random(n, n) + 1.0f) * 0.5f;
  for (const char* scheme : {"maccormack", "bfecc"})
    for (bool limiter : {true, false}) {
      Fixture f = translation(scheme, limiter);
      auto sim = f.make();
      const double sx = 0.5 * sim->dt() * n, sy = 0.25 * sim->dt() * n;  // cells per step
      sim->dye().upload(start);
      sim->step();
      const Grid u = sim->dye().downloadChannel(0);
      long outside = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int i0 = int(std::floor(i - sx)), j0 = int(std::floor(j - sy));
          float lo = 1e30f, hi = -1e30f;
          for (int dj = 0; dj < 2; ++dj)
            for (int di = 0; di < 2; ++di) {
              const float s = start(std::clamp(j0 + dj, 0, n - 1), std::clamp(i0 + di, 0, n - 1));
              lo = std::min(lo, s), hi = std::max(hi, s);
            }
          // The limiter returns clamp(value, lo, hi) of these very fp32 values: exact bounds.
          outside += u(j, i) < lo || u(j, i) > hi;
        }
      if (limiter)
        EXPECT_EQ(outside, 0) << scheme << ": cells outside the range of their departure cells";
      else
        EXPECT_GT(outside, n * n / 100) << scheme << " unlimited: the correction does overshoot on noise";  // measured 5 %
    }
}

// A linear field is transported exactly by bilinear sampling and an exact backtrace, so the
// backward step returns phi_n exactly and the correction vanishes: MacCormack and BFECC (limiter
// off, and on) move it by exactly u t, away from the cells the walls reach (the clamped edge is
// not linear; 5 steps spread its influence a few cells a step, 16 cells of margin).
TEST(AdvectionPhysics, CorrectedSchemesCarryALinearFieldExactly) {
  const int n = 64, steps = 5, margin = 16;
  for (const char* scheme : {"maccormack", "bfecc"})
    for (bool limiter : {false, true}) {
      Fixture f = translation(scheme, limiter);
      auto sim = f.make();
      sim->dye().upload(sampled(n, [](double x, double y) { return 0.6 * x + 0.3 * y; }));
      for (int s = 0; s < steps; ++s) sim->step();
      const double t = sim->time();
      const Grid u = sim->dye().downloadChannel(0);
      const Grid exact = sampled(n, [&](double x, double y) { return 0.6 * (x - 0.5 * t) + 0.3 * (y - 0.25 * t); });
      // Values below 1, each step a few fp32 roundings (measured 9e-8 after 5 steps): 1e-6.
      // A backward step that goes the wrong way makes the correction a whole shift: 6e-3 off.
      const float err = (u - exact).block(margin, margin, n - 2 * margin, n - 2 * margin).abs().maxCoeff();
      EXPECT_LT(err, 1e-6f) << scheme << (limiter ? " limited" : " unlimited");
    }
}

// Dye beyond a wall is the edge cell's dye. For a linear field that is the same as reading it at
// the departure point clamped to the span of the cell centres [dx/2, 1 - dx/2]: a zero value
// beyond the wall, or the far side's (periodic), gives something else at the upstream edge cell.
// One semi-Lagrangian step of a gradient that touches all four walls, the flow towards each wall
// in turn; 46 steps a period at cfl 0.7, so the dye moves 0.696 cells a step.
TEST(AdvectionPhysics, DyeBeyondAWallIsTheEdgeCell) {
  const int n = 64;
  const double a = 0.6, b = 0.3, lo = 0.5 / n, hi = 1 - 0.5 / n;
  for (const auto& [u, v] : std::vector<std::pair<double, double>>{{0.5, 0}, {-0.5, 0}, {0, 0.5}, {0, -0.5}}) {
    Fixture f({"scheme=semi-lagrangian", "flow=translation", "period=1", "cfl=0.7", "translation_u=" + std::to_string(u),
               "translation_v=" + std::to_string(v)});
    auto sim = f.make();
    sim->dye().upload(sampled(n, [&](double x, double y) { return a * x + b * y; }));
    sim->step();
    const double dt = sim->dt();
    const Grid expected = sampled(n, [&](double x, double y) {
      return a * std::clamp(x - u * dt, lo, hi) + b * std::clamp(y - v * dt, lo, hi);
    });
    const Grid dye = sim->dye().downloadChannel(0);
    // fp32 bilinear weights on values below 1 (measured 6e-8): 1e-6. At the upstream edge a zero
    // beyond the wall would read 30 % of the edge value, a periodic wall the far side's.
    EXPECT_LT((dye - expected).abs().maxCoeff(), 1e-6f) << "flow (" << u << ", " << v << ")";
  }
}

// ---- the brush ---------------------------------------------------------------------------------

// Chapter 01 paints its dye with chapter 00's brush and its own brush parameters: the documented
// bump brush_amount (1 - (r/R)^2)^2, R = brush_radius, around the point in domain coordinates
// (y up).
TEST(AdvectionPhysics, BrushPaintsTheDocumentedBumpWhereItIsPointed) {
  const int n = 64;
  Fixture f({"brush_radius=0.08", "brush_amount=1.5"});
  auto sim = f.make();
  sim->dye().fill(0.0f);
  sf::app::Brush brush;
  brush.x = 0.7f, brush.y = 0.2f;
  sim->paint(brush);
  const Grid expected = sampled(n, [](double x, double y) { return sf::test::brushBump(std::hypot(x - 0.7, y - 0.2), 0.08, 1.5); });
  // fp32 arithmetic on values up to 1.5: a few ulps (measured 4e-7), 2e-6. Mirrored in y the
  // bump would be at y = 0.8.
  EXPECT_LT((sim->dye().downloadChannel(0) - expected).abs().maxCoeff(), 2e-6f);
}


// ---- the cubic sampler (chapter 03's state_fetch = cubic) ---------------------------------------

namespace {

// The largest error of sampleCatmullRom against f at points between the cell centres of an n x n
// grid of f's samples (cell size 1/n), away from the clamped edge cells.
double catmullRomError(int n, double (*f)(double, double)) {
  Grid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g(j, i) = float(f((i + 0.5) / n, (j + 0.5) / n));
  double worst = 0;
  for (int k = 0; k < 200; ++k) {  // scattered points (a fixed sequence), 3 cells clear of the edges
    const double px = 3 + (n - 6) * std::fmod(0.6180339887 * k + 0.13, 1.0);
    const double py = 3 + (n - 6) * std::fmod(0.7548776662 * k + 0.41, 1.0);
    const double value = sampleCatmullRom(g, {float(px), float(py)});
    worst = std::max(worst, std::abs(value - f(px / n, py / n)));
  }
  return worst;
}

double quadratic(double x, double y) { return 0.3 + 2 * x - y + 1.5 * x * x - 2 * x * y + 0.7 * y * y; }
double wave(double x, double y) { return std::sin(5 * x + 1) * std::cos(4 * y - 0.5); }

}  // namespace

// Catmull-Rom's weights make it exact for every quadratic (its error is a third derivative's) and
// so third order on a smooth field: halving the cell divides the error by 8 (bilinear's by 4).
// Measured: the wave 5.9e-5 -> 7.5e-6 -> 9.7e-7 at 32^2, 64^2, 128^2: ratios 7.85 and 7.67 (bounds
// 6.5-9.5); the quadratic to float rounding (bound 2e-6). Weights that miss one term
// of the cubic lose the quadratic exactness or the order.
TEST(CubicSampling, CatmullRomIsExactForQuadraticsAndThirdOrder) {
  EXPECT_LT(catmullRomError(32, quadratic), 2e-6) << "a quadratic must be reproduced exactly (to float rounding)";
  const double e32 = catmullRomError(32, wave), e64 = catmullRomError(64, wave), e128 = catmullRomError(128, wave);
  std::printf("Catmull-Rom error on the wave: %.3g, %.3g, %.3g at 32^2, 64^2, 128^2 (ratios %.3g, %.3g)\n", e32, e64, e128,
              e32 / e64, e64 / e128);
  for (double ratio : {e32 / e64, e64 / e128}) {
    EXPECT_GT(ratio, 6.5) << "the error should fall by 8 when the cell halves";
    EXPECT_LT(ratio, 9.5);
  }
}
