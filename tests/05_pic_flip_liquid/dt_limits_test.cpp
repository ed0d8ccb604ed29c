// Chapter 05's dt = auto against the limits worked out here, where the sound speed depends on
// the density: the equation of state at gamma = 7, c^2 = k gamma rho^(gamma-1) / rho0^gamma, and
// the paper's literal -k grad(rho) (P' = k rho, so c^2 = k rho). The acoustic limit must be taken
// at the densest cell the liquid reaches (a liquid that is denser than its rest density somewhere
// rings there fastest), which this test finds in the splat the solver dumps, not through the
// chapter's helpers. At gamma = 1 (where the other tests run) c does not depend on the density,
// so there a limit taken at the wrong density cannot show.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "pic_flip.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace pic_flip;

namespace {

constexpr int kN = 32;
constexpr double kSafety = 0.5;

// A pool at rest, 8 particles a cell: its splat is near a uniform fill's density (1 by the
// chapter's units) inside and falls to 0 across the surface. rho0 = 0.6 sets the rest density
// well below it, as a liquid squeezed to 1/0.6 of its rest density would be.
const char* kPool =
    "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.25\nwidth = 0.5\nheight = 0.3\n";

// The chapter's parameters and its effects' switches, as the program declares them.
void declareAll(sf::app::Registry& p) { chapter().declareAll(p); }

const sf::cpu::NamedArray& field(const std::vector<sf::cpu::NamedArray>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return f;
  throw std::runtime_error("no field " + name);
}

TEST(DtLimits, TheAcousticLimitIsTakenAtTheDensestLiquidCell) {
  struct Case {
    const char* pressure;
    int gamma;
    double k;
  };
  for (const Case& c : {Case{"eos", 7, 50.0}, Case{"eos", 3, 200.0}, Case{"paper", 1, 200.0}}) {
    SCOPED_TRACE(std::string("pressure ") + c.pressure + ", gamma " + std::to_string(c.gamma));
    sf::test::SolverFixture<PicFlip> f(declareAll,
                                       {"resolution=" + std::to_string(kN), "particles_per_cell=8", "pressure=" + std::string(c.pressure),
                                        "gamma=" + std::to_string(c.gamma), "k=" + std::to_string(c.k), "rest_density=manual",
                                        "rho0=0.6", "wall_density=false", "timestep=auto", "safety=0.5"});
    f.scene = sf::app::Scene::load(sf::test::scratchFile("pool.toml", kPool));
    auto sim = f.make();
    // The splat dt = auto measured its limits on (the solver's first, of the particles at rest).
    const std::vector<sf::cpu::NamedArray> fields = sim->fields();
    const auto& rho = field(fields, "density");
    double densest = 0;
    for (float v : rho.data) densest = std::max(densest, double(v));
    ASSERT_GT(densest, 1.4 * 0.6) << "the pool is meant to be well above its rest density";
    const double k = c.k, rho0 = 0.6;
    const double sound = std::string(c.pressure) == "paper"
                             ? std::sqrt(k * densest)
                             : std::sqrt(k * c.gamma * std::pow(densest, c.gamma - 1) / std::pow(rho0, c.gamma));
    const double expected = kSafety * (1.0 / kN) / sound;  // at rest: the advective limit is infinite
    // k and rho0 are fp32 in the solver (uniforms), the density fp32 as read back: 1e-5 relative.
    EXPECT_NEAR(sim->dt(), expected, 1e-5 * expected) << "c at the densest cell (rho " << densest << ") is " << sound;
  }
}

// A manual dt the liquid runs within its acoustic limit (the pool at the defaults, eos at gamma
// 1: c = sqrt(k / rho0), dx/c about 2.2e-3 s at 32^2, against dt 1e-3 s) is refused live a change
// that takes it beyond: k raised fivefold (dx/c falls by sqrt 5), gamma 7 (c grows by sqrt 7 at
// least), dt itself; the window puts each value back, as done here. A change that keeps dt
// within is let through, under dt = auto nothing of this is refused, and a run started beyond
// the limit (a burst shown on purpose) is neither refused at start-up nor live.
TEST(DtLimits, ALiveChangeThatTakesAManualDtBeyondTheAcousticLimitIsRefused) {
  const std::vector<std::string> sets = {"resolution=" + std::to_string(kN), "particles_per_cell=8", "k=200", "gamma=1",
                                         "timestep=manual", "dt=1e-3"};
  sf::test::SolverFixture<PicFlip> f(declareAll, sets);
  f.scene = sf::app::Scene::load(sf::test::scratchFile("pool.toml", kPool));
  auto sim = f.make();
  sim->step();
  const double limit = (1.0 / kN) / std::sqrt(200.0 / sim->restDensity());
  ASSERT_GT(limit, 1.5e-3) << "the case is meant to start within the limit";
  EXPECT_EQ(sim->refuseLive(f.params), "");
  for (const auto& [set, back] : std::vector<std::pair<std::string, std::string>>{{"k=1000", "k=200"}, {"gamma=7", "gamma=1"},
                                                                                  {"dt=0.004", "dt=1e-3"}}) {
    f.params.assign(set);
    const std::string why = sim->refuseLive(f.params);
    EXPECT_NE(why.find("acoustic limit"), std::string::npos) << set << ": " << why;
    f.params.assign(back);
    EXPECT_EQ(sim->refuseLive(f.params), "") << "back from " << set;
  }
  f.params.assign("dt=1.4e-3");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "a dt still within the limit " << limit;
  f.params.assign("timestep=auto");
  f.params.assign("k=1000");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "dt = auto follows k";

  std::vector<std::string> beyond = sets;
  beyond.push_back("dt=0.01");
  sf::test::SolverFixture<PicFlip> g(declareAll, beyond);
  g.scene = f.scene;
  std::unique_ptr<PicFlip> shown;
  ASSERT_NO_THROW(shown = g.make()) << "a manual dt beyond the limit is the learner's to start with";
  shown->step();
  g.params.assign("k=1000");
  EXPECT_EQ(shown->refuseLive(g.params), "") << "a run already beyond its limit: its changes are not refused";
}

}  // namespace
