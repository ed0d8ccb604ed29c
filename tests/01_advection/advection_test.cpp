// Chapter 01: each scheme on the GPU against its CPU twin, and what advection must do: keep a
// uniform field uniform, move whole cells exactly, bring the Zalesak disk and the deformed disk
// back (the corrected schemes closer than semi-Lagrangian), and stay within bounds with the limiter.
#include <gtest/gtest.h>

#include <cmath>

#include "advection.h"
#include "advection_cpu.h"
#include "app/session.h"
#include "gl/paths.h"
#include "support/gl_environment.h"
#include "support/grids.h"
#include "support/solver_fixture.h"

using namespace advection;
using sf::app::Registry;
using sf::app::Scene;

namespace {

using Fixture = sf::test::ChapterFixture<Advection, declareParameters>;

Velocity velocityOf(Advection& sim) { return sf::test::velocityOf<Velocity>(sim); }

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// L1 error sum |phi - exact| dx^2 of the current dye (the exact solution must be known).
double l1Error(Advection& sim) {
  Grid e;
  EXPECT_TRUE(sim.exact(&e));
  return double((sim.dye().downloadChannel(0) - e).abs().sum()) * sim.dx() * sim.dx();
}

}  // namespace

// ---- GPU against the CPU twin ------------------------------------------------------------

class TwinTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TwinTest, GpuMatchesCpuTwin) {
  for (const char* limiter : {"limiter=true", "limiter=false"}) {
    Fixture f({"scheme=" + GetParam(), limiter, "flow=rotation", "period=2", "cfl=2.5"});
    auto sim = f.make();
    Grid cpu = sim->dye().downloadChannel(0);
    const Velocity vel = velocityOf(*sim);
    const float h = float(sim->dt() / sim->dx());
    const bool limit = f.params.b("limiter");
    for (int step = 0; step < 30; ++step) {
      sim->step();
      if (GetParam() == "semi-lagrangian") cpu = semiLagrangian(cpu, vel, h);
      if (GetParam() == "maccormack") cpu = macCormack(cpu, vel, h, limit);
      if (GetParam() == "bfecc") cpu = bfecc(cpu, vel, h, limit);
    }
    // Both sides do the same fp32 arithmetic in the same order; the GPU may fuse a multiply
    // and an add that the CPU rounds twice, so each sample differs by a few ulps of values
    // <= 1 (~2e-7). None of the schemes amplifies such differences much (measured: under 1e-6
    // after 30 steps), so 30 steps stay well inside 1e-5. A wrong scheme is off by > 1e-2.
    const Grid gpu = sim->dye().downloadChannel(0);
    EXPECT_LT(maxAbsDiff(gpu, cpu), 1e-5f) << limiter;
    if (GetParam() != "semi-lagrangian") {
      Grid plain = Fixture({"flow=rotation", "period=2", "cfl=2.5"}).make()->dye().downloadChannel(0);
      for (int step = 0; step < 30; ++step) plain = semiLagrangian(plain, vel, h);
      EXPECT_GT(maxAbsDiff(gpu, plain), 1e-2f) << "the correction changed nothing: is it the plain scheme?";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Schemes, TwinTest, ::testing::Values("semi-lagrangian", "maccormack", "bfecc"));


TEST(Velocity, PassMatchesTheFlowFormulas) {
  for (const char* flow : {"translation", "rotation", "vortex", "deformation"}) {
    Fixture f({std::string("flow=") + flow, "period=2"});
    auto sim = f.make();
    for (int step = 0; step < 10; ++step) sim->step();
    // The texture holds the flow at the middle of the last step (RK2 along a time-dependent flow).
    const Velocity gpu = velocityOf(*sim);
    const Velocity cpu = sampleFlow(sim->flow(), 64, sim->time() - 0.5 * sim->dt());
    // fp32 sin/cos of arguments up to 2 pi, and the products: a few ulps of |u| <= 1.5
    // (measured 4e-7 on llvmpipe). A wrong time (one step off) moves the deformation by ~1e-2.
    EXPECT_LT(maxAbsDiff(gpu.u, cpu.u), 1e-5f) << flow;
    EXPECT_LT(maxAbsDiff(gpu.v, cpu.v), 1e-5f) << flow;
  }
}

TEST(Velocity, FlowsAreDivergenceFreeAndTheirPeakSetsTheTimeStep) {
  Fixture f({"flow=vortex", "period=2", "cfl=1"});
  auto sim = f.make();
  const auto d = sim->diagnose();
  // Central differences of a smooth divergence-free field: O(dx^2) truncation only.
  EXPECT_LT(d.divergence_l2, 1e-2);
  EXPECT_NEAR(d.max_speed * sim->dt() / sim->dx(), 1.0, 1e-2) << "dt is as large as cfl = 1 allows";
  EXPECT_LE(d.max_speed * sim->dt() / sim->dx(), 1.0 + 1e-6);
  EXPECT_NEAR(sim->dt() * sim->stepsPerPeriod(), 2.0, 1e-12) << "a whole number of steps makes one period";
}

// ---- what advection must do ---------------------------------------------------------------

TEST(Advection, UniformFieldStaysUniform) {
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"})
    for (const char* flow : {"rotation", "deformation"}) {
      Fixture f({std::string("scheme=") + scheme, std::string("flow=") + flow, "cfl=2.5"});
      auto sim = f.make();
      sim->dye().fill(0.7f);
      for (int step = 0; step < 20; ++step) sim->step();
      const Grid u = sim->dye().downloadChannel(0);
      // Bilinear weights sum to one and the walls repeat the edge cell: every sample is 0.7
      // up to rounding of the weights (GLSL's mix(a, a, t) may differ from a by an ulp).
      EXPECT_NEAR(u.minCoeff(), 0.7f, 2e-7f) << scheme << " " << flow;
      EXPECT_NEAR(u.maxCoeff(), 0.7f, 2e-7f) << scheme << " " << flow;
    }
}

TEST(Advection, WholeCellTranslationIsExact) {
  // h u = dt/dx u whole cells per step: every departure point is a cell centre, and bilinear
  // sampling there returns that cell exactly. 64 cells, T = 1 s.
  struct Case {
    std::vector<std::string> sets;
    int di, dj;  // cells moved per step
  };
  const std::vector<Case> cases = {
      {{"translation_u=0.5", "translation_v=0", "cfl=1"}, 1, 0},      // 32 steps of 1 cell
      {{"translation_u=0", "translation_v=-1", "cfl=2"}, 0, -2},      // 32 steps of 2 cells
      {{"translation_u=0.5", "translation_v=0.5", "cfl=1.41422"}, 1, 1},  // |u| dt/dx = sqrt 2
  };
  Grid start = Grid::Random(64, 64).abs();
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"})
    for (const Case& c : cases) {
      Fixture f({std::string("scheme=") + scheme, "flow=translation", "period=1"});
      for (const auto& s : c.sets) f.params.assign(s);
      auto sim = f.make();
      ASSERT_EQ(sim->stepsPerPeriod(), 32);
      sim->dye().upload(start);
      const int steps = 5;
      for (int step = 0; step < steps; ++step) sim->step();
      const Grid u = sim->dye().downloadChannel(0);
      // Cells whose dye started inside the grid (upstream, the wall feeds in its edge cell).
      // MacCormack's backward step from a cell next to the downstream wall reads beyond the
      // wall, so its correction is wrong there: those cells leave the check too.
      const bool macCormack = std::string(scheme) == "maccormack";
      long wrong = 0, checked = 0;
      for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
          const int i0 = i - steps * c.di, j0 = j - steps * c.dj;
          if (i0 < 0 || j0 < 0 || i0 > 63 || j0 > 63) continue;
          if (macCormack && (i + c.di < 0 || j + c.dj < 0 || i + c.di > 63 || j + c.dj > 63)) continue;
          ++checked;
          wrong += u(j, i) != start(j0, i0);
        }
      EXPECT_GT(checked, 2000) << scheme;
      EXPECT_EQ(wrong, 0) << scheme << ": cells not moved exactly by (" << c.di << ", " << c.dj << ") a step";
    }
}

TEST(Advection, ZalesakCorrectedSchemesBeatSemiLagrangian) {
  // 128 x 128 (the slot is 6.4 cells wide), one revolution at cfl 1.
  std::map<std::string, double> error;
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"}) {
    Fixture f({std::string("scheme=") + scheme, "resolution=128", "flow=rotation", "cfl=1"});
    auto sim = f.make();
    const int steps = sim->stepsPerPeriod();
    for (int step = 0; step < steps; ++step) sim->step();
    EXPECT_NEAR(sim->time(), 2 * M_PI, 1e-9);
    error[scheme] = l1Error(*sim);
    std::printf("Zalesak 128^2, %d steps: %s L1 = %.5f\n", steps, scheme, error[scheme]);
  }
  // Measured 0.061, 0.037 and 0.025 (the disk's area is 0.058). "Smaller" by a clear margin:
  // rounding cannot make up 20 %; a correction that does nothing gives a ratio of 1.
  EXPECT_LT(error["maccormack"], 0.8 * error["semi-lagrangian"]);
  EXPECT_LT(error["bfecc"], 0.8 * error["semi-lagrangian"]);
}

TEST(Advection, LimiterKeepsTheInitialRangeUpToCfl4) {
  for (const char* scheme : {"maccormack", "bfecc"})
    for (const char* cfl : {"cfl=1", "cfl=2", "cfl=4"}) {
      Fixture on({std::string("scheme=") + scheme, cfl}), off({std::string("scheme=") + scheme, cfl, "limiter=false"});
      auto limited = on.make(), free = off.make();
      for (int step = 0; step < 100; ++step) limited->step(), free->step();
      const Grid a = limited->dye().downloadChannel(0), b = free->dye().downloadChannel(0);
      // Clamped to values that are in the field: exactly within the initial [0, 1].
      EXPECT_GE(a.minCoeff(), 0.0f) << scheme << " " << cfl;
      EXPECT_LE(a.maxCoeff(), 1.0f) << scheme << " " << cfl;
      // Without the limiter the correction over- and undershoots at the disk's edges (page 01
      // prints the minima these runs reach, from the book's own runs): the limiter is what keeps
      // the bound.
      EXPECT_LT(b.minCoeff(), -0.03f) << scheme << " " << cfl << " unlimited";
    }
}

TEST(Advection, DeformationReturnsCloseToTheStart) {
  // LeVeque's flow reverses at T/2: at T the exact solution is the initial disk again.
  std::map<std::string, double> atT;
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"}) {
    Fixture f({std::string("scheme=") + scheme});
    f.scene = Scene::load(sf::sourceRoot() / "chapters/01_advection/scenes/deformation.toml");
    f.scene.applyParams(f.params);  // 128 x 128, T = 2
    auto sim = f.make();
    const Grid start = sim->dye().downloadChannel(0);
    const int steps = sim->stepsPerPeriod();
    for (int step = 0; step < steps / 2; ++step) sim->step();
    Grid dummy;
    EXPECT_FALSE(sim->exact(&dummy)) << "no closed form half way";
    const double halfWay = double((sim->dye().downloadChannel(0) - start).abs().sum()) * sim->dx() * sim->dx();
    for (int step = steps / 2; step < steps; ++step) sim->step();
    atT[scheme] = l1Error(*sim);
    std::printf("deformation T = 2, %d steps: %s L1 at T/2 %.4f, at T %.4f\n", steps, scheme, halfWay, atT[scheme]);
    // Half way the dye is a crescent mostly off the disk (L1 ~ 0.14, twice the disk's area);
    // at T it is back on the disk: the difference is a fraction of that (measured 0.33 or less).
    EXPECT_LT(atT[scheme], 0.5 * halfWay) << scheme;
  }
  // Measured 0.046, 0.018, 0.016: the corrected schemes keep the stretched arms sharp.
  EXPECT_LT(atT["maccormack"], 0.6 * atT["semi-lagrangian"]);
  EXPECT_LT(atT["bfecc"], 0.6 * atT["semi-lagrangian"]);
}

// What fp16 keeps is the L1 error; what it does not keep is mass, where the conversion truncates
// (llvmpipe: semi-Lagrangian loses ~8 % of the dye on this turn) — book 01 shows both.
TEST(Advection, Fp16KeepsTheL1ErrorOfFp32) {
  for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"}) {
    Fixture a({std::string("scheme=") + scheme}), b({std::string("scheme=") + scheme, "precision=fp16"});
    auto full = a.make(), half = b.make();
    const int steps = full->stepsPerPeriod();  // one revolution of the Zalesak disk on 64^2
    for (int step = 0; step < steps; ++step) full->step(), half->step();
    const double e32 = l1Error(*full), e16 = l1Error(*half);
    // fp16 keeps 11 significant bits: each write rounds by <= 2^-11 relative and the stored
    // velocity shifts the disk by ~0.1 cell over the turn, both small beside the scheme's own
    // blur of several cells. So the L1 error may move by a few per cent, not more (measured
    // <= 2.3 %); 5 % is the bound. It must move at all, or fp16 was not used.
    EXPECT_NEAR(e16, e32, 0.05 * e32) << scheme;
    EXPECT_GT(maxAbsDiff(full->dye().downloadChannel(0), half->dye().downloadChannel(0)), 1e-4f) << scheme;
  }
}

TEST(Advection, HardwareSamplingAgreesWithBilinearOnLlvmpipe) {
  // Real GPUs filter with ~8-bit weights (an error up to ~1/256 of a cell's jump per sample);
  // llvmpipe filters in fp32, so there the two agree to rounding (measured 2e-7 after 30 steps).
  const bool llvmpipe = sf::test::context().info().renderer.find("llvmpipe") != std::string::npos;
  if (!llvmpipe) GTEST_SKIP() << "hardware filtering is only exact on llvmpipe";
  for (const char* scheme : {"semi-lagrangian", "maccormack"}) {
    Fixture a({std::string("scheme=") + scheme, "cfl=2.5"}), b({std::string("scheme=") + scheme, "cfl=2.5", "sampling=hardware"});
    auto explicitly = a.make(), hardware = b.make();
    for (int step = 0; step < 30; ++step) explicitly->step(), hardware->step();
    EXPECT_LT(maxAbsDiff(explicitly->dye().downloadChannel(0), hardware->dye().downloadChannel(0)), 1e-5f) << scheme;
  }
}

// ---- the solver's bookkeeping ---------------------------------------------------------------

TEST(Solver, EachSchemeBuildsOnlyItsPassesAndFields) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"semi-lagrangian", {"velocity", "advect"}},
      {"maccormack", {"velocity", "forward", "backward", "correct"}},
      {"bfecc", {"velocity", "forward", "backward", "compensate", "advect compensated"}}};
  const size_t cell = 64 * 64 * 4;  // one fp32 channel
  const std::map<std::string, size_t> bytes = {
      {"semi-lagrangian", cell * (2 + 2)},  // dye ping-pong + 2-channel velocity
      {"maccormack", cell * (2 + 2 + 2)},   // + forward, backward
      {"bfecc", cell * (2 + 2 + 3)}};       // + forward, backward, compensated
  for (const auto& [scheme, names] : expected) {
    Fixture f({"scheme=" + scheme});
    auto sim = f.make();
    EXPECT_EQ(sim->passes().names(), names);
    EXPECT_EQ(sim->textureBytes(), bytes.at(scheme)) << scheme;
  }
}

// What --describe lists (app::Session::solverFields, from the registry of live fields): only the
// scheme's own fields, and bytes that add up to the solver's own count, textureBytes().
TEST(Solver, DescribeListsEachSchemesFieldsAndTheirBytes) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"semi-lagrangian", {"dye", "dye", "velocity"}},
      {"maccormack", {"dye", "dye", "velocity", "forward", "backward"}},
      {"bfecc", {"dye", "dye", "velocity", "forward", "backward", "compensated"}}};
  const sf::app::Chapter ch01 = chapter();
  for (const auto& [scheme, names] : expected) {
    Registry params;
    declareParameters(params);
    params.assign("resolution=64");
    params.assign("scheme=" + scheme);
    sf::app::Session session(ch01, params, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
    std::vector<std::string> listed;
    size_t total = 0;
    for (const auto& f : session.solverFields()) listed.push_back(f.name), total += f.bytes;
    EXPECT_EQ(listed, names) << scheme;
    EXPECT_EQ(total, static_cast<Advection&>(session.sim()).textureBytes()) << scheme;
    const std::string text = session.describe();
    EXPECT_NE(text.find("total: " + std::to_string(names.size()) + " fields, " + std::to_string(total) + " bytes"), std::string::npos)
        << text;
    EXPECT_EQ(text.find("forward") != std::string::npos, scheme != "semi-lagrangian") << text;
    EXPECT_EQ(text.find("compensated") != std::string::npos, scheme == "bfecc") << text;
  }
}

TEST(Solver, ExactSolutionOnlyWhereTheClosedFormHolds) {
  auto l1Column = [](Advection& sim) {
    for (const auto& [name, value] : sim.diagnose().extra)
      if (name == "l1_error") return value;
    ADD_FAILURE() << "no l1_error column";
    return 0.0;
  };
  Fixture f({"flow=translation", "translation_u=0.25", "translation_v=0", "period=1"});
  auto sim = f.make();
  for (int step = 0; step < 10; ++step) sim->step();
  Grid e;
  ASSERT_TRUE(sim->exact(&e));
  // The Zalesak disk (the default scene) carried right by u t.
  Grid shifted(64, 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) shifted(j, i) = float(dyeAt({Shape{}}, (i + 0.5) / 64 - 0.25 * sim->time(), (j + 0.5) / 64));
  EXPECT_EQ(maxAbsDiff(e, shifted), 0.0f);
  EXPECT_GT(maxAbsDiff(e, initialDye({Shape{}}, 64)), 0.5f) << "it did move";
  EXPECT_FALSE(std::isnan(l1Column(*sim)));

  sim->paint({0.2f, 0.2f});
  EXPECT_FALSE(sim->exact(&e)) << "painted dye has no closed form";
  EXPECT_TRUE(std::isnan(l1Column(*sim)));

  Fixture g({"flow=vortex"});
  auto vortex = g.make();
  vortex->step();
  EXPECT_FALSE(vortex->exact(&e)) << "the steady vortex has no closed form";
}
