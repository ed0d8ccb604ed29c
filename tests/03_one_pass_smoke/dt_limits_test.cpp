// Chapter 03's dt = auto against the time-step limits worked out here from their formulas, at
// sound speeds well away from 1 (where dx/c, dx/c^2, nu/c and nu/c^2 would be hard to tell
// apart), with gamma = 1 and 7, and with each limit binding in turn. The sound speed comes from
// the equation of state P = k ((rho/rho0)^gamma - 1): c(rho)^2 = dP/drho = k gamma rho^(gamma-1)
// / rho0^gamma, computed here, not by the chapter's helpers.
//   one pass (GCE11's forward Euler in one draw): the sound is taken where it is fastest, at the
//     density clamp's top (GCE11 clamp rho to [0.5, 3] rho0), c_max = c(3 rho0); the limits are
//     acoustic dx / c_max, viscous dx^2 / (4 nu), and damping nu / c_max^2 (the viscosity must
//     out-damp the growth forward Euler gives a sound wave: nu dt / dx^2 >= (c dt / dx)^2).
//     The acoustic one never binds while nu > 0: it would need nu < c dx / 4 (below the
//     viscous) and nu > c dx (below the damping) at once; the test says so.
//   split (chapter 02's passes): acoustic dx / c(max rho) at the state's densest cell, advective
//     dx / max|u|, viscous dx^2 / (4 nu).
// dt = safety x the smallest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "app/errors.h"
#include "one_pass_smoke.h"
#include "support/gl_environment.h"
#include "support/solver_fixture.h"

using namespace one_pass_smoke;

namespace {

constexpr int kN = 64;
constexpr double kDx = 1.0 / kN;
constexpr double kSafety = 0.5;
constexpr double kClampTop = 3.0;  // GCE11's density clamp, in units of rho0

void declareAll(sf::app::Registry& p) { chapter().declareAll(p); }

double soundSpeed(double k, int gamma, double rho0, double rho) {
  return std::sqrt(k * gamma * std::pow(rho, gamma - 1) / std::pow(rho0, gamma));
}

struct Gas {
  double k;
  int gamma;
  double rho0;
};
std::string text(double v);
std::string describe(const Gas& g, double nu) {
  return "k " + text(g.k) + ", gamma " + std::to_string(g.gamma) + ", rho0 " + text(g.rho0) + ", nu " + text(nu);
}

std::string text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::vector<std::string> settings(const Gas& g, double nu, const std::string& solver) {
  std::vector<std::string> sets;
  for (const auto& e : effectSpecs()) sets.push_back(e.name + "=false");
  const std::vector<std::string> more = {"resolution=" + std::to_string(kN), "solver=" + solver, "timestep=auto",
                                         "safety=" + text(kSafety), "k=" + text(g.k), "gamma=" + std::to_string(g.gamma),
                                         "rho0=" + text(g.rho0), "nu=" + text(nu)};
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

enum class Binds { Viscous, Damping };

TEST(DtLimits, OnePassTakesTheViscousOrTheDampingLimitAtItsFastestSound) {
  struct Case {
    Gas gas;
    double nu;
    Binds binds;
  };
  // Each gas twice: a viscosity that lets the damping limit bind, and one that lets the viscous.
  const std::vector<Case> cases = {
      {{0.1, 1, 1.0}, 1e-4, Binds::Damping}, {{0.1, 1, 1.0}, 1e-2, Binds::Viscous},
      {{0.1, 7, 1.0}, 1e-3, Binds::Damping}, {{0.1, 7, 1.0}, 0.9, Binds::Viscous},
      {{10, 1, 2.0}, 1e-3, Binds::Damping},  {{10, 1, 2.0}, 0.5, Binds::Viscous},
      {{10, 7, 2.0}, 1e-2, Binds::Damping},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(describe(c.gas, c.nu));
    const double cMax = soundSpeed(c.gas.k, c.gas.gamma, c.gas.rho0, kClampTop * c.gas.rho0);
    const double acoustic = kDx / cMax, viscous = kDx * kDx / (4 * c.nu), damping = c.nu / (cMax * cMax);
    ASSERT_GT(std::abs(cMax - 1), 0.5) << "the case is meant for a sound speed well away from 1";
    const double bound = c.binds == Binds::Viscous ? viscous : damping;
    ASSERT_LT(bound, std::min({acoustic, c.binds == Binds::Viscous ? damping : viscous})) << "the case does not bind as meant";

    sf::test::SolverFixture<OnePassSmoke> f(declareAll, settings(c.gas, c.nu, "one-pass"));
    auto sim = f.make();
    sim->step();
    // The equation of state holds k and rho0 as fp32 (the shaders' uniforms): 1e-6 relative.
    EXPECT_NEAR(sim->dt(), kSafety * bound, 1e-6 * bound)
        << (c.binds == Binds::Viscous ? "viscous dx^2/(4 nu)" : "damping nu/c_max^2") << " should bind, c_max = " << cMax;
  }
}

TEST(DtLimits, SplitTakesTheAcousticAdvectiveOrViscousLimitOfItsState) {
  // A state with a known densest cell and a known fastest cell: uniform rho0 with one cell at
  // 1.5 rho0, and a uniform flow U but for one cell at 2 U.
  struct Case {
    Gas gas;
    double nu, speed;  // U
    const char* binds;
  };
  const std::vector<Case> cases = {
      {{0.1, 7, 1.0}, 1e-4, 0.0, "acoustic"},  {{10, 1, 2.0}, 1e-4, 0.01, "acoustic"},
      {{0.1, 1, 1.0}, 1e-4, 1.0, "advective"}, {{0.1, 7, 1.0}, 1e-4, 5.0, "advective"},
      {{0.1, 7, 1.0}, 0.5, 0.1, "viscous"},    {{10, 1, 2.0}, 0.9, 0.1, "viscous"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(describe(c.gas, c.nu) + ", U " + text(c.speed));
    sf::test::SolverFixture<OnePassSmoke> f(declareAll, settings(c.gas, c.nu, "split"));
    auto sim = f.make();
    Grid rho = Grid::Constant(kN, kN, float(c.gas.rho0));
    rho(20, 30) = float(1.5 * c.gas.rho0);
    density_pressure::Velocity u{Grid::Constant(kN, kN, float(c.speed)), Grid::Zero(kN, kN)};
    u.u(40, 10) = float(2 * c.speed);
    sim->setState(rho, u);
    sim->step();  // its dt limits pass reads the state back first

    const double cFast = soundSpeed(c.gas.k, c.gas.gamma, c.gas.rho0, 1.5 * c.gas.rho0);
    const double inf = std::numeric_limits<double>::infinity();
    const double acoustic = kDx / cFast, advective = c.speed > 0 ? kDx / (2 * c.speed) : inf, viscous = kDx * kDx / (4 * c.nu);
    const double smallest = std::min({acoustic, advective, viscous});
    const std::string binds = smallest == acoustic ? "acoustic" : (smallest == advective ? "advective" : "viscous");
    ASSERT_EQ(binds, c.binds) << "the case does not bind as meant";
    // The state is stored in fp32: the densest cell's rho and the fastest |u| to ~1e-7.
    EXPECT_NEAR(sim->dt(), kSafety * smallest, 1e-6 * smallest) << binds << " should bind, c at the densest cell " << cFast;
  }
}

// The one pass's advective limit: a gas driven past its sound (buoyancy, fire) must not be carried
// several cells a step, so dt = auto also takes dx / max|u|, max|u| read back at the start of
// the step. A uniform flow U with one cell at 2 U, fast enough that dx / (2 U) is below the
// damping limit; then the same flow at a tenth of the speed, where the damping limit binds again;
// and a manual dt, which stays what it is.
TEST(DtLimits, OnePassTakesTheAdvectiveLimitOfAGasFasterThanItsSound) {
  const Gas gas{0.1, 1, 1.0};
  const double nu = 1e-4;
  const double cMax = soundSpeed(gas.k, gas.gamma, gas.rho0, kClampTop * gas.rho0), damping = nu / (cMax * cMax);
  for (const double speed : {10.0, 1.0}) {
    SCOPED_TRACE("U " + text(speed));
    sf::test::SolverFixture<OnePassSmoke> f(declareAll, settings(gas, nu, "one-pass"));
    auto sim = f.make();
    density_pressure::Velocity u{Grid::Constant(kN, kN, float(speed)), Grid::Zero(kN, kN)};
    u.u(40, 10) = float(2 * speed);
    sim->setState(Grid::Constant(kN, kN, float(gas.rho0)), u);
    sim->step();
    const double advective = kDx / (2 * speed);
    const double smallest = std::min({kDx / cMax, kDx * kDx / (4 * nu), damping, advective});
    ASSERT_EQ(smallest == advective, speed == 10.0) << "the case does not bind as meant";
    EXPECT_NEAR(sim->dt(), kSafety * smallest, 1e-6 * smallest) << (smallest == advective ? "advective dx/max|u|" : "damping nu/c_max^2")
                                                                 << " should bind";
  }
  sf::test::SolverFixture<OnePassSmoke> manual(declareAll, settings(gas, nu, "one-pass"));
  manual.params.assign("timestep=manual");
  manual.params.assign("dt=0.002");
  auto sim = manual.make();
  sim->setState(Grid::Constant(kN, kN, float(gas.rho0)), {Grid::Constant(kN, kN, 10.0f), Grid::Zero(kN, kN)});
  sim->step();
  EXPECT_EQ(sim->dt(), 0.002) << "a manual dt is the dt, however fast the gas";
}

// nu = 0 with the one pass and dt = auto is refused at start-up; the window's slider can reach it
// while the solver runs, and asks refuseLive (Simulation) after each live change: the same
// reason, for a change of nu or of timestep, and nothing for a solver that does not need it.
TEST(DtLimits, OnePassRefusesNoViscosityLiveAsAtStartUp) {
  const Gas gas{0.1, 1, 1.0};
  sf::test::SolverFixture<OnePassSmoke> f(declareAll, settings(gas, 6e-4, "one-pass"));
  auto sim = f.make();
  EXPECT_EQ(sim->refuseLive(f.params), "");
  f.params.assign("nu=0");
  EXPECT_NE(sim->refuseLive(f.params).find("nu = 0 with solver = one-pass and timestep = auto"), std::string::npos);
  EXPECT_THROW(f.make(), sf::app::UsageError) << "the constructor refuses the same";
  f.params.assign("timestep=manual");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "a manual dt does not need the damping limit";
  f.params.assign("timestep=auto");
  EXPECT_NE(sim->refuseLive(f.params), "") << "going back to dt = auto with nu = 0";

  sf::test::SolverFixture<OnePassSmoke> split(declareAll, settings(gas, 6e-4, "split"));
  auto splitSim = split.make();
  split.params.assign("nu=0");
  EXPECT_EQ(splitSim->refuseLive(split.params), "") << "split's dt limits do not divide by nu";
}


// A manual dt the one pass runs within its limits (the plume's gas: k 0.1, nu 6e-4, dt 0.003 s
// below the damping limit nu/c^2 = 0.006 s) is refused live a change that puts it beyond one:
// k raised (a faster sound: nu/c^2 = 6e-4 s at k = 1), gamma raised (c at the clamp's top 3 rho0),
// nu lowered (nu/c^2 = 1e-3 s at 1e-4) or raised past the viscous limit (dx^2/(4 nu) = 6.1e-4 s at
// 0.1), dt itself raised; the window puts each value back, as done here. A change that keeps dt
// within is let through, under dt = auto nothing of this is refused, and a run started beyond the
// limits (a blow-up shown on purpose) is neither refused at start-up nor live.
TEST(DtLimits, OnePassRefusesALiveChangeThatTakesAManualDtBeyondItsLimits) {
  const Gas gas{0.1, 1, 1.0};
  std::vector<std::string> sets = settings(gas, 6e-4, "one-pass");
  sets.insert(sets.end(), {"timestep=manual", "dt=0.003"});
  sf::test::SolverFixture<OnePassSmoke> f(declareAll, sets);
  auto sim = f.make();
  sim->step();
  EXPECT_EQ(sim->refuseLive(f.params), "");
  struct Change {
    std::string set, back, limit;
  };
  for (const Change& c : std::vector<Change>{{"k=1", "k=0.1", "damping"},
                                             {"gamma=7", "gamma=1", "damping"},
                                             {"nu=1e-4", "nu=6e-4", "damping"},
                                             {"nu=0.1", "nu=6e-4", "viscous"},
                                             {"dt=0.01", "dt=0.003", "damping"}}) {
    f.params.assign(c.set);
    const std::string why = sim->refuseLive(f.params);
    EXPECT_NE(why.find("timestep = manual"), std::string::npos) << c.set << ": " << why;
    EXPECT_NE(why.find(c.limit), std::string::npos) << c.set << " should name the " << c.limit << " limit: " << why;
    f.params.assign(c.back);
    EXPECT_EQ(sim->refuseLive(f.params), "") << "back from " << c.set;
  }
  f.params.assign("dt=0.002");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "a smaller dt stays within";
  f.params.assign("timestep=auto");
  f.params.assign("k=1");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "dt = auto follows k";

  std::vector<std::string> beyond = settings(gas, 6e-4, "one-pass");
  beyond.insert(beyond.end(), {"timestep=manual", "dt=0.5"});
  sf::test::SolverFixture<OnePassSmoke> g(declareAll, beyond);
  std::unique_ptr<OnePassSmoke> shown;
  ASSERT_NO_THROW(shown = g.make()) << "a manual dt beyond the limits is the learner's to start with";
  shown->step();
  g.params.assign("k=1");
  EXPECT_EQ(shown->refuseLive(g.params), "") << "a run already beyond its limits: its changes are not refused";
}

}  // namespace
