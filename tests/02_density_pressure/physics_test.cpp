// Chapter 02 against answers that do not come from its code: a gas at rest that must stay exactly
// at rest, the total mass of a closed box, the equation of state and the central gradient on
// fields where they have a closed form, the speed of sound measured from the dumped fields, the
// Helmholtz decomposition that any exact projection must produce (divergence-free, and differing
// from the start by a gradient), the Taylor-Green vortex's viscous decay, the time-step limits'
// formulas, the hard cases' bounds, and the odd-even mode that the central differences cannot
// see. The CPU twins (density_pressure_test.cpp) check that the GPU does what the CPU does; these
// check the physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <regex>

#include "density_pressure.h"
#include "support/csv.h"
#include "support/gl_environment.h"
#include "support/grids.h"
#include "support/npy.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace density_pressure;
using sf::cpu::Grid;

namespace {

constexpr double kPi = 3.141592653589793;

// The solver as its program builds it (64^2 unless told), with an optional scene given as text.
// The chapter's parameters and its effects' switches and parameters, as the program declares them.
void declareChapter(sf::app::Registry& p) { density_pressure::chapter().declareAll(p); }

struct Fixture : sf::test::SolverFixture<DensityPressure> {
  explicit Fixture(std::vector<std::string> sets = {}, const std::string& sceneText = "")
      : SolverFixture(declareChapter, sets) {
    if (!sceneText.empty()) scene = sf::app::Scene::load(sf::test::scratchFile("scene.toml", sceneText));
  }
};

Velocity velocityOf(DensityPressure& sim) { return sf::test::velocityOf<Velocity>(sim); }

using sf::test::sampled;

// Sum of rho dx^2, in double: the measurement adds nothing to the field's own rounding.
double totalMass(const Grid& rho) {
  const double dx = 1.0 / double(rho.cols());
  return rho.cast<double>().sum() * dx * dx;
}

double statOf(const sf::cpu::Diagnostics& d, const std::string& name) {
  for (const auto& [key, value] : d.extra)
    if (key == name) return value;
  ADD_FAILURE() << "no stats column " << name;
  return std::nan("");
}

// The central divergence with the walls' mirror rule, written here from its definition (the normal
// component beyond a wall is the negated image, so the face flux there is zero), in double.
Eigen::ArrayXXd centralDivergence(const Velocity& u) {
  const int ny = int(u.u.rows()), nx = int(u.u.cols());
  const double dx = 1.0 / nx;
  auto U = [&](int i, int j) { return i < 0 ? -double(u.u(j, 0)) : (i >= nx ? -double(u.u(j, nx - 1)) : double(u.u(j, i))); };
  auto V = [&](int i, int j) { return j < 0 ? -double(u.v(0, i)) : (j >= ny ? -double(u.v(ny - 1, i)) : double(u.v(j, i))); };
  Eigen::ArrayXXd d(ny, nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) d(j, i) = (U(i + 1, j) - U(i - 1, j) + V(i, j + 1) - V(i, j - 1)) / (2 * dx);
  return d;
}

double l2(const Eigen::ArrayXXd& a, double dx) { return std::sqrt(a.square().sum()) * dx; }

}  // namespace

// ---- rest: every pass must leave a uniform gas at rest exactly as it is -----------------------

// rho = rho0, u = 0: each difference of a uniform field is an exact 0 in floating point, and so
// is (rho0/rho0)^gamma - 1, so nothing may change by a single bit in 1000 steps, in either
// continuity form, for the linear law and Tait's, with and without the clamps and the
// projection. rho0 = 1.7 rather than 1, so that a pass using 1 for rho0 shows. 16^2 to stay fast.
TEST(RestPhysics, GasAtRestStaysExactlyAtRestFor1000Steps) {
  const std::vector<std::vector<std::string>> configs = {
      {"continuity=advective", "gamma=1"},
      {"continuity=conservative", "gamma=7", "pressure_clamp=true", "density_clamp=true"},
      {"continuity=advective", "gamma=3", "velocity_scheme=maccormack", "k=40", "projection=true", "jacobi=5", "nu=0.01"},
  };
  for (auto sets : configs) {
    std::string what;
    for (const auto& s : sets) what += s + " ";
    sets.push_back("resolution=16");
    sets.push_back("rho0=1.7");
    Fixture f(sets);
    auto sim = f.make();
    sim->setState(Grid::Constant(16, 16, 1.7f), {Grid::Zero(16, 16), Grid::Zero(16, 16)});
    for (int s = 0; s < 1000; ++s) sim->step();
    const Velocity u = velocityOf(*sim);
    const Grid rho = sim->density().downloadChannel(0);
    EXPECT_EQ((rho != 1.7f).count(), 0) << what << ": density moved, to between " << rho.minCoeff() << " and " << rho.maxCoeff();
    EXPECT_EQ((u.u != 0.0f).count() + (u.v != 0.0f).count(), 0) << what << ": the gas moved, max |u| " << u.u.abs().maxCoeff();
    EXPECT_EQ((sim->pressureField().downloadChannel(0) != 0.0f).count(), 0) << what << ": a pressure at rest";
  }
}

// ---- the equation of state and the pressure force, where they have closed forms --------------

// From rest (u = 0) the continuity step changes nothing, so the first step's pressure is the
// equation of state of the density we set, P = k ((rho/rho0)^gamma - 1), clamped at 0 with
// pressure_clamp. Density from 0.8 to 1.25 rho0 across the box, for each gamma. The GPU takes the
// power by repeated multiplication in fp32: a few ulps of (rho/rho0)^7 <= 5, so 1e-5 relative to
// k. gamma used as gamma - 1, or rho0 forgotten, is off by more than 0.1 k somewhere.
TEST(EquationOfStatePhysics, PressureIsTheEquationOfStateOfTheDensity) {
  const int n = 32;
  const Grid rho = sampled(n, [](double x, double y) { return 1.3 * (0.8 + 0.3 * x + 0.15 * y * y); });
  for (int gamma : {1, 3, 5, 7})
    for (bool clamp : {false, true}) {
      Fixture f({"resolution=32", "rho0=1.3", "k=2.5", "nu=0", "gamma=" + std::to_string(gamma),
                 std::string("pressure_clamp=") + (clamp ? "true" : "false"), "density_clamp=false"});
      auto sim = f.make();
      sim->setState(rho, {Grid::Zero(n, n), Grid::Zero(n, n)});
      sim->step();
      const Grid p = sim->pressureField().downloadChannel(0);
      double worst = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          double expected = 2.5 * (std::pow(rho(j, i) / 1.3, gamma) - 1);
          if (clamp) expected = std::max(expected, 0.0);
          worst = std::max(worst, std::abs(p(j, i) - expected));
        }
      EXPECT_LT(worst, 1e-5 * 2.5) << "gamma " << gamma << (clamp ? ", clamped" : "");
    }
}

// The pressure force of one step from rest on a density whose linear-law pressure is linear in x:
// the central difference of a linear field is its slope exactly, so away from the walls
// u = -dt (k/rho0) a / rho with a = d(rho)/dx, and v = 0 (rho0 = 0.9, so that a law without it
// shows). rho varies by 40 % across the box, so
// dividing by rho0 instead of rho (or not at all) is off by up to 30 %; a one-sided difference or
// the gradient over one dx instead of 2 dx doubles it. fp32 differences of values near 1 over
// 2 dx: 1e-4 relative.
TEST(PressureForcePhysics, OneStepFromRestIsMinusDtGradPOverRho) {
  const int n = 32;
  const double a = 0.4;  // d(rho)/dx
  const Grid rho = sampled(n, [&](double x, double) { return 0.8 + a * x; });
  Fixture f({"resolution=32", "rho0=0.9", "k=3", "gamma=1", "nu=0", "density_clamp=false", "pressure_clamp=false"});
  auto sim = f.make();
  sim->setState(rho, {Grid::Zero(n, n), Grid::Zero(n, n)});
  sim->step();
  const double dt = sim->dt();
  const Velocity u = velocityOf(*sim);
  double worst = 0, worstV = 0;
  for (int j = 1; j < n - 1; ++j)
    for (int i = 1; i < n - 1; ++i) {
      const double expected = -dt * (3 / 0.9) * a / rho(j, i);
      worst = std::max(worst, std::abs(u.u(j, i) - expected) / std::abs(expected));
      worstV = std::max(worstV, double(std::abs(u.v(j, i))));
    }
  EXPECT_LT(worst, 1e-4) << "relative error of u against -dt grad P / rho";
  EXPECT_EQ(worstV, 0.0) << "no force across the slope";
}

// ---- mass in a closed box ------------------------------------------------------------------

namespace {

// A gas that moves a lot: a dense bump off centre in a Taylor-Green stir (Mach 0.2), no clamps.
const char* kStirredBump = R"(
[[bump]]
x = 0.35
y = 0.6
radius = 0.2
amplitude = 0.3

[taylor_green]
amplitude = 0.2
modes = 1
balanced = false
)";

double massDrift(const std::string& continuity, int steps) {
  Fixture f({"continuity=" + continuity, "density_clamp=false", "pressure_clamp=false", "nu=0.001"}, kStirredBump);
  auto sim = f.make();
  const double m0 = totalMass(sim->density().downloadChannel(0));
  for (int s = 0; s < steps; ++s) sim->step();
  return totalMass(sim->density().downloadChannel(0)) / m0 - 1;
}

}  // namespace

// The conservative form's donor-cell fluxes leave one cell and enter its neighbour, and the
// mirror rule makes the face velocity at a wall exactly zero, so the total changes only by fp32
// rounding: 4096 cells near 1 rounded at each of 300 steps, a random walk of about
// sqrt(300) x 6e-8 relative (measured 6e-9); 1e-5 is ten times the walk. The advective form
// carries rho with chapter 01's semi-Lagrangian step, whose interpolation does not keep the
// total: it drifts, by 1.3e-4 here (measured), which the book states; 1e-3 bounds it. A lost
// factor, a wrong sign or a wall that leaks changes either at first order in dt.
TEST(MassPhysics, ClosedBoxKeepsItsMassInEachContinuityForm) {
  const double conservative = massDrift("conservative", 300), advective = massDrift("advective", 300);
  std::printf("mass drift after 300 steps at 64^2, stirred bump: conservative %.3g, advective %.3g\n", conservative,
              advective);
  EXPECT_LT(std::abs(conservative), 1e-5);
  EXPECT_LT(std::abs(advective), 1e-3);
}

// GCE11's density clamp does not conserve mass either, and changes it by exactly what it cuts:
// from rest the continuity step changes nothing, so one step of a bump that peaks at
// 4 rho0 loses sum max(rho - 3 rho0, 0) dx^2 and nothing else, and a hole down to 0.2 rho0 gains
// sum max(0.5 rho0 - rho, 0) dx^2. fp32 sums of 4096 values near 1: 1e-6 relative to the mass.
TEST(MassPhysics, DensityClampChangesTheMassByWhatItCuts) {
  const int n = 64;
  const double rho0 = 1.25;
  const Grid rho = sampled(n, [&](double x, double y) {
    const double a = std::exp(-(std::pow(x - 0.3, 2) + std::pow(y - 0.5, 2)) / 0.01), b = std::exp(-(std::pow(x - 0.7, 2) + std::pow(y - 0.5, 2)) / 0.01);
    return rho0 * (1 + 3 * a - 0.8 * b);
  });
  double cut = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) cut += std::max(double(rho(j, i)) - 3 * rho0, 0.0) - std::max(0.5 * rho0 - double(rho(j, i)), 0.0);
  cut /= double(n * n);
  for (const std::string continuity : {"advective", "conservative"}) {
    Fixture f({"rho0=1.25", "density_clamp=true", "continuity=" + continuity});
    auto sim = f.make();
    sim->setState(rho, {Grid::Zero(n, n), Grid::Zero(n, n)});
    const double m0 = totalMass(rho);
    sim->step();
    const Grid after = sim->density().downloadChannel(0);
    EXPECT_NEAR(m0 - totalMass(after), cut, 1e-6 * m0) << continuity;
    EXPECT_LE(after.maxCoeff(), float(3 * rho0)) << continuity;
    EXPECT_GE(after.minCoeff(), float(0.5 * rho0)) << continuity;
  }
}

// ---- sound ------------------------------------------------------------------------------------

namespace {

struct Dump {
  double t = 0;
  sf::test::Npy density;
};

// Runs the program on `scene` until `t` and reads its density dump and the time it reached.
Dump dumpAt(const std::string& sceneText, const std::vector<std::string>& sets, double t) {
  const std::string dir = sf::test::scratchDir();
  sf::test::writeText(dir + "/scene.toml", sceneText);
  std::string command = sf::test::program("ch02_density_pressure") + " --headless --scene " + dir + "/scene.toml";
  for (const auto& s : sets) command += " --set " + s;
  char until[64];
  std::snprintf(until, sizeof until, " --until %.17g --dump ", t);
  const auto r = sf::test::runCommand(command + until + dir + "/out");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  Dump d;
  const std::string json = sf::test::readText(dir + "/out/fields.json");
  std::smatch m;
  if (std::regex_search(json, m, std::regex("\"t\": ([-+0-9.eE]+)"))) d.t = std::stod(m[1]);
  d.density = sf::test::loadNpy(dir + "/out/density.npy");
  return d;
}

// The radius of the ring's crest: the density excess averaged over rings one cell wide around
// the centre, its largest bin beyond `from`, refined by a parabola through that bin and its two
// neighbours. Only rings inside the box (r < 0.5) count.
double crestRadius(const sf::test::Npy& rho, double cx, double cy, double from) {
  const size_t n = rho.shape.at(0);
  const double dx = 1.0 / double(n);
  const int bins = int(0.5 / dx);
  std::vector<double> sum(bins, 0), count(bins, 0);
  double mean = 0;
  for (float v : rho.data) mean += v;
  mean /= double(rho.data.size());
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i) {
      const double r = std::hypot((i + 0.5) * dx - cx, (j + 0.5) * dx - cy);
      const int b = int(r / dx);
      if (b < bins) sum[b] += rho.at(j, i) - mean, count[b] += 1;
    }
  int best = -1;
  for (int b = int(from / dx) + 1; b < bins - 1; ++b)
    if (count[b] > 0 && (best < 0 || sum[b] / count[b] > sum[best] / count[best])) best = b;
  if (best < 1 || best >= bins - 1) return std::nan("");
  const double ym = sum[best - 1] / count[best - 1], y0 = sum[best] / count[best], yp = sum[best + 1] / count[best + 1];
  const double shift = 0.5 * (ym - yp) / (ym - 2 * y0 + yp);  // the parabola's vertex, in bins
  return (best + 0.5 + shift) * dx;
}

}  // namespace

// A small bump (1 % of rho0, radius 0.1 = 13 cells at 128^2: linear acoustics, and waves long
// enough that the central differences' dispersion, a group velocity c cos(k dx), costs < 3 %)
// at the centre of the box, at rest. Its crest is measured from the dumps at two times, when it
// has travelled 0.2 and 0.38 box widths (before it reaches a wall): (r2 - r1) / (t2 - t1) must
// be c = sqrt(k gamma / rho0) within 10 %, for two stiffnesses (c = 1 and c = 2, with rho0 = 1.5
// and gamma = 3 for the second, so that all three of k, gamma and rho0 enter; the first in the
// advective continuity form, the second in the conservative one). Measuring the
// crest twice cancels the time the bump takes to become a ring. Measured 0.986 c and 0.987 c.
TEST(SoundPhysics, PulseFrontTravelsAtTheSoundSpeed) {
  const std::string scene = "[[bump]]\nx = 0.5\ny = 0.5\nradius = 0.1\namplitude = 0.01\n";
  struct Gas {
    double k, rho0;
    int gamma;
    std::string continuity;
  };
  for (const Gas& gas : {Gas{1.0, 1.0, 1, "advective"}, Gas{2.0, 1.5, 3, "conservative"}}) {
    const double c = std::sqrt(gas.k * gas.gamma / gas.rho0);
    const std::vector<std::string> sets = {"resolution=128", "nu=0", "density_clamp=false", "pressure_clamp=false", "continuity=" + gas.continuity,
                                           "k=" + std::to_string(gas.k), "rho0=" + std::to_string(gas.rho0),
                                           "gamma=" + std::to_string(gas.gamma)};
    const Dump a = dumpAt(scene, sets, 0.2 / c), b = dumpAt(scene, sets, 0.38 / c);
    const double r1 = crestRadius(a.density, 0.5, 0.5, 0.05), r2 = crestRadius(b.density, 0.5, 0.5, 0.05);
    const double speed = (r2 - r1) / (b.t - a.t);
    std::printf("pulse, c = %.4g: crest at r = %.4f (t = %.4f) and %.4f (t = %.4f): speed %.4g, %.3g c\n", c, r1, a.t,
                r2, b.t, speed, speed / c);
    EXPECT_NEAR(speed, c, 0.1 * c) << "k " << gas.k << ", rho0 " << gas.rho0 << ", gamma " << gas.gamma << ", " << gas.continuity;
  }
}

// ---- the projection ---------------------------------------------------------------------------

namespace {

// A velocity with both a divergent and a rotational part, zero normal component in the edge
// cells (so that the walls pass leaves it alone), smooth plus a little noise at the cell scale.
Velocity mixedVelocity(int n) {
  Grid noiseU = Grid::Random(n, n) * 0.02f, noiseV = Grid::Random(n, n) * 0.02f;
  Velocity u{sampled(n, [](double x, double y) { return 0.3 * std::sin(kPi * x) * (1 + y) + 0.2 * std::sin(2 * kPi * x) * std::cos(kPi * y); }),
             sampled(n, [](double x, double y) { return 0.25 * std::sin(kPi * y) * std::cos(3 * kPi * x) - 0.1 * std::sin(2 * kPi * y); })};
  u.u += noiseU, u.v += noiseV;
  u.u.col(0).setZero(), u.u.col(n - 1).setZero();
  u.v.row(0).setZero(), u.v.row(n - 1).setZero();
  return u;
}

// The gas after one step that does nothing but the projection: the density uniform (no pressure
// force), no viscosity, and a step so short that advection moves nothing measurable
// (dt = 1e-7 s: the velocity moves 5e-6 of a cell).
Velocity projectedByTheSolver(const Velocity& start, int jacobi) {
  const int n = int(start.u.cols());
  std::vector<std::string> sets = {"resolution=" + std::to_string(n), "nu=0", "timestep=manual", "dt=1e-7", "density_clamp=false"};
  if (jacobi > 0) sets.insert(sets.end(), {"projection=true", "jacobi=" + std::to_string(jacobi)});  // 0: the projection off
  Fixture f(sets);
  auto sim = f.make();
  sim->setState(Grid::Constant(n, n, 1.0f), start);
  sim->step();
  return velocityOf(*sim);
}

}  // namespace

// The exact projection of u is the unique w with D w = 0 whose difference u - w is a gradient
// (Helmholtz-Hodge). Both properties are checked here from their definitions, not from the
// solver: D w by the mirrored central divergence above, and "a gradient" by the central curl of
// u - w, which vanishes for G phi away from the walls (the central differences commute). Then
// the Jacobi projections on the GPU: their divergence can only fall with the iterations
// (|mu| <= 1 for every mode, book page 02), and their velocity comes closer to the exact one.
TEST(ProjectionPhysics, JacobiDivergenceFallsMonotonicallyTowardsTheExactProjection) {
  const int n = 64;
  const double dx = 1.0 / n;
  const Velocity start = mixedVelocity(n);
  const ExactProjection exact = projectExact(start, float(dx), 1e-10);
  const double startDiv = l2(centralDivergence(start), dx);
  // The exact projection: divergence-free up to the fp32 storage of its velocity (values near
  // 0.3 rounded to 2e-8, differenced over 2 dx and summed over 4096 cells; measured 8e-6 of the
  // start): 3e-5 of the start. A projection with the compact Laplacian instead of D G leaves
  // percents.
  EXPECT_LT(l2(centralDivergence(exact.velocity), dx), 3e-5 * startDiv) << "CG's result is not divergence-free";
  // ... and it removed a gradient: the curl of u - w in the interior is rounding (1e-5 of |u|/dx).
  double curl = 0, curlScale = 0;
  for (int j = 2; j < n - 2; ++j)
    for (int i = 2; i < n - 2; ++i) {
      auto du = [&](int a, int b) { return double(start.u(b, a)) - exact.velocity.u(b, a); };
      auto dv = [&](int a, int b) { return double(start.v(b, a)) - exact.velocity.v(b, a); };
      curl = std::max(curl, std::abs((dv(i + 1, j) - dv(i - 1, j)) - (du(i, j + 1) - du(i, j - 1))));
      curlScale = std::max(curlScale, std::abs(du(i + 1, j) - du(i - 1, j)));
    }
  EXPECT_LT(curl, 1e-3 * curlScale) << "u - w is not a gradient";

  double lastDiv = startDiv, lastDistance = 1e30;
  std::vector<double> divs, distances;
  for (int m : {0, 5, 10, 20, 40, 80, 160}) {
    const Velocity w = projectedByTheSolver(start, m);
    const double div = l2(centralDivergence(w), dx);
    const double distance = std::sqrt((w.u - exact.velocity.u).cast<double>().square().sum() +
                                      (w.v - exact.velocity.v).cast<double>().square().sum()) * dx;
    std::printf("jacobi %3d: divergence L2 %.4g (start %.4g), distance to the exact projection %.4g\n", m, div, startDiv,
                distance);
    // Non-increasing, up to fp32 rounding of the field (1e-6 of the start).
    EXPECT_LE(div, lastDiv + 1e-6 * startDiv) << m << " iterations";
    EXPECT_LE(distance, lastDistance * (1 + 1e-6)) << m << " iterations";
    lastDiv = div, lastDistance = distance;
    divs.push_back(div), distances.push_back(distance);
  }
  // And they do work, slowly, as the mode analysis says: 160 iterations at 64^2 are a fifth of
  // the 0.23 n^2 = 950 that cut the smoothest mode tenfold, so they take out the cell-scale noise
  // and only part of the rest (measured: divergence 0.46 of the start, distance to the exact
  // projection 0.64 of the unprojected one); 0 iterations change nothing.
  EXPECT_NEAR(divs.front(), startDiv, 1e-4 * startDiv) << "without iterations there is no projection";
  EXPECT_LT(divs.back(), 0.6 * startDiv);
  EXPECT_LT(distances.back(), 0.8 * distances.front());
}

// ---- viscosity: the Taylor-Green vortex ------------------------------------------------------

namespace {

// The amplitude of the Taylor-Green mode in u: its projection on (sin pi x cos pi y,
// -cos pi x sin pi y) over the cell centres, so sound waves and other modes do not count.
double taylorGreenAmplitude(const Velocity& u) {
  const int n = int(u.u.cols());
  double dot = 0, norm = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double a = std::sin(kPi * x) * std::cos(kPi * y), b = -std::cos(kPi * x) * std::sin(kPi * y);
      dot += u.u(j, i) * a + u.v(j, i) * b, norm += a * a + b * b;
    }
  return dot / norm;
}

// The decay rate of the amplitude, from a least-squares line through log A(t) over `duration`.
double taylorGreenDecayRate(double nu, const std::string& scheme, double duration, int n = 64) {
  Fixture f({"resolution=" + std::to_string(n), "nu=" + std::to_string(nu), "velocity_scheme=" + scheme, "k=1", "density_clamp=false", "pressure_clamp=false",
             "timestep=manual", "dt=0.0025"},
            "[taylor_green]\namplitude = 0.05\nmodes = 1\nbalanced = true\n");
  auto sim = f.make();
  std::vector<double> ts, logs;
  while (sim->time() < duration) {
    ts.push_back(sim->time()), logs.push_back(std::log(taylorGreenAmplitude(velocityOf(*sim))));
    for (int s = 0; s < 8; ++s) sim->step();
  }
  const double tm = std::accumulate(ts.begin(), ts.end(), 0.0) / ts.size();
  const double lm = std::accumulate(logs.begin(), logs.end(), 0.0) / logs.size();
  double sxy = 0, sxx = 0;
  for (size_t k = 0; k < ts.size(); ++k) sxy += (ts[k] - tm) * (logs[k] - lm), sxx += (ts[k] - tm) * (ts[k] - tm);
  return -sxy / sxx;
}

}  // namespace

// The vortex u = A e^(-2 nu pi^2 t) (sin pi x cos pi y, -cos pi x sin pi y) fits the free-slip
// box and decays at 2 nu pi^2 (Taylor & Green 1937); the balanced density holds its pressure.
// At Mach 0.05 on 64^2 for 0.5 s, one fixed dt = 0.0025 s for every run (below all three
// limits), so that what the scheme adds is the same in each. The scheme's own viscosity nu_num
// cancels from the DIFFERENCE of the rates at two nu, which must be 2 pi^2 (nu2 - nu1) up to a
// first-order wall error: the walls pass zeroes the normal velocity at the edge cells' centres,
// half a cell inside the wall the mirror rule puts at their faces, which damps a little more the
// larger nu is (measured +3.3 % at 64^2, +8.7 % at 32^2; -0.1 % with the walls pass removed). So
// the excess must lie within 3 dx = 4.7 %. Each rate alone is at least its viscous one
// (nu_num >= 0), nu_num, which the book reports, is below the smaller nu, and MacCormack's
// velocity transport smears less than semi-Lagrangian's (measured nu_num 4.9e-4 and 6.7e-4 at
// nu = 0.004; most of it the walls pass again: 0 and 1.7e-4 without it).
TEST(ViscosityPhysics, TaylorGreenDecaysAtTwoNuPiSquaredPlusTheSchemesOwn) {
  const double nu1 = 0.004, nu2 = 0.012, duration = 0.5, viscous = 2 * kPi * kPi, dx = 1.0 / 64;
  std::map<std::string, double> numerical;
  for (const std::string scheme : {"semi-lagrangian", "maccormack"}) {
    const double rate1 = taylorGreenDecayRate(nu1, scheme, duration), rate2 = taylorGreenDecayRate(nu2, scheme, duration);
    numerical[scheme] = rate1 / viscous - nu1;
    const double excess = (rate2 - rate1) / (viscous * (nu2 - nu1)) - 1;
    std::printf("Taylor-Green, %s: rate %.5g at nu %.3g (viscous %.5g), %.5g at nu %.3g (viscous %.5g): nu_num %.3g, %.3g; "
                "rate difference %+.2f %% off 2 pi^2 dnu\n",
                scheme.c_str(), rate1, nu1, viscous * nu1, rate2, nu2, viscous * nu2, numerical[scheme], rate2 / viscous - nu2,
                100 * excess);
    EXPECT_LT(std::abs(excess), 3 * dx) << scheme << ": the rates at two nu differ by " << rate2 - rate1 << ", 2 pi^2 dnu is "
                                        << viscous * (nu2 - nu1);
    EXPECT_GT(rate1, 0.98 * viscous * nu1) << scheme << ": decays slower than viscosity alone allows";
    EXPECT_LT(numerical[scheme], nu1) << scheme;
  }
  EXPECT_LT(numerical["maccormack"], numerical["semi-lagrangian"]);
}

// ---- the walls and the jet, by their rules ------------------------------------------------

// GCE11's wall rule: after every step the edge cells carry no velocity into their wall, while
// the tangential component is left as it is (free slip: the Taylor-Green's tangential velocity
// at the walls is its largest, A cos(pi dx/2), and must still be there). A jet holds its
// velocity in its disk: every cell whose centre lies within the radius has exactly the jet's
// (u, v) after a step, and the ring of cells more than a cell outside it has not.
TEST(WallPhysics, EdgeCellsCarryNoNormalVelocityButKeepTheTangential) {
  const int n = 64;
  Fixture f({"nu=0.001"}, "[taylor_green]\namplitude = 0.1\nmodes = 1\n");
  auto sim = f.make();
  for (int s = 0; s < 20; ++s) sim->step();
  const Velocity u = velocityOf(*sim);
  EXPECT_EQ((u.u.col(0) != 0.0f).count() + (u.u.col(n - 1) != 0.0f).count(), 0) << "u at the west or east wall";
  EXPECT_EQ((u.v.row(0) != 0.0f).count() + (u.v.row(n - 1) != 0.0f).count(), 0) << "v at the south or north wall";
  // Free slip: the tangential velocity along the west wall is still the vortex's,
  // v = -A cos(pi x) sin(pi y) at the edge cells' centres, to within 10 % (measured 1-4 % low
  // after 20 steps: viscosity, the scheme's own smearing and the sound the start sends out). A
  // no-slip wall would hold it at 0.
  for (int j : {n / 8, n / 2, 3 * n / 4}) {
    const double expected = -0.1 * std::cos(kPi * 0.5 / n) * std::sin(kPi * (j + 0.5) / n);
    std::printf("west wall, row %d: v %.5f, the vortex's %.5f\n", j, u.v(j, 0), expected);
    EXPECT_NEAR(u.v(j, 0), expected, 0.1 * std::abs(expected)) << "row " << j;
  }
}

TEST(JetPhysics, TheJetHoldsItsVelocityInsideItsDisk) {
  const int n = 64;
  const double x0 = 0.3, y0 = 0.55, radius = 0.08, ju = 0.4, jv = -0.15;
  char scene[160];
  std::snprintf(scene, sizeof scene, "[[jet]]\nx = %g\ny = %g\nradius = %g\nu = %g\nv = %g\n", x0, y0, radius, ju, jv);
  Fixture f({"k=1", "rho0=1.3"}, scene);
  auto sim = f.make();
  for (int s = 0; s < 5; ++s) sim->step();
  const Velocity u = velocityOf(*sim);
  const Grid rho = sim->density().downloadChannel(0);
  long inside = 0, heldOutside = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double r = std::hypot((i + 0.5) / n - x0, (j + 0.5) / n - y0);
      if (r <= radius * (1 - 1e-6)) {
        ++inside;
        EXPECT_EQ(u.u(j, i), float(ju)) << "cell (" << i << ", " << j << ")";
        EXPECT_EQ(u.v(j, i), float(jv)) << "cell (" << i << ", " << j << ")";
        EXPECT_EQ(rho(j, i), 1.3f) << "cell (" << i << ", " << j << ")";
      } else if (r > radius + 1.5 / n && r < radius + 3.0 / n) {
        heldOutside += u.u(j, i) == float(ju) && u.v(j, i) == float(jv);
      }
    }
  EXPECT_GT(inside, 60);  // pi (0.08 x 64)^2 = 82 cells
  EXPECT_EQ(heldOutside, 0) << "cells beyond the disk held at the jet's velocity";
}

// ---- the time step ---------------------------------------------------------------------------

// The three limits from their formulas, for the state the solver starts with: acoustic dx/c (c
// the fastest sound in the grid),
// advective dx/max|u| (the Taylor-Green's max|u| on the cell centres), viscous dx^2/(4 nu); auto
// takes safety times the smallest, and a manual dt reports its ratio to it.
TEST(TimeStepPhysics, LimitsAreTheirFormulasAndAutoTakesTheSmallest) {
  struct Case {
    double k, rho0, nu, amplitude;
    int gamma;
    TimeStepLimits::Which binding;
  };
  const int n = 64;
  const double dx = 1.0 / n;
  for (const Case& c : {Case{1, 1, 0.001, 0.05, 1, TimeStepLimits::Acoustic}, Case{0.001, 2, 0.001, 0.3, 7, TimeStepLimits::Advective},
                        Case{1, 1, 0.2, 0.05, 3, TimeStepLimits::Viscous}}) {
    // Balanced (the density that holds the vortex's pressure) where the gas is stiff enough for it;
    // the soft gas of the advective case (c = 0.06, the vortex at Mach 5) starts uniform.
    char tg[128];
    std::snprintf(tg, sizeof tg, "[taylor_green]\namplitude = %g\nmodes = 1\nbalanced = %s\n", c.amplitude,
                  c.binding == TimeStepLimits::Advective ? "false" : "true");
    Fixture f({"k=" + std::to_string(c.k), "rho0=" + std::to_string(c.rho0), "nu=" + std::to_string(c.nu),
               "gamma=" + std::to_string(c.gamma), "safety=0.4"}, tg);
    auto sim = f.make();
    const Velocity u = velocityOf(*sim);
    const double maxSpeed = std::sqrt((u.u.square() + u.v.square()).maxCoeff());
    const double sound = std::sqrt(c.k * c.gamma / c.rho0);
    // The fastest sound is where dP/drho = (k gamma / rho0) (rho/rho0)^(gamma - 1) is largest: at
    // the densest cell (the balanced vortex's density peaks a little above rho0).
    const double densest = sim->density().downloadChannel(0).maxCoeff();
    const double fastest = sound * std::pow(densest / c.rho0, 0.5 * (c.gamma - 1));
    const TimeStepLimits lim = sim->limits();
    EXPECT_NEAR(sim->soundSpeed(), sound, 1e-6 * sound);  // k and rho0 are held as floats: 6e-8 each
    EXPECT_NEAR(sim->fastestSoundSpeed(), fastest, 1e-6 * fastest);
    EXPECT_NEAR(lim.acoustic, dx / fastest, 1e-6 * dx / fastest);
    EXPECT_NEAR(lim.advective, dx / maxSpeed, 1e-5 * dx / maxSpeed);
    EXPECT_NEAR(lim.viscous, dx * dx / (4 * c.nu), 1e-6 * dx * dx / (4 * c.nu));
    EXPECT_EQ(lim.binding(), c.binding) << "k " << c.k << ", nu " << c.nu;
    sim->step();
    EXPECT_NEAR(sim->dt(), 0.4 * std::min({dx / fastest, dx / maxSpeed, dx * dx / (4 * c.nu)}), 1e-4 * sim->dt());
  }
  // A manual dt three times the acoustic limit: allowed, and the stats say by how much.
  Fixture f({"k=1", "nu=0", "timestep=manual", "dt=" + std::to_string(3 * dx)});
  auto sim = f.make();
  sim->step();
  EXPECT_NEAR(statOf(sim->diagnose(), "dt_over_limit"), 3.0, 1e-3);
  EXPECT_EQ(statOf(sim->diagnose(), "dt_binding"), double(TimeStepLimits::Acoustic));
}

// How long may the step really be? The sound part of the step is symplectic Euler: the
// continuity compresses with u*, then the pressure of the new density pushes. For a mode
// e^(i(k x + l y)) the central differences give sigma^2 = (sin^2 k dx + sin^2 l dx) / dx^2, and
// the pair of updates has amplification factors lambda with lambda^2 - (2 - (c dt sigma)^2)
// lambda + 1 = 0: |lambda| = 1 while c dt sigma <= 2, growth beyond. sigma is largest, sqrt 2 / dx,
// for the mode of period four cells in both directions, so the step is stable exactly up to
// c dt / dx = sqrt 2 (von Neumann). The pulse at 64^2 without viscosity, at a manual dt of 1.35
// and 1.5 dx/c: the first rings on bounded for 200 steps, the second (its worst mode grows by 2
// each step) is lost within 100. dt = auto's acoustic limit dx/c times the safety 0.5 keeps a
// factor 2.8 below the edge.
TEST(TimeStepPhysics, TheAcousticStepIsStableUpToSqrt2CellsPerStep) {
  const char* pulse = "[[bump]]\nx = 0.5\ny = 0.5\nradius = 0.15\namplitude = 0.05\n";
  auto run = [&](double courant, int steps) {
    Fixture f({"k=1", "nu=0", "timestep=manual", "dt=" + std::to_string(courant / 64)}, pulse);
    auto sim = f.make();
    double worst = 0;
    for (int s = 0; s < steps; ++s) {
      sim->step();
      const sf::cpu::Diagnostics d = sim->diagnose();
      if (d.nan_count > 0) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, d.max_speed);
    }
    return worst;
  };
  const double stable = run(1.35, 200), unstable = run(1.5, 100);
  std::printf("max|u| at c dt/dx = 1.35: %.4g (200 steps); at 1.5: %.4g (100 steps)\n", stable, unstable);
  // A linear pulse of 5 % sets the gas moving at about 0.05 c; a growing mode would pass 0.1 c.
  EXPECT_LT(stable, 0.1) << "a 5 % pulse makes at most ~0.05 c";
  EXPECT_GT(unstable, 10.0) << "beyond sqrt 2 the step must blow up";
}

// ---- the hard cases --------------------------------------------------------------------------

namespace {

struct Outcome {
  long nans = 0;
  double maxSpeed = 0, densityMin = 1e30, densityMax = -1e30, massDrift = 0;
  int steps = 0;
};

// Runs `steps` steps under dt = auto, keeping the worst of the stats row of each step.
Outcome runHard(DensityPressure& sim, int steps) {
  Outcome o;
  const double m0 = sim.diagnose().mass;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    const sf::cpu::Diagnostics d = sim.diagnose();
    o.nans = std::max(o.nans, d.nan_count);
    o.maxSpeed = std::max(o.maxSpeed, d.max_speed);
    o.densityMin = std::min(o.densityMin, statOf(d, "density_min"));
    o.densityMax = std::max(o.densityMax, statOf(d, "density_max"));
    o.massDrift = std::max(o.massDrift, std::abs(d.mass / m0 - 1));
    o.steps = s + 1;
    if (d.nan_count) break;
  }
  return o;
}

void report(const std::string& what, const Outcome& o) {
  std::printf("%-34s %4d steps: NaN %ld, max|u| %.4g, rho in [%.4g, %.4g] rho0, mass drift %.3g\n", what.c_str(), o.steps,
              o.nans, o.maxSpeed, o.densityMin, o.densityMax, o.massDrift);
}

}  // namespace

// Each hard case at 64^2 under dt = auto, with the chapter's defaults otherwise (advective
// continuity, no clamps), judged from its stats rows. Bounds from the physics: c = sqrt(k gamma /
// rho0) sets the speeds the pressure can produce, densities stay positive, and no NaN ever. A
// 10:1 density step of the linear law (an isothermal gas) is a shock tube whose exact flow
// behind the rarefaction is u* = c ln(10 / 3.07) = 1.18 c; the scheme's first step kicks the cell
// beside the step to dt (P_l - P_r) / (2 dx rho) = safety x 9/2 c = 2.25 c (measured 2.236),
// and from there it can only spread: 2 ln 10 c = 4.6 c bounds it. The mass
// drifts by what the advective form's semi-Lagrangian transport loses (measured per case, each
// bound about three times it, as the book states); in the conservative form only by rounding,
// which the 10x step, the hardest on mass, checks too. A jet is a nozzle fed at rho0: its drift
// is the gas it lets in, not an error.
TEST(HardCases, StayFiniteAndBoundedUnderAutoDt) {
  const int n = 64;
  {  // k large: c = 31.6, the acoustic limit 500 times smaller than the flow's.
    Fixture f({"k=1000"}, "[[bump]]\nx = 0.5\ny = 0.5\nradius = 0.15\namplitude = 0.2\n");
    auto sim = f.make();
    const Outcome o = runHard(*sim, 300);
    report("k = 1000, pulse of 20 %", o);
    EXPECT_EQ(o.nans, 0);
    EXPECT_LT(o.maxSpeed, 2 * 0.2 * sim->soundSpeed());  // a 20 % pulse makes at most ~0.2 c
    EXPECT_GT(o.densityMin, 0.5);
    EXPECT_LT(o.densityMax, 1.5);
    EXPECT_LT(o.massDrift, 5e-4);  // measured 1.2e-4
  }
  {  // gamma = 7: Tait's stiff law, a strong compression (50 %).
    Fixture f({"gamma=7", "k=1"}, "[[bump]]\nx = 0.5\ny = 0.5\nradius = 0.15\namplitude = 0.5\n");
    auto sim = f.make();
    const Outcome o = runHard(*sim, 300);
    report("gamma = 7, pulse of 50 %", o);
    EXPECT_EQ(o.nans, 0);
    EXPECT_LT(o.maxSpeed, 2 * sim->soundSpeed());
    EXPECT_GT(o.densityMin, 0.3);
    EXPECT_LT(o.densityMax, 2.0);
    EXPECT_LT(o.massDrift, 1e-2);  // measured 3.4e-3
  }
  {  // a jet at Mach 0.5 from the left wall (a nozzle fed at rho0).
    Fixture f({"k=1"}, "[[jet]]\nx = 0.06\ny = 0.5\nradius = 0.05\nu = 0.5\nv = 0\n");
    auto sim = f.make();
    const Outcome o = runHard(*sim, 400);
    report("jet at Mach 0.5", o);
    EXPECT_EQ(o.nans, 0);
    EXPECT_LT(o.maxSpeed, 2 * 0.5);  // the jet's speed, with room for the compression it drives
    EXPECT_GT(o.densityMin, 0.3);
    EXPECT_LT(o.densityMax, 2.0);
    EXPECT_LT(o.massDrift, 0.15);  // the gas the nozzle let in: measured 0.053 after 400 steps
  }
  for (const std::string continuity : {"advective", "conservative"}) {  // a 10x density step: a shock tube
    Fixture f({"k=1", "continuity=" + continuity});
    auto sim = f.make();
    sim->setState(sampled(n, [](double x, double) { return x < 1.0 / 3 ? 10.0 : 1.0; }), {Grid::Zero(n, n), Grid::Zero(n, n)});
    const Outcome o = runHard(*sim, 300);
    report("10x density step, " + continuity, o);
    EXPECT_EQ(o.nans, 0);
    EXPECT_LT(o.maxSpeed, 2 * std::log(10.0) * sim->soundSpeed());
    EXPECT_GT(o.densityMin, 0);
    EXPECT_LT(o.densityMax, 10 * 1.5);
    EXPECT_LT(o.massDrift, continuity == "conservative" ? 1e-5 : 0.1);  // measured 0.032 advective
  }
  {  // a velocity spike: one cell at 2 c, the rest at rest. Its energy spreads; nothing may exceed it.
    Fixture f({"k=1"});
    auto sim = f.make();
    Velocity u{Grid::Zero(n, n), Grid::Zero(n, n)};
    u.u(n / 2, n / 2) = 2.0f;
    sim->setState(Grid::Constant(n, n, 1.0f), u);
    const Outcome o = runHard(*sim, 300);
    report("velocity spike of 2 c in one cell", o);
    EXPECT_EQ(o.nans, 0);
    EXPECT_LE(o.maxSpeed, 2.0 * 1.05);
    EXPECT_GT(o.densityMin, 0.2);
    EXPECT_LT(o.densityMax, 3.0);
    EXPECT_LT(o.massDrift, 2e-4);  // measured 3.7e-5
  }
}

// ---- the checkerboard ------------------------------------------------------------------------

// The indicator is the share of the density's variance in the three modes the central
// differences cannot see. Pure modes give 1; cos(2 pi x) and cos(2 pi y), symmetric about the
// centre, are orthogonal to all three on the cell centres and give 0 (fp32 rounding of 1 + 0.1 f:
// 1e-5); the box's gravest mode cos(pi x) is not quite orthogonal to (-1)^i (its share is
// ~(pi/2n)^2, 0.0016 at 32^2); a mixture gets the share the test computes itself.
TEST(CheckerboardPhysics, IndicatorIsTheShareOfTheOddEvenModes) {
  const int n = 32;
  auto indicatorOf = [&](const Grid& rho) {
    Fixture f({"resolution=32", "k=1"});
    auto sim = f.make();
    sim->setState(rho, {Grid::Zero(n, n), Grid::Zero(n, n)});
    return statOf(sim->diagnose(), "checkerboard_density");
  };
  const Grid odd = sampled(n, [&](double x, double y) { return ((int(x * n) + int(y * n)) % 2) ? 1.0 : -1.0; });
  const Grid stripes = sampled(n, [&](double x, double) { return (int(x * n) % 2) ? 1.0 : -1.0; });
  const Grid smooth = sampled(n, [](double x, double y) { return std::cos(2 * kPi * x) + 0.5 * std::cos(2 * kPi * y); });
  const Grid gravest = sampled(n, [](double x, double) { return std::cos(kPi * x); });
  EXPECT_NEAR(indicatorOf(1.0f + 0.01f * odd), 1.0, 1e-4) << "(-1)^(i+j)";
  EXPECT_NEAR(indicatorOf(1.0f + 0.01f * stripes), 1.0, 1e-4) << "(-1)^i";
  EXPECT_NEAR(indicatorOf(1.0f + 0.01f * stripes.transpose()), 1.0, 1e-4) << "(-1)^j";
  EXPECT_LT(indicatorOf(1.0f + 0.1f * smooth), 1e-5) << "a smooth field orthogonal to the three modes";
  EXPECT_LT(indicatorOf(1.0f + 0.1f * gravest), 0.005) << "the box's gravest mode";
  // 0.1 cos(2 pi x) has variance 0.005 (cell-centre sums of cos^2 are exactly n^2/2), 0.05 (-1)^(i+j)
  // has 0.0025 and is orthogonal to it: a share of 1/3.
  const Grid mixed = 1.0f + 0.1f * sampled(n, [](double x, double) { return std::cos(2 * kPi * x); }) + 0.05f * odd;
  EXPECT_NEAR(indicatorOf(mixed), 1.0 / 3.0, 1e-4);
}

// A density checkerboard pushes nothing: from rest, the central gradient of the pressure of
// rho0 (1 + 0.01 (-1)^(i+j)) is exactly 0 at every cell whose neighbours are inside (both read
// the same value). At the walls the mirror breaks the pattern, but only in the normal component
// of the edge cells, which the walls pass zeroes. So the checkerboard is a steady state: after
// 100 steps the gas is exactly at rest and the density the same to the bit, however far from rho0
// it is. A smooth bump of the same amplitude sets the gas moving in the first step.
TEST(CheckerboardPhysics, TheCentralGradientDoesNotSeeAnOddEvenDensity) {
  const int n = 32;
  const Grid odd = sampled(n, [&](double x, double y) { return ((int(x * n) + int(y * n)) % 2) ? 1.0 : -1.0; });
  const Grid bump = sampled(n, [](double x, double y) { return std::exp(-(std::pow(x - 0.5, 2) + std::pow(y - 0.5, 2)) / 0.02); });
  for (const std::string continuity : {"advective", "conservative"}) {
    Fixture f({"resolution=32", "k=1", "nu=0", "continuity=" + continuity});
    auto sim = f.make();
    const Grid start = 1.0f + 0.01f * odd;
    sim->setState(start, {Grid::Zero(n, n), Grid::Zero(n, n)});
    const double before = statOf(sim->diagnose(), "checkerboard_density");
    for (int s = 0; s < 100; ++s) sim->step();
    const Velocity u = velocityOf(*sim);
    EXPECT_EQ((u.u != 0.0f).count() + (u.v != 0.0f).count(), 0) << continuity << ": a force from a checkerboard";
    EXPECT_EQ((sim->density().downloadChannel(0) != start).count(), 0) << continuity;
    EXPECT_NEAR(statOf(sim->diagnose(), "checkerboard_density"), before, 1e-6);
    EXPECT_GT(statOf(sim->diagnose(), "checkerboard_pressure"), 0.99);
  }
  Fixture f({"resolution=32", "k=1", "nu=0.001"});
  auto sim = f.make();
  sim->setState(1.0f + 0.01f * bump, {Grid::Zero(n, n), Grid::Zero(n, n)});
  sim->step();
  EXPECT_GT(velocityOf(*sim).u.abs().maxCoeff(), 1e-4f) << "a smooth bump of the same amplitude pushes";
}

// The stats CSV the program writes carries the indicator for density and pressure, one value a
// step, and on a smooth pulse it stays small (the central differences do not create the mode,
// only fail to remove it).
TEST(CheckerboardPhysics, StatsCsvCarriesTheIndicator) {
  const std::string dir = sf::test::scratchDir();
  const std::string scene = sf::test::scratchFile("pulse.toml", "[[bump]]\nx = 0.5\ny = 0.5\nradius = 0.15\namplitude = 0.05\n");
  const auto r = sf::test::runCommand(sf::test::program("ch02_density_pressure") + " --headless --scene " + scene +
                                      " --set resolution=32 --steps 40 --stats " + dir + "/s.csv");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv csv = sf::test::readCsv(dir + "/s.csv");
  ASSERT_TRUE(csv.has("checkerboard_density")) << sf::test::readText(dir + "/s.csv").substr(0, 400);
  ASSERT_TRUE(csv.has("checkerboard_pressure"));
  const auto board = csv.numbers("checkerboard_density");
  EXPECT_EQ(board.size(), csv.numbers("step").size());
  for (double b : board) {
    EXPECT_GE(b, 0.0);
    EXPECT_LT(b, 0.05) << "a smooth pulse grew an odd-even mode";
  }
}
