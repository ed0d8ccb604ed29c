// Chapter 02: every GPU pass against its CPU twin, one pass at a time from the same input, in
// the configurations that change what the passes do; the exact projection (CG) against the
// discrete divergence it must zero; and the claims density_pressure_cpu.h makes about the
// discretisation (the gas at rest is an exact fixed point, the Jacobi residual never grows,
// the conservative form keeps mass to rounding, the limits and the checkerboard indicator).
// The physics (wave speed, decay rates, hard cases) is judged in physics_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <functional>
#include <iterator>
#include <limits>
#include <set>

#include "density_pressure.h"
#include "density_pressure_cpu.h"
#include "gl/paths.h"
#include "support/gl_environment.h"
#include "support/grids.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace density_pressure;

namespace {

// The chapter's parameters and its effects' switches and parameters, as the program declares them.
void declareChapter(sf::app::Registry& p) { chapter().declareAll(p); }
using Fixture = sf::test::ChapterFixture<DensityPressure, declareChapter>;

Velocity velocityOf(DensityPressure& sim) { return sf::test::velocityOf<Velocity>(sim); }

float maxAbs(const Grid& g) { return g.abs().maxCoeff(); }
float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// A state that gives every pass something to do: smooth waves of density and velocity, and a
// deterministic cell-to-cell roughness (a hash of the cell), so that a stencil reading the wrong
// neighbour, or a wall rule reading the wrong side, shows. With `extremes`, a few cells far
// outside [0.5, 3] rho0, for the density clamp.
GasState roughState(int n, float rho0, float speed, bool extremes) {
  GasState s{Grid(n, n), {Grid(n, n), Grid(n, n)}};
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const unsigned h = (unsigned(i) * 73856093u) ^ (unsigned(j) * 19349663u);
      const double noise = double(h % 1000) / 1000.0 - 0.5;  // in [-0.5, 0.5)
      s.density(j, i) = float(rho0 * (1 + 0.05 * std::sin(2 * pi * x) * std::cos(3 * pi * y) + 0.02 * noise));
      s.velocity.u(j, i) = float(speed * (std::sin(pi * x) * std::cos(2 * pi * y) + 0.3 * noise));
      s.velocity.v(j, i) = float(speed * (std::cos(3 * pi * x) * std::sin(pi * y) - 0.2 * noise));
    }
  if (extremes) {
    s.density(10, 10) = 0.2f * rho0, s.density(30, 40) = 4.0f * rho0, s.density(0, 5) = 0.3f * rho0;
    s.density(63, 63) = 3.5f * rho0;
  }
  return s;
}

// What a GPU pass changed, against what its twin makes of the same input.
struct Snapshot {
  Grid rho, p;
  Velocity u;
};
Snapshot snapshot(DensityPressure& sim) {
  return {sim.density().downloadChannel(0), sim.pressureField().downloadChannel(0), velocityOf(sim)};
}

// Both sides do the same fp32 operations in the same order; the GPU may fuse a multiply and an
// add that the CPU rounds twice, and llvmpipe divides by multiplying with a reciprocal, so one
// result differs by a few ulps of the largest value it is made of (~1e-7 relative). 1e-5 of
// the field's scale (and at least 1e-5 absolute) allows for that with margin; a wrong stencil,
// sign, wall rule or coefficient is off by 1e-3 of the scale or more (the roughness of the test
// state is 2 % of rho0 and 30 % of the speed). Measured on llvmpipe: at most 2 % of this
// tolerance (continuity, advection), many passes exactly equal (SF_PRINT_TWIN=1 prints them).
// `floor` is the scale below which a field counts as small (1 for rho and u, k for P).
void expectClose(const Grid& gpu, const Grid& cpu, const std::string& what, float floor = 1) {
  const float tolerance = 1e-5f * std::max(floor, maxAbs(cpu));
  if (std::getenv("SF_PRINT_TWIN")) std::printf("%-40s %.3g of the tolerance\n", what.c_str(), maxAbsDiff(gpu, cpu) / tolerance);
  EXPECT_LT(maxAbsDiff(gpu, cpu), tolerance) << what << " (largest |value| " << maxAbs(cpu) << ")";
}

struct Config {
  std::vector<std::string> sets;
  std::string scene;  // a scene file's text ("" none: the pulse)
  bool extremes = false;
};

void runPassByPass(const Config& config, int steps) {
  Fixture f(config.sets);
  f.params.assign("resolution=64");
  if (!config.scene.empty()) f.scene = sf::app::Scene::load(sf::test::scratchFile("scene.toml", config.scene));
  auto sim = f.make();
  const float rho0 = f.params.f("rho0");
  const GasState start = roughState(64, rho0, 0.3f, config.extremes);
  sim->setState(start.density, start.velocity);
  const EquationOfState eos = sim->equationOfState();
  const auto form = Continuity(f.params.i("continuity"));
  const auto scheme = VelocityScheme(f.params.i("velocity_scheme"));
  const float dx = float(sim->dx());
  int compared = 0;

  for (int step = 0; step < steps; ++step) {
    Snapshot in = snapshot(*sim);  // the input of the next compared pass
    for (const sf::gl::Pass& pass : sim->passes().passes()) {
      const std::string& name = pass.name;
      const std::string where = name + ", step " + std::to_string(step);
      Grid divBefore, phiBefore;
      if (name == "jacobi") divBefore = sim->divergenceField().downloadChannel(0);
      if (name == "project") phiBefore = sim->phi().downloadChannel(0);
      pass.run();
      // The first passes of MacCormack and of the advective continuity write fields of their
      // own; they are judged together with the pass that finishes them.
      if (name == "advect velocity: forward" || name == "advect velocity: backward" || name == "continuity: transport")
        continue;
      const float dt = float(sim->dt());
      Snapshot out = snapshot(*sim);
      if (name == "dt limits") {
        const double speed = std::sqrt((in.u.u.square() + in.u.v.square()).maxCoeff());
        const TimeStepLimits l = timeStepLimits(sim->dx(), soundSpeedAt(eos, in.rho.maxCoeff()), speed, f.params.number("nu"));
        const double expected = f.params.choice("timestep") == "auto" ? f.params.number("safety") * l.smallest() : f.params.number("dt");
        EXPECT_NEAR(sim->dt(), expected, 1e-6 * expected) << where;  // max|u| in double of the same floats
      } else if (name == "advect velocity" || name == "advect velocity: correct") {
        const Velocity cpu = advectVelocity(in.u, dt / dx, scheme, f.params.b("limiter"));
        expectClose(out.u.u, cpu.u, where + " u"), expectClose(out.u.v, cpu.v, where + " v");
      } else if (name == "continuity") {
        expectClose(out.rho, continuity(in.rho, in.u, dt, dx, form, f.params.b("density_clamp"), rho0), where);
      } else if (name == "equation of state") {
        expectClose(out.p, pressure(in.rho, eos), where, eos.k);
      } else if (name == "pressure gradient") {
        const Velocity cpu = pressureGradientStep(in.u, in.p, in.rho, dt, dx, rho0);
        expectClose(out.u.u, cpu.u, where + " u"), expectClose(out.u.v, cpu.v, where + " v");
      } else if (name == "viscosity") {
        const Velocity cpu = viscosityStep(in.u, f.params.f("nu"), dt, dx);
        expectClose(out.u.u, cpu.u, where + " u"), expectClose(out.u.v, cpu.v, where + " v");
      } else if (name == "jet") {
        Velocity cpu = in.u;
        Grid rho = in.rho;
        for (const Jet& j : sim->scene().jets)
          applyJet(cpu, rho, float(j.x), float(j.y), float(j.radius), float(j.u), float(j.v), rho0);
        expectClose(out.u.u, cpu.u, where + " u"), expectClose(out.u.v, cpu.v, where + " v");
        expectClose(out.rho, rho, where + " rho");
      } else if (name == "walls") {
        const Velocity cpu = walls(in.u);
        EXPECT_EQ(maxAbsDiff(out.u.u, cpu.u), 0.0f) << where << ": a copy and four zeroed edges are exact";
        EXPECT_EQ(maxAbsDiff(out.u.v, cpu.v), 0.0f) << where;
      } else if (name == "divergence") {
        expectClose(sim->divergenceField().downloadChannel(0), divergence(in.u, dx), where, maxAbs(in.u.u) / dx);
      } else if (name == "jacobi") {
        Grid phi = Grid::Zero(64, 64);
        for (int k = 0; k < f.params.i("jacobi"); ++k) phi = jacobiStep(phi, divBefore, dx);
        // Each iteration averages (a contraction): rounding does not grow, it adds a few ulps of
        // |phi| per iteration, so the 1e-5 relative bound holds for the 20 iterations run here.
        expectClose(sim->phi().downloadChannel(0), phi, where, 0);
      } else if (name == "project") {
        const Velocity cpu = subtractGradient(in.u, phiBefore, dx);
        expectClose(out.u.u, cpu.u, where + " u"), expectClose(out.u.v, cpu.v, where + " v");
      } else {
        ADD_FAILURE() << "no twin for pass \"" << name << "\": add it here";
      }
      ++compared;
      in = std::move(out);
    }
  }
  EXPECT_GT(compared, 0);
}

}  // namespace

// ---- each pass against its twin ---------------------------------------------------------------

TEST(Twin, SemiLagrangianAdvectiveLinear) {
  runPassByPass({{"velocity_scheme=semi-lagrangian", "continuity=advective", "gamma=1", "nu=1e-3"}, "", false}, 3);
}

TEST(Twin, MacCormackConservativeTaitClampedWithJetsAndJacobi) {
  runPassByPass({{"velocity_scheme=maccormack", "limiter=true", "continuity=conservative", "gamma=7", "pressure_clamp=true",
                  "nu=5e-4", "projection=true", "jacobi=20"},
                 "[[jet]]\nx = 0.05\ny = 0.5\nradius = 0.06\nu = 0.4\nv = 0.1\n\n[[jet]]\nx = 0.7\ny = 0.95\nradius = 0.04\nu = 0\nv = -0.3\n",
                 false},
                2);
}

TEST(Twin, MacCormackUnlimitedDensityClampManualDt) {
  runPassByPass({{"velocity_scheme=maccormack", "limiter=false", "continuity=advective", "gamma=3", "density_clamp=true",
                  "k=4", "rho0=2", "timestep=manual", "dt=0.003", "projection=true", "jacobi=5"},
                 "",
                 true},
                2);
}

// Running the passes one by one above is running a step: the same passes, in order.
TEST(Twin, StepRunsThePassListInItsOrder) {
  Fixture f({"velocity_scheme=maccormack", "continuity=advective", "projection=true", "jacobi=3"});
  f.scene = sf::app::Scene::load(sf::test::scratchFile("jet.toml", "[[jet]]\nx = 0.1\ny = 0.5\nradius = 0.05\nu = 0.2\nv = 0\n"));
  EXPECT_EQ(f.make()->passes().names(),
            (std::vector<std::string>{"dt limits", "advect velocity: forward", "advect velocity: backward",
                                      "advect velocity: correct", "continuity: transport", "continuity", "equation of state",
                                      "pressure gradient", "viscosity", "jet", "walls", "divergence", "jacobi", "project"}));
  Fixture plain({"continuity=conservative"});
  EXPECT_EQ(plain.make()->passes().names(),
            (std::vector<std::string>{"dt limits", "advect velocity", "continuity", "equation of state", "pressure gradient",
                                      "viscosity", "walls"}))
      << "no jet, no MacCormack, no projection: none of their passes";
}

// ---- the projection -----------------------------------------------------------------------------

TEST(Projection, ConjugateGradientZeroesTheDivergenceJacobiUses) {
  const GasState s = roughState(32, 1, 1, false);
  const float dx = 1.0f / 32;
  const double before = divergenceL2(s.velocity, dx);
  ASSERT_GT(before, 1.0) << "the test velocity must have a divergence to remove";
  const ExactProjection exact = projectExact(s.velocity, dx);
  EXPECT_LT(exact.residual, 1e-9);
  // phi is solved in double and rounded to float; G phi then differs from the double answer
  // by ~1e-7 of |G phi| <~ |u| = 1, and D turns that into ~1e-7 / dx = 3e-6 per cell. So the
  // divergence left is ~1e-6 of what was there; any other Laplacian (the compact five-point one,
  // a wrong wall rule) leaves ~10 % of it.
  EXPECT_LT(divergenceL2(exact.velocity, dx), 1e-5 * before);
  // The exact phi is the fixed point of the Jacobi step: L is D G.
  const Grid div = divergence(s.velocity, dx);
  EXPECT_LT(maxAbsDiff(jacobiStep(exact.phi, div, dx), exact.phi), 1e-5f * std::max(1.0f, maxAbs(exact.phi)));
}

TEST(Projection, JacobiResidualNeverGrowsAndHeadsForTheExactProjection) {
  // The residual of Jacobi on L = D G is the divergence after projecting; L's diagonal is the
  // same in every cell, so each iteration multiplies each eigenmode of the residual by a factor
  // of size <= 1: its L2 cannot grow.
  const GasState s = roughState(32, 1, 1, false);
  const float dx = 1.0f / 32;
  double last = divergenceL2(s.velocity, dx);
  const double start = last;
  for (int k : {1, 2, 5, 10, 20, 40, 80, 160}) {
    const double d = divergenceL2(projectJacobi(s.velocity, dx, k), dx);
    EXPECT_LE(d, last * (1 + 1e-6)) << k << " iterations";
    last = d;
  }
  EXPECT_LT(last, 0.5 * start) << "160 iterations remove at least half of the divergence";
}

// ---- the discretisation's promises --------------------------------------------------------

TEST(Discretisation, GasAtRestIsAnExactFixedPointOfEveryConfiguration) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"continuity=advective", "gamma=1"},
        {"continuity=conservative", "gamma=7", "velocity_scheme=maccormack", "projection=true", "jacobi=10", "pressure_clamp=true", "density_clamp=true"},
        {"continuity=advective", "gamma=3", "velocity_scheme=maccormack", "limiter=false", "rho0=2.5", "k=7"}}) {
    Fixture f(sets);
    f.params.assign("resolution=32");
    f.scene = sf::app::Scene::load(sf::test::scratchFile("rest.toml", "[params]\nnu = 1e-3\n"));
    auto sim = f.make();
    for (int step = 0; step < 50; ++step) sim->step();
    const Grid rho = sim->density().downloadChannel(0);
    const Velocity u = velocityOf(*sim);
    // Exactly: every difference of a uniform field is 0, (rho0/rho0)^gamma - 1 is 0.
    EXPECT_EQ((rho - f.params.f("rho0")).abs().maxCoeff(), 0.0f) << sets[0] << " " << sets[1];
    EXPECT_EQ(maxAbs(u.u) + maxAbs(u.v), 0.0f) << sets[0] << " " << sets[1];
    EXPECT_EQ(maxAbs(sim->pressureField().downloadChannel(0)), 0.0f);
  }
}

TEST(Discretisation, ConservativeFormKeepsMassToRoundingAdvectiveDoesNot) {
  double drift[2];
  for (int form = 0; form < 2; ++form) {
    Fixture f({form ? "continuity=conservative" : "continuity=advective", "resolution=32"});
    auto sim = f.make();
    const GasState s = roughState(32, 1, 0.3f, false);
    sim->setState(s.density, s.velocity);
    const double m0 = sim->diagnose().mass;
    for (int step = 0; step < 100; ++step) sim->step();
    drift[form] = std::abs(sim->diagnose().mass / m0 - 1);
  }
  // fp32 sums of 1024 cells of ~1 and 100 steps of fluxes that cancel pairwise: ~1e-7 per step
  // at most, so 1e-5; the semi-Lagrangian transport of a 2 % rough field moves mass by ~1e-4.
  EXPECT_LT(drift[1], 1e-5) << "conservative";
  EXPECT_GT(drift[0], 10 * drift[1]) << "the advective form's drift should be measurably larger";
}

TEST(Discretisation, CheckerboardIndicatorMeasuresTheOddEvenModes) {
  Grid smooth(16, 16), checker(16, 16), mixed(16, 16);
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      smooth(j, i) = float(1 + 0.1 * std::sin(3.14159265 * (i + 0.5) / 16));
      checker(j, i) = ((i + j) % 2) ? 0.9f : 1.1f;
      mixed(j, i) = smooth(j, i) + (((i) % 2) ? -0.05f : 0.05f);  // a (-1)^i stripe on the smooth field
    }
  EXPECT_NEAR(checkerboard(checker), 1.0, 1e-9);
  EXPECT_LT(checkerboard(smooth), 0.01);
  EXPECT_EQ(checkerboard(Grid::Constant(16, 16, 1.0f)), 0.0);
  // The stripe's variance is 0.05^2 = 0.0025, the sine's ~0.1^2/2 - its mean^2 = 0.0009:
  // about three quarters of the variance is odd-even.
  const double share = checkerboard(mixed);
  EXPECT_GT(share, 0.6);
  EXPECT_LT(share, 0.85);
}

TEST(Discretisation, TimeStepLimitsAndTheBindingOne) {
  const TimeStepLimits l = timeStepLimits(0.01, 2.0, 0.5, 1e-3);
  EXPECT_DOUBLE_EQ(l.acoustic, 0.005);
  EXPECT_DOUBLE_EQ(l.advective, 0.02);
  EXPECT_DOUBLE_EQ(l.viscous, 0.025);
  EXPECT_EQ(l.binding(), TimeStepLimits::Acoustic);
  EXPECT_EQ(timeStepLimits(0.01, 0.1, 0.5, 1e-3).binding(), TimeStepLimits::Advective);
  EXPECT_EQ(timeStepLimits(0.01, 0.1, 0.5, 1.0).binding(), TimeStepLimits::Viscous);
  const TimeStepLimits rest = timeStepLimits(0.01, 1.0, 0.0, 0.0);
  EXPECT_TRUE(std::isinf(rest.advective) && std::isinf(rest.viscous));
  EXPECT_EQ(rest.binding(), TimeStepLimits::Acoustic);
  EXPECT_DOUBLE_EQ(soundSpeed({4, 2, 7, false}), std::sqrt(14.0));
  // dP/drho of P = k ((rho/rho0)^7 - 1) at rho = 2 rho0: 7 k 2^6 / rho0.
  EXPECT_NEAR(soundSpeedAt({4, 2, 7, false}, 4.0), std::sqrt(7.0 * 4 * 64 / 2), 1e-12);
  EXPECT_DOUBLE_EQ(soundSpeedAt({4, 2, 1, false}, 4.0), std::sqrt(2.0)) << "linear: the same everywhere";
  EXPECT_EQ(soundSpeedAt({4, 2, 7, true}, 1.0), 0.0) << "clamped: no pressure below rho0, no sound"; 
}

TEST(Discretisation, ManualDtBeyondALimitRunsAndStatusSaysByHowMuch) {
  Fixture f({"timestep=manual", "dt=0.05", "resolution=32", "k=1"});
  auto sim = f.make();
  // dx/c = 1/32 s; 0.05 s is 1.6 times that.
  const std::string status = sim->status();
  EXPECT_NE(status.find("EXCEEDS the acoustic limit by 1.6x"), std::string::npos) << status;
  sim->step();
  EXPECT_DOUBLE_EQ(sim->dt(), 0.05);
  Fixture fine({"resolution=32"});
  const std::string autoStatus = fine.make()->status();
  EXPECT_NE(autoStatus.find("dt = auto = 0.5 x acoustic"), std::string::npos) << autoStatus;
  EXPECT_EQ(autoStatus.find("EXCEEDS"), std::string::npos) << autoStatus;
}

// The mouse pushes the gas (the stir pass, outside the pass list: the window calls paint()).
TEST(Twin, StirringMatchesItsTwin) {
  for (bool erase : {false, true}) {
    Fixture f({"brush_radius=0.2", "stir_gain=30"});
    auto sim = f.make();
    const GasState s = roughState(64, 1, 0.3f, false);
    sim->setState(s.density, s.velocity);
    sim->paint(sf::app::Brush{0.3f, 0.6f, 0.02f, -0.01f, erase});
    Velocity cpu = s.velocity;
    stir(cpu, 0.3f, 0.6f, 0.02f, -0.01f, 0.2f, 30.0f, erase);
    const Velocity gpu = velocityOf(*sim);
    expectClose(gpu.u, cpu.u, erase ? "erase u" : "stir u"), expectClose(gpu.v, cpu.v, erase ? "erase v" : "stir v");
    // The push is 30 x 0.02 = 0.6 domain/s at the centre: the brush did something.
    EXPECT_GT(maxAbsDiff(gpu.u, s.velocity.u), erase ? 0.1f : 0.5f);
  }
}

// What is not needed is not allocated: the projection off allocates no divergence or phi, semi-Lagrangian
// no MacCormack fields, the conservative form no transported density.
TEST(Fields, OnlyTheChosenPassesAllocate) {
  const size_t cell = 64 * 64 * 4;  // one fp32 channel of the 64^2 test grid, in bytes
  auto bytes = [](std::vector<std::string> sets) { return Fixture(sets).make()->textureBytes(); };
  // velocity 2 x 2 channels, density 2, pressure 1, transported density 1
  EXPECT_EQ(bytes({"continuity=advective"}), (4 + 2 + 1 + 1) * cell);
  EXPECT_EQ(bytes({"continuity=conservative"}), (4 + 2 + 1) * cell);
  EXPECT_EQ(bytes({"continuity=conservative", "projection=true", "jacobi=1"}), (4 + 2 + 1 + 1 + 2) * cell) << "+ divergence, 2 x phi";
  EXPECT_EQ(bytes({"continuity=conservative", "velocity_scheme=maccormack"}), (4 + 2 + 1 + 4) * cell) << "+ 2 x 2 channels";
  EXPECT_EQ(bytes({"continuity=conservative", "precision=fp16"}), (4 + 2 + 1) * cell / 2);
}

// The acoustic limit is real. Linearised about rest, the step is the forward-backward scheme
// rho' = rho - dt rho0 D u, u' = u - dt (c^2/rho0) G rho'; a mode of the central differences has
// frequency w = c sqrt(sin^2 kx dx + sin^2 ky dx) / dx <= c sqrt(2) / dx, and the scheme is stable
// while w dt <= 2, that is dt <= sqrt(2) dx / c (von Neumann). dx/c, the cell-a-step rule the
// limits report, lies inside that with a margin; 1.3 dx/c still runs, 1.6 dx/c blows up (within
// 20 steps: 120 are enough to tell).
TEST(Discretisation, PulseBlowsUpPastSqrtTwoTimesTheAcousticLimitAndNotBefore) {
  for (double factor : {1.3, 1.6}) {
    Fixture f({"resolution=32", "timestep=manual", "dt=" + std::to_string(factor / 32), "nu=0"});
    auto sim = f.make();  // the pulse, c = 1 domain/s
    long nan = 0;
    for (int step = 0; step < 120 && nan == 0; ++step) {
      sim->step();
      if (step % 20 == 19) nan = sim->diagnose().nan_count;
    }
    if (factor < std::sqrt(2.0)) {
      EXPECT_EQ(nan, 0) << factor << " dx/c is inside the bound";
      EXPECT_LT(sim->diagnose().max_speed, 0.1) << "and the pulse's speed stays that of a weak sound wave";
    } else {
      EXPECT_GT(nan, 0) << factor << " dx/c is past sqrt(2) dx/c: the fastest modes grow every step";
    }
  }
}

TEST(Scene, BumpsAndBoxesAddToTheRestDensityAndTaylorGreenIsFreeSlip) {
  GasScene scene;
  scene.boxes.push_back({0.25, 0.25, 0.25, 0.25, 9});    // a 10x step over cells 4..11 of 32
  scene.bumps.push_back({0.75, 0.75, 0.1, 0.5});
  const GasState s = initialState(scene, 32, {1, 2, 1, false});
  EXPECT_FLOAT_EQ(s.density(8, 8), 20.0f) << "10 rho0 inside the box";
  EXPECT_FLOAT_EQ(s.density(8, 12), 2.0f) << "rho0 just outside it";
  EXPECT_FLOAT_EQ(s.density(16, 16), 2.0f);
  EXPECT_GT(s.density(23, 23), 2.0f * 1.4f) << "the bump's peak, near 1.5 rho0";
  EXPECT_EQ(s.velocity.u.abs().maxCoeff(), 0.0f);

  GasScene tg;
  tg.taylorGreen = {true, 0.2, 1, true};
  const GasState v = initialState(tg, 32, {1, 1, 1, false});
  // u = U sin(pi x) cos(pi y): largest in the cells nearest x = 1/2 along the south and north
  // walls, and the flow through each wall vanishes (the edge cells' normal velocity is
  // U sin(pi dx/2), small).
  const double pi = 3.14159265358979;
  EXPECT_NEAR(v.velocity.u.abs().maxCoeff(), 0.2 * std::sin(pi * 15.5 / 32) * std::cos(pi * 0.5 / 32), 1e-6);
  EXPECT_LT(v.velocity.u.col(0).abs().maxCoeff(), 0.2 * 0.05);
  // Balanced: the density is highest where the pressure of the vortex is, at the corners.
  EXPECT_GT(v.density(0, 0), v.density(16, 16));
}

// ---- the projection as an effect ------------------------------------------------------------------

namespace {

// What a solver built: its passes as --describe names them ("jacobi (projection)": the effect
// that added it in brackets) and its fields by name and bytes (gl::liveFields while it lives).
struct Built {
  std::vector<std::string> passes;
  std::multiset<std::string> fields;
};
Built builtWith(const std::vector<std::string>& sets) {
  auto sim = Fixture(sets).make();
  Built b;
  for (const auto& p : sim->passes().passes()) b.passes.push_back(p.by.empty() ? p.name : p.name + " (" + p.by + ")");
  for (const auto& f : sf::gl::liveFields()) b.fields.insert(f.name + " " + std::to_string(f.bytes));
  return b;
}

}  // namespace

// Switching the projection off removes its three passes and its fields (divergence, phi twice:
// 64^2 fp32 each) and nothing else; the other passes keep their order. Under each velocity
// scheme and continuity form, since those change what else is built.
TEST(Effects, TheProjectionOffRemovesExactlyItsPassesAndFields) {
  const std::string cell = std::to_string(64 * 64 * 4);
  for (const std::string scheme : {"semi-lagrangian", "maccormack"})
    for (const std::string form : {"advective", "conservative"}) {
      const std::vector<std::string> base = {"velocity_scheme=" + scheme, "continuity=" + form, "jacobi=4"};
      std::vector<std::string> on = base, off = base;
      on.push_back("projection=true"), off.push_back("projection=false");
      const Built with = builtWith(on), without = builtWith(off);
      std::vector<std::string> kept, removed;
      for (const auto& p : with.passes) (p.size() > 13 && p.substr(p.size() - 13) == " (projection)" ? removed : kept).push_back(p);
      EXPECT_EQ(removed, (std::vector<std::string>{"divergence (projection)", "jacobi (projection)", "project (projection)"}))
          << scheme << ", " << form;
      EXPECT_EQ(kept, without.passes) << scheme << ", " << form << ": the projection took or moved another pass";
      std::multiset<std::string> extra;
      std::set_difference(with.fields.begin(), with.fields.end(), without.fields.begin(), without.fields.end(),
                          std::inserter(extra, extra.end()));
      EXPECT_EQ(extra, (std::multiset<std::string>{"divergence " + cell, "phi " + cell, "phi " + cell})) << scheme << ", " << form;
      EXPECT_TRUE(std::includes(with.fields.begin(), with.fields.end(), without.fields.begin(), without.fields.end()))
          << scheme << ", " << form << ": the projection off allocated a field the projection on does not";
      for (const std::string& f : without.fields)
        EXPECT_TRUE(f.rfind("divergence ", 0) != 0 && f.rfind("phi ", 0) != 0) << scheme << ", " << form << ": off, yet " << f;
    }
}

// The effect is the chapter's, listed with its switch and its parameter. A registry with no
// switch (declareParameters': the benchmark's, chapter 03's) keeps the old spelling: jacobi > 0
// runs the projection, jacobi = 0 none.
TEST(Effects, TheProjectionIsTheChaptersOnlyEffectOffByDefaultAndJacobiStillWorksWithoutItsSwitch) {
  const std::vector<sf::app::EffectSpec> e = effects();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "projection");
  EXPECT_FALSE(e[0].onByDefault);
  Fixture f;
  EXPECT_TRUE(f.params.has("jacobi"));
  EXPECT_EQ(f.params.param("jacobi").group, "projection");
  EXPECT_TRUE(f.make()->effectNames().empty()) << "off by default";
  sf::test::SolverFixture<DensityPressure> core(declareParameters, {});
  EXPECT_FALSE(core.params.has("projection"));
  EXPECT_TRUE(core.make()->effectNames().empty()) << "jacobi = 0: no projection";
  core.params.assign("jacobi=3");
  auto old = core.make();
  EXPECT_EQ(old->effectNames(), std::vector<std::string>{"projection"}) << "jacobi = 3 without a switch";
  EXPECT_EQ(old->passes().names().back(), "project");
}

// ---- live refusals of a manual dt ------------------------------------------------------------------

// A manual dt the gas runs within its limits (at rest, k 1, rho0 1: c = 1, dx/c = 1/64 s; nu
// 1e-4: dx^2/(4 nu) = 0.61 s; dt 0.005 s) is refused live a change that puts it beyond one: k
// raised (c = 4: dx/c = 0.0039 s), nu raised (0.1: dx^2/(4 nu) = 6.1e-4 s), dt itself raised past
// dx/c; the window puts each value back, as done here. A change that keeps dt within is let
// through, under dt = auto nothing is refused, and a run started beyond the limits (a blow-up
// shown on purpose) is neither refused at start-up nor live.
TEST(DtLimits, ALiveChangeThatTakesAManualDtBeyondALimitIsRefused) {
  Fixture f({"timestep=manual", "dt=0.005", "k=1", "rho0=1", "gamma=1", "nu=1e-4"});
  auto sim = f.make();
  sim->step();
  EXPECT_EQ(sim->refuseLive(f.params), "");
  struct Change {
    std::string set, back, limit;
  };
  for (const Change& c : std::vector<Change>{{"k=16", "k=1", "acoustic dx/c"},
                                             {"nu=0.1", "nu=1e-4", "viscous dx^2/(4nu)"},
                                             {"dt=0.02", "dt=0.005", "acoustic dx/c"}}) {
    f.params.assign(c.set);
    const std::string why = sim->refuseLive(f.params);
    EXPECT_NE(why.find("timestep = manual"), std::string::npos) << c.set << ": " << why;
    EXPECT_NE(why.find(c.limit), std::string::npos) << c.set << " should name the " << c.limit << " limit: " << why;
    f.params.assign(c.back);
    EXPECT_EQ(sim->refuseLive(f.params), "") << "back from " << c.set;
  }
  f.params.assign("k=2");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "c = 1.41: dx/c = 0.011 s, still above dt";
  f.params.assign("timestep=auto");
  f.params.assign("k=16");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "dt = auto follows k";

  Fixture g({"timestep=manual", "dt=0.05", "k=1"});
  std::unique_ptr<DensityPressure> shown;
  ASSERT_NO_THROW(shown = g.make()) << "a manual dt beyond the limits is the learner's to start with";
  shown->step();
  g.params.assign("k=16");
  EXPECT_EQ(shown->refuseLive(g.params), "") << "a run already beyond its limits: its changes are not refused";
}
