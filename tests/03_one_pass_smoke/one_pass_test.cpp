// Chapter 03's one pass: the GPU step against its CPU twin (fp32 and fp16), the claim that with
// no effects a step is one pass and one draw, and the independent answers: a uniform gas and the
// gas at rest stay exactly as they are, the walls let nothing in, the fetch carries the velocity
// downstream, a standing sound wave turns and decays as the linearised scheme's eigenvalue says
// (one_pass_cpu.h), and the one pass and chapter 02's split passes approach each other as dt
// shrinks. The solver's refusals of bad parameters and scenes are checked here too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "app/errors.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "one_pass_cpu.h"
#include "bare_gas.h"
#include "one_pass_smoke.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace one_pass_smoke;

namespace {

const double kPi = 3.14159265358979323846;

// The chapter's parameters and its effects' switches, as the program declares them.
using sf::test::ch03::bare;
using sf::test::ch03::declareAll;


struct Fixture : sf::test::SolverFixture<OnePassSmoke> {
  explicit Fixture(std::vector<std::string> sets = {}) : SolverFixture(declareAll, bare(sets)) {}
};

float maxAbs(const Grid& g) { return g.abs().maxCoeff(); }
float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// A state for the twin comparison: a density wave across the box with a few percent of
// cell-to-cell roughness (a hash), and a velocity that is smooth, rough and crosses the walls,
// so that a wrong neighbour, a wrong wall rule or a wrong coefficient shows. With `extremes`,
// some cells outside [0.5, 3] rho0 for the density clamp.
GasState testState(int n, float rho0, float speed, bool extremes) {
  GasState s{Grid(n, n), {Grid(n, n), Grid(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double r = double((unsigned(i) * 2654435761u + unsigned(j) * 40503u) % 997u) / 997.0 - 0.5;
      s.density(j, i) = float(rho0 * (1 + 0.04 * std::cos(2 * kPi * x + kPi * y) + 0.03 * r));
      s.velocity.u(j, i) = float(speed * (std::cos(kPi * y) * std::sin(3 * kPi * x + 0.4) + 0.25 * r));
      s.velocity.v(j, i) = float(speed * (std::sin(2 * kPi * x) * std::cos(kPi * y + 0.2) - 0.35 * r));
    }
  if (extremes) s.density(5, 7) = 0.3f * rho0, s.density(40, 20) = 3.6f * rho0, s.density(63, 0) = 0.1f * rho0;
  return s;
}

GasState read(OnePassSmoke& sim) { return {sim.density(), sim.flow()}; }

OnePassConstants constantsOf(const OnePassSmoke& sim, const sf::app::Registry& p) {
  return {float(sim.dt()), float(sim.dx()), p.f("nu"), sim.equationOfState(), p.b("density_clamp"),
          p.choice("density_transport") == "centred", p.choice("state_fetch") == "cubic"};
}

// Both sides do the same fp32 operations in the same order from the same input; the GPU may fuse
// a multiply and an add and llvmpipe divides through a reciprocal, a few ulps of the largest
// value a result is made of (~1e-7 relative). 1e-5 of the field's scale (at least 1e-5 absolute)
// allows that with margin; a wrong stencil, sign, wall or coefficient is off by 1e-3 of the
// scale or more. fp16 adds the rounding of the stored result: OpenGL lets the conversion to half
// round either way (llvmpipe's differs from the CPU's round-to-nearest by up to one ulp, measured),
// so one fp16 ulp, at most 2^-10 of the value: the tolerance adds that of the field's largest value.
void expectClose(const Grid& gpu, const Grid& cpu, const std::string& what, bool fp16) {
  const float scale = std::max(1.0f, maxAbs(cpu));
  const float tolerance = 1e-5f * scale + (fp16 ? std::ldexp(1.0f, -10) * maxAbs(cpu) * 1.01f : 0.0f);
  if (std::getenv("SF_PRINT_TWIN")) std::printf("%-32s %.3g of the tolerance\n", what.c_str(), maxAbsDiff(gpu, cpu) / tolerance);
  EXPECT_LE(maxAbsDiff(gpu, cpu), tolerance) << what << ": GPU and CPU twin differ (max |gpu - cpu|; tolerance " << tolerance << ")";
}

void compareWithTwin(const std::vector<std::string>& sets, bool extremes, const std::string& label) {
  Fixture f(sets);
  f.params.assign("timestep=manual");
  auto sim = f.make();
  const int n = sim->width();
  const GasState start = testState(n, f.params.f("rho0"), 0.3f, extremes);
  sim->setState(start.density, start.velocity);
  const GasState input = read(*sim);  // as stored: rounded to fp16 when the state is fp16
  const bool fp16 = f.params.choice("precision") == "fp16";
  for (int step = 0; step < 2; ++step) {  // the second step starts from the GPU's own output
    const GasState before = read(*sim);
    sim->step();
    const GasState gpu = read(*sim), cpu = onePassStep(step == 0 ? input : before, constantsOf(*sim, f.params));
    expectClose(gpu.density, cpu.density, label + " rho, step " + std::to_string(step + 1), fp16);
    expectClose(gpu.velocity.u, cpu.velocity.u, label + " u, step " + std::to_string(step + 1), fp16);
    expectClose(gpu.velocity.v, cpu.velocity.v, label + " v, step " + std::to_string(step + 1), fp16);
  }
}

}  // namespace

// ---- the GPU one pass against its CPU twin -----------------------------------------------------

TEST(OnePass, MatchesTwinFp32) {
  // rho0 = 1.3 so that 1/rho and rho div u are not their linearised selves; dt gives c dt/dx = 0.22.
  compareWithTwin({"rho0=1.3", "k=2", "nu=2e-3", "dt=0.003"}, false, "fp32");
  compareWithTwin({"rho0=1.3", "k=2", "nu=2e-3", "dt=0.003", "density_transport=centred"}, false, "fp32 centred");
}

TEST(OnePass, MatchesTwinWithClampsAndStiffGas) {
  compareWithTwin({"rho0=0.8", "k=0.5", "gamma=3", "pressure_clamp=true", "density_clamp=true", "nu=1e-3", "dt=0.002"}, true,
                  "clamps, gamma 3");
  compareWithTwin({"density_clamp=false", "nu=0", "dt=0.002"}, true, "no clamp, no viscosity");
}

TEST(OnePass, MatchesTwinWithTheCubicFetch) {
  compareWithTwin({"rho0=1.3", "k=2", "nu=2e-3", "dt=0.003", "state_fetch=cubic"}, false, "fp32 cubic");
  compareWithTwin({"density_clamp=false", "nu=0", "dt=0.002", "state_fetch=cubic", "density_transport=centred"}, true,
                  "cubic, centred, no clamp");
}

TEST(OnePass, MatchesTwinFp16) {
  compareWithTwin({"precision=fp16", "rho0=1.3", "k=2", "nu=2e-3", "dt=0.003"}, false, "fp16");
}

// ---- what a step costs ---------------------------------------------------------------------------

TEST(OnePass, WithNoEffectsAStepIsOnePassAndOneDraw) {
  Fixture f;
  auto sim = f.make();
  EXPECT_EQ(sim->passes().names(), std::vector<std::string>{"one pass"});
  EXPECT_TRUE(sim->effectNames().empty());
  for (int k = 0; k < 3; ++k) {
    const long before = sf::gl::drawCount();
    sim->step();
    EXPECT_EQ(sf::gl::drawCount() - before, 1) << "step " << k + 1 << " of the bare one-pass solver";
  }
  // And it holds its state texture alone: two RGBA fp32 textures of 64^2.
  EXPECT_EQ(sim->textureBytes(), size_t(2 * 64 * 64 * 16));
  size_t live = 0;
  for (const auto& field : sf::gl::liveFields()) live += field.bytes;
  EXPECT_EQ(live, sim->textureBytes()) << "the bare one-pass solver allocates its state pair and nothing else";
}

TEST(OnePass, SplitSolversRunChapter02Passes) {
  Fixture split({"solver=split"});
  auto a = split.make();
  const auto names = a->passes().names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "dt limits");
  EXPECT_EQ(std::count(names.begin(), names.end(), "jacobi"), 0);
  Fixture jacobi({"solver=split-jacobi", "jacobi=10"});
  auto b = jacobi.make();
  const auto withJacobi = b->passes().names();
  EXPECT_EQ(std::count(withJacobi.begin(), withJacobi.end(), "jacobi"), 1);
  b->step();  // runs
  EXPECT_TRUE(std::isfinite(b->diagnose().kinetic_energy));
}

TEST(OnePass, AMovingEmitterAddsOnePassAtSources) {
  Fixture f({"emitters=true"});  // the effect that holds the velocity in an emitter's disk
  f.scene = sf::app::Scene::load(sf::test::scratchFile("jet.toml", "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.1\nv = 0.3\n"));
  auto sim = f.make();
  EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"emitters: velocity", "one pass"}));
  sim->step();
  // The cells inside the disk hold (0, 0.3) after the Sources stage; the one pass then moves them
  // a little: the emitter's centre cell is within a few percent of 0.3.
  const Velocity u = sim->flow();
  EXPECT_NEAR(u.v(6, 32), 0.3f, 0.03f);
  EXPECT_NEAR(u.v(40, 32), 0.0f, 1e-3f) << "far from the emitter the gas is still at rest";
}

// ---- independent answers ---------------------------------------------------------------------------

TEST(OnePass, UniformGasAndRestStayExactly) {
  // A uniform density that is not rho0 has a uniform pressure: every centred difference is an
  // exact 0, so nothing moves, for any number of steps; so does the gas at rest.
  for (float rho : {1.7f, 1.0f}) {
    Fixture f({"rho0=1", "nu=1e-3", "density_clamp=false"});
    auto sim = f.make();
    const int n = sim->width();
    sim->setState(Grid::Constant(n, n, rho), {Grid::Zero(n, n), Grid::Zero(n, n)});
    for (int k = 0; k < 50; ++k) sim->step();
    const GasState s = read(*sim);
    EXPECT_EQ(maxAbsDiff(s.density, Grid::Constant(n, n, rho)), 0.0f) << "rho = " << rho;
    EXPECT_EQ(maxAbs(s.velocity.u), 0.0f) << "rho = " << rho;
    EXPECT_EQ(maxAbs(s.velocity.v), 0.0f) << "rho = " << rho;
  }
}

TEST(OnePass, WallsLetNothingIn) {
  // A uniform flow towards the top right: after one step the edge cells hold no velocity into
  // (or out of) their wall, and the interior, where nothing differs yet, keeps the flow.
  Fixture f({"timestep=manual", "dt=0.002"});
  auto sim = f.make();
  const int n = sim->width();
  sim->setState(Grid::Constant(n, n, 1), {Grid::Constant(n, n, 0.2f), Grid::Constant(n, n, 0.1f)});
  sim->step();
  const Velocity u = sim->flow();
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(u.u(k, 0), 0.0f);
    EXPECT_EQ(u.u(k, n - 1), 0.0f);
    EXPECT_EQ(u.v(0, k), 0.0f);
    EXPECT_EQ(u.v(n - 1, k), 0.0f);
  }
  EXPECT_FLOAT_EQ(u.u(n / 2, n / 2), 0.2f);
  EXPECT_FLOAT_EQ(u.v(n / 2, n / 2), 0.1f);
}

TEST(OnePass, TheCubicFetchMakesNoNewExtrema) {
  // A density jump (1 to 1.5 across a line at 30 degrees) and a velocity jump (u 0.1 to 0.3 across
  // another) in a flow that moves a third of a cell a step: the cubic alone overshoots a jump by
  // up to ~7 % of its height either side (two of its weights are negative); the limiter keeps
  // each fetched value within the four cells bilinear would blend. With the pressure all but off
  // (k at its least) and no viscosity, the interior after one step (3 cells clear of the walls, where the normal
  // velocity is zeroed and div u is not 0) stays inside [1, 1.5] and [0.1, 0.3]. The jumps sit
  // along no grid line, so every fraction of a cell is sampled. Measured: the limited fetch's rho
  // exactly 1 .. 1.5, u 0.099992 .. 0.3 (the pressure's push); the unlimited cubic's rho 0.977 ..
  // 1.502, u 0.0986 .. 0.3024.
  Fixture f({"timestep=manual", "dt=0.005", "k=1e-4", "nu=0", "density_clamp=false", "state_fetch=cubic"});
  auto sim = f.make();
  const int n = sim->width();
  GasState s{Grid(n, n), {Grid(n, n), Grid::Constant(n, n, 0.05f)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      s.density(j, i) = x + 0.58 * y < 0.8 ? 1.0f : 1.5f;
      s.velocity.u(j, i) = 0.7 * x - y < 0.1 ? 0.1f : 0.3f;
    }
  // u in [0.1, 0.3] constant along its jump's lines, v uniform: div u is 0 away from the jump (it
  // is u's x-derivative there); a cell on the jump has div u of the jump over two cells, which the
  // continuity line scales by dt: 0.2 / (2 dx) x 0.005 = 0.03 of rho. Those cells are left out.
  sim->setState(s.density, s.velocity);
  sim->step();
  const GasState out = read(*sim);
  float rhoLo = 10, rhoHi = -10, uLo = 10, uHi = -10;
  for (int j = 3; j < n - 3; ++j)
    for (int i = 3; i < n - 3; ++i) {
      bool nearJump = false;
      for (int dj = -2; dj <= 2; ++dj)
        for (int di = -2; di <= 2; ++di) nearJump |= s.velocity.u(j + dj, i + di) != s.velocity.u(j, i);
      if (!nearJump) rhoLo = std::min(rhoLo, out.density(j, i)), rhoHi = std::max(rhoHi, out.density(j, i));
      uLo = std::min(uLo, out.velocity.u(j, i)), uHi = std::max(uHi, out.velocity.u(j, i));
    }
  if (std::getenv("SF_PRINT_TWIN")) std::printf("cubic fetch: rho %.6g .. %.6g, u %.6g .. %.6g\n", rhoLo, rhoHi, uLo, uHi);
  const float slack = 2e-5f;  // the pressure's push with k = 1e-4 (its least): 8e-6 at the density jump
  EXPECT_GE(rhoLo, 1.0f - slack) << "the cubic fetch undershot the density jump (is the limiter on?)";
  EXPECT_LE(rhoHi, 1.5f + slack) << "the cubic fetch overshot the density jump";
  EXPECT_GE(uLo, 0.1f - slack) << "the cubic fetch undershot the velocity jump";
  EXPECT_LE(uHi, 0.3f + slack) << "the cubic fetch overshot the velocity jump";
}

TEST(OnePass, TheStepCarriesVelocityAndDensityDownstream) {
  // A thin stripe (a Gaussian in y at 0.4, uniform in x, amplitude 0.01) of u, or of rho - rho0,
  // in a uniform upward flow V = 0.5: after t = 0.16 s the stripe's centre in y has moved up by
  // V t = 0.08. For u the fetch carries it; for rho the fetch (semi-lagrangian) or u.grad(rho)
  // (centred). A density stripe also rings as sound, two halves running at V + c and V - c
  // (c = 1), whose centre still moves at V. The uniform V itself piles gas against the lid and
  // thins it at the floor: the same run without the stripe is subtracted, which leaves the
  // stripe (the scheme is linear in so small a stripe to within its square, 1e-4). Measured: the
  // centre within 2e-4 of 0.48 in all three cases; checked to 5 % of the shift (4e-3).
  struct Case {
    const char* what;
    bool density;
    std::string transport;
  };
  for (const Case& k : {Case{"u", false, "semi-lagrangian"}, Case{"rho", true, "semi-lagrangian"}, Case{"rho", true, "centred"}}) {
    const int steps = 80;  // t = 0.16
    const float V = 0.5f;
    std::vector<GasState> runs;
    for (float amplitude : {0.01f, 0.0f}) {
      Fixture f({"timestep=manual", "dt=0.002", "k=1", "nu=4e-3", "density_clamp=false", "density_transport=" + k.transport});
      auto sim = f.make();
      const int n = sim->width();
      GasState s{Grid::Constant(n, n, 1), {Grid::Zero(n, n), Grid::Constant(n, n, V)}};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const float stripe = amplitude * float(std::exp(-std::pow(((j + 0.5) / n - 0.4) / 0.06, 2)));
          (k.density ? s.density(j, i) : s.velocity.u(j, i)) += stripe;
        }
      sim->setState(s.density, s.velocity);
      for (int step = 0; step < steps; ++step) sim->step();
      runs.push_back(read(*sim));
    }
    const Grid stripe = k.density ? Grid(runs[0].density - runs[1].density) : Grid(runs[0].velocity.u - runs[1].velocity.u);
    const int n = int(stripe.rows());
    double weight = 0, moment = 0;
    for (int j = 0; j < n; ++j) weight += stripe(j, n / 2), moment += stripe(j, n / 2) * (j + 0.5) / n;
    const double centre = moment / weight, expected = 0.4 + V * steps * 0.002;
    EXPECT_NEAR(centre, expected, 0.05 * V * steps * 0.002)
        << "the stripe of " << k.what << " (" << k.transport << "): its centre in y after t = " << steps * 0.002;
    if (std::getenv("SF_PRINT_TWIN")) std::printf("stripe of %s (%s): centre %.4f, expected %.4f\n", k.what, k.transport.c_str(), centre, expected);
  }
}

TEST(OnePass, StandingSoundWaveTurnsAsTheSchemesEigenvalue) {
  // rho = rho0 (1 + eps cos(k x)), u = 0, k = 4 pi (two wavelengths across): a standing wave along x.
  // The linearised one pass turns it by arg(lambda) a step and keeps |lambda| of its amplitude
  // (one_pass_cpu.h's acousticEigenvalue, the closed form). eps = 1e-3 keeps the nonlinear terms
  // (u.grad rho, the fetch, 1/rho) at 1e-3 of the linear ones. What the linear analysis leaves
  // out is the walls: they zero the edge cells' u, where the wave's u is sin(k dx/2) ~ 10 % of
  // its peak, and that costs the wave a little at each reflection. Measured (period, amplitude
  // after two periods, against the eigenvalue's): at 32^2 -0.9 %, -12 %; at 64^2 -0.34 %, -4.4 %;
  // at 128^2 -0.12 %, -1.5 %: the gap closes as the grid refines, as a wall effect does. At 64^2
  // the period is checked to 1 % and the amplitude to 7 %.
  // rho0 = 2 so that a pressure force not divided by rho would ring sqrt(2) times faster.
  const int n = 64;
  const double rho0 = 2, kStiff = 2, c = std::sqrt(kStiff / rho0), dx = 1.0 / n;
  const double courant = 0.3, viscous = 0.12, dt = courant * dx / c, nu = viscous * dx * dx / dt;
  Fixture f({"resolution=" + std::to_string(n), "rho0=2", "k=2", "density_clamp=false", "timestep=manual", "dt=" + std::to_string(dt), "nu=" + std::to_string(nu)});
  auto sim = f.make();
  const double k = 2 * 2 * kPi;  // two wavelengths across the box
  GasState s{Grid(n, n), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  Grid mode(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mode(j, i) = float(std::cos(k * (i + 0.5) * dx));
      s.density(j, i) = float(rho0 * (1 + 1e-3 * mode(j, i)));
    }
  sim->setState(s.density, s.velocity);
  // The eigenvalue for the step as the solver takes it (dt and nu went through their text).
  const std::complex<double> lambda =
      acousticEigenvalue(c * sim->dt() / dx, f.params.number("nu") * sim->dt() / (dx * dx), k, dx);
  const double expectedPeriod = 2 * kPi / std::arg(lambda);  // in steps
  // The mode's amplitude each step: a cos(n theta + phase) |lambda|^n; its zero crossings give the period.
  std::vector<double> amplitude;
  const int steps = int(2.2 * expectedPeriod);
  for (int step = 0; step <= steps; ++step) {
    const Grid rho = sim->density();
    amplitude.push_back(double(((rho.array() - float(rho0)) * mode.array()).sum()) / (mode.array() * mode.array()).sum());
    sim->step();
  }
  std::vector<double> crossings;  // fractional step of each sign change
  for (size_t t = 1; t < amplitude.size(); ++t)
    if ((amplitude[t - 1] > 0) != (amplitude[t] > 0))
      crossings.push_back(double(t - 1) + amplitude[t - 1] / (amplitude[t - 1] - amplitude[t]));
  ASSERT_GE(crossings.size(), 4u) << "the wave must ring (expected period " << expectedPeriod << " steps)";
  const double period = 2 * (crossings.back() - crossings.front()) / double(crossings.size() - 1);
  EXPECT_NEAR(period, expectedPeriod, 0.01 * expectedPeriod) << "the standing wave's period in steps";
  // The amplitude after two periods against the linearised scheme's: (rho/rho0, u/c) stepped by
  // its matrix [[1, -C s], [C s, 1 - a l]] from (eps, 0) (one_pass_cpu.h), whose eigenvalue lambda is.
  const int twoPeriods = int(std::lround(2 * expectedPeriod));
  const double C = c * sim->dt() / dx, a = f.params.number("nu") * sim->dt() / (dx * dx);
  const double sk = std::sin(k * dx), l = 2 - 2 * std::cos(k * dx);
  double r = 1, w = 0;
  for (int t = 0; t < twoPeriods; ++t) {
    const double rn = r - C * sk * w, wn = w + C * sk * r - a * l * w;
    r = rn, w = wn;
  }
  const double kept = amplitude[twoPeriods] / amplitude[0], expectedKept = r;
  EXPECT_NEAR(kept, expectedKept, 0.07 * std::abs(expectedKept)) << "the wave's amplitude kept after two periods";
  if (std::getenv("SF_PRINT_TWIN"))
    std::printf("period %.3f steps (eigenvalue %.3f), kept %.4f (eigenvalue %.4f)\n", period, expectedPeriod, kept, expectedKept);
}

TEST(OnePass, AutoStepKeepsTheViscosityAheadOfTheSound) {
  // dt = auto takes the damping limit nu/c^2 (one_pass_cpu.h): with little viscosity it binds,
  // and nu dt/dx^2 >= (c dt/dx)^2 holds. The rough state then rings down rather than up, with no
  // density clamp to hide a growth: its acoustic energy, sum (rho0 |u|^2 + c^2 (rho - rho0)^2 /
  // rho0) / 2 (what the linearised step's modes carry), is lower after 300 steps than at the start.
  Fixture f({"k=1", "nu=1e-4", "density_clamp=false"});
  auto sim = f.make();
  const GasState start = testState(sim->width(), 1, 0.05f, false);
  sim->setState(start.density, start.velocity);
  sim->step();
  const sf::cpu::Diagnostics d = sim->diagnose();
  double courant = 0, viscous = 0;
  for (const auto& [name, value] : d.extra) {
    if (name == "courant_acoustic") courant = value;
    if (name == "viscous_number") viscous = value;
  }
  EXPECT_GE(viscous, courant * courant) << "c dt/dx = " << courant << ", nu dt/dx^2 = " << viscous;
  const auto energy = [](const GasState& g) {  // k = 1, rho0 = 1: c^2 = 1
    return 0.5 * double((g.velocity.u.square() + g.velocity.v.square() + (g.density - 1.0f).square()).sum());
  };
  const double first = energy(start);
  for (int k = 0; k < 300; ++k) sim->step();
  EXPECT_LT(energy(read(*sim)), first) << "acoustic energy after 300 steps at dt = auto";
}

TEST(OnePass, OnePassAndSplitAgreeOnASmoothFlow) {
  // The Taylor-Green vortex (scenes/taylor_green.toml: 64^2, amplitude U = 0.05, no effects) run
  // to t = 0.2 s by both solvers with the same manual dt = 2.5e-3 s (c dt/dx = 0.05). They
  // discretise the same equations with the same centred stencils and the same semi-Lagrangian
  // fetch of u, but order the terms differently (split: transport, compression, then the
  // pressure of the new density; the one pass: everything from the old state), a difference of
  // first order in dt; with density_transport = centred the one pass also carries rho without
  // the bilinear fetch's numerical diffusion (about |u| dx / 2, whatever dt). Measured at
  // 64^2: u within 3.1e-5 (semi-lagrangian) and 1.2e-4 (centred); rho within 2.1e-4 and 1.1e-3.
  // The tolerances, 1 % of U (5e-4) for u and 1e-3 / 3e-3 for rho (the vortex's density varies
  // by +-1.25e-2), are 3x or more the measured differences.
  for (const std::string transport : {"semi-lagrangian", "centred"}) {
    std::vector<GasState> results;
    for (const char* solver : {"one-pass", "split"}) {
      Fixture f;
      f.scene = sf::app::Scene::load(sf::sourceRoot() / "chapters/03_one_pass_smoke/scenes/taylor_green.toml");
      f.scene.applyParams(f.params);
      for (const std::string& s : {std::string("solver=") + solver, std::string("timestep=manual"), std::string("dt=2.5e-3"),
                                   "density_transport=" + transport})
        f.params.assign(s);
      auto sim = f.make();
      for (int k = 0; k < 80; ++k) sim->step();
      results.push_back(read(*sim));
    }
    const double du = maxAbsDiff(results[0].velocity.u, results[1].velocity.u);
    const double dv = maxAbsDiff(results[0].velocity.v, results[1].velocity.v);
    const double drho = maxAbsDiff(results[0].density, results[1].density);
    if (std::getenv("SF_PRINT_TWIN"))
      std::printf("one-pass (%s) vs split: |du| %.3g, |dv| %.3g, |drho| %.3g\n", transport.c_str(), du, dv, drho);
    EXPECT_LE(std::max(du, dv), 0.01 * 0.05) << transport << ": max |u difference| after t = 0.2 s (amplitude 0.05)";
    EXPECT_LE(drho, transport == "centred" ? 3e-3 : 1e-3) << transport << ": max |rho difference|";
    EXPECT_GT(maxAbs(results[0].velocity.u), 0.04f) << "the vortex is still there";
  }
}

// ---- refusals ------------------------------------------------------------------------------------

TEST(OnePass, RefusesWhatItCannotRun) {
  auto refuses = [](std::vector<std::string> sets, const std::string& scene, const std::string& says) {
    Fixture f(sets);
    if (!scene.empty()) {
      try {
        f.scene = sf::app::Scene::load(sf::test::scratchFile("bad.toml", scene));
      } catch (const sf::app::UsageError& e) {
        EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
        return;
      }
    }
    try {
      f.make();
      ADD_FAILURE() << "built with " << scene << " and the sets: it should have refused (" << says << ")";
    } catch (const sf::app::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refuses({"smoke_resolution=32"}, "", "smoke_resolution = 32 is below resolution = 64");
  refuses({"jacobi=10"}, "", "solver = split-jacobi only");
  refuses({"solver=split-jacobi"}, "", "jacobi >= 1");
  refuses({}, "[[emitter]]\nx = 1.2\ny = 0.5\n", "bad.toml:2:5: emitter centre (1.2, 0.5) lies outside");
  refuses({}, "[[emitter]]\nx = 0.5\nsmoke = -1\n", "bad.toml:3:9: emitter smoke rate -1");
  refuses({}, "[[emitter]]\nradius = 0\n", "bad.toml:2");
  refuses({}, "[[jet]]\nx = 0.5\ny = 0.5\n", "use an [[emitter]]");
}

// The emitters' push off removes exactly its pass and no field (it makes a program only), and
// built, its pass is there once; without an emitter that has a velocity it builds nothing.
TEST(OnePass, TheEmittersOffRemoveExactlyTheirPass) {
  const std::string jet = sf::test::scratchFile("jet.toml", "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.1\nsmoke = 1\nv = 0.3\n");
  auto built = [&](const std::string& emitters, const std::string& scene) {
    Fixture f({"smoke=true", "emitters=" + emitters});
    f.scene = sf::app::Scene::load(scene);
    auto sim = f.make();
    std::vector<std::string> passes;
    for (const auto& p : sim->passes().passes()) passes.push_back(p.by.empty() ? p.name : p.name + " (" + p.by + ")");
    std::multiset<std::string> fields;
    for (const auto& field : sf::gl::liveFields()) fields.insert(field.name + " " + std::to_string(field.bytes));
    return std::make_pair(passes, fields);
  };
  const auto with = built("true", jet), without = built("false", jet);
  std::vector<std::string> kept = with.first;
  EXPECT_EQ(std::count(kept.begin(), kept.end(), "emitters: velocity (emitters)"), 1);
  kept.erase(std::remove(kept.begin(), kept.end(), "emitters: velocity (emitters)"), kept.end());
  EXPECT_EQ(kept, without.first);
  EXPECT_EQ(with.second, without.second) << "the push allocates no field";
  const std::string still = sf::test::scratchFile("still.toml", "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.1\nsmoke = 1\n");
  EXPECT_EQ(built("true", still).first, built("false", still).first) << "no emitter pushes: nothing built";
}
