// Chapter 00: the GPU diffusion pass against its CPU twin, and the invariants of diffusion.
#include <gtest/gtest.h>

#include "diffusion_cpu.h"
#include "hello_grid.h"
#include "gl/paths.h"
#include "support/gl_environment.h"
#include "support/solver_fixture.h"

using namespace hello;
using sf::app::Registry;
using sf::app::Scene;

namespace {

using Fixture = sf::test::ChapterFixture<HelloGrid, declareParameters>;

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

}  // namespace

TEST(HelloGrid, GpuStepMatchesCpuTwin) {
  Fixture f({"diffusivity=0.004"});  // alpha = 0.004 * 0.01 * 64^2 = 0.164: one substep
  auto sim = f.make();
  Grid cpu = sim->field().downloadChannel(0);
  const Substeps sub = substeps(0.004, 0.01, 1.0 / 64);
  ASSERT_EQ(sub.count, 1);
  for (int step = 0; step < 50; ++step) {
    sim->step();
    cpu = diffuseStep(cpu, sub.alpha);
  }
  // Both sides compute the same five-point sum in fp32; the GPU may fuse multiply-adds, so the
  // results differ by rounding only: a few ulps of values <= 1 after 50 steps.
  EXPECT_LT(maxAbsDiff(sim->field().downloadChannel(0), cpu), 1e-5f);
}

TEST(HelloGrid, SubstepsMatchCpuTwinAtLargeAlpha) {
  Fixture f({"diffusivity=0.01", "dt=0.05"});  // alpha = 0.01 * 0.05 * 4096 = 2.05: 9 substeps
  auto sim = f.make();
  Grid cpu = sim->field().downloadChannel(0);
  const Substeps sub = substeps(0.01, 0.05, 1.0 / 64);
  EXPECT_EQ(sub.count, 9);
  EXPECT_LE(sub.alpha, 0.25f);
  for (int step = 0; step < 5; ++step) {
    sim->step();
    for (int k = 0; k < sub.count; ++k) cpu = diffuseStep(cpu, sub.alpha);
  }
  EXPECT_LT(maxAbsDiff(sim->field().downloadChannel(0), cpu), 1e-5f);
}

TEST(HelloGrid, MassIsConservedByTheWalls) {
  Fixture f({"diffusivity=0.01"});
  auto sim = f.make();
  const double m0 = sim->diagnose().mass;
  for (int step = 0; step < 200; ++step) sim->step();
  // Zero-flux walls: every exchange between two cells cancels. fp32 rounding over 4096 cells
  // and 200 steps stays far below 1e-5 relative.
  EXPECT_NEAR(sim->diagnose().mass / m0, 1.0, 1e-5);
}

TEST(HelloGrid, Fp16StorageConservesMassLessWell) {
  Fixture f32({"diffusivity=0.01"}), f16({"diffusivity=0.01", "precision=fp16"});
  auto a = f32.make(), b = f16.make();
  const double m0a = a->diagnose().mass, m0b = b->diagnose().mass;
  for (int step = 0; step < 200; ++step) a->step(), b->step();
  const double driftA = std::abs(a->diagnose().mass / m0a - 1), driftB = std::abs(b->diagnose().mass / m0b - 1);
  // fp16 keeps 11 bits of every write; where the conversion truncates (llvmpipe does), the
  // small increments at the edge of the blobs are lost one way only, and mass drains away.
  EXPECT_GT(driftB, 10 * driftA) << "fp16 drift " << driftB << ", fp32 drift " << driftA;
  EXPECT_EQ(b->diagnose().nan_count, 0);
}

TEST(HelloGrid, MaximumPrincipleHoldsEvenAtHugeDiffusivity) {
  // The hard case: alpha far beyond 1/4 would blow up in one step without substeps.
  Fixture f({"diffusivity=0.01", "dt=0.1", "resolution=128"});  // alpha = 16.4
  auto sim = f.make();
  const Grid u0 = sim->field().downloadChannel(0);
  const float lo = u0.minCoeff(), hi = u0.maxCoeff();
  for (int step = 0; step < 20; ++step) sim->step();
  const Grid u = sim->field().downloadChannel(0);
  EXPECT_EQ(sim->diagnose().nan_count, 0);
  EXPECT_GE(u.minCoeff(), lo - 1e-6f);
  EXPECT_LE(u.maxCoeff(), hi + 1e-6f);
  EXPECT_LT(u.maxCoeff(), hi) << "it did diffuse";
}

TEST(HelloGrid, WithoutSubstepsALargeAlphaBlowsUpAsACheckerboard) {
  // alpha = 0.01 * 0.0125 * 64^2 = 0.512: auto takes 3 passes of 0.17, off one of 0.512, whose
  // checkerboard factor |1 - 8 alpha| = 3.1 per step grows the sharp box edges' finest wiggles
  // by 3.1^30 ~ 5e14 in 30 steps (measured: max 1.3e12).
  Fixture on({"diffusivity=0.01", "dt=0.0125"}), off({"diffusivity=0.01", "dt=0.0125", "substeps=off"});
  auto guarded = on.make(), broken = off.make();
  const float hi = guarded->field().downloadChannel(0).maxCoeff();
  auto extra = [](sf::app::Simulation& sim, const std::string& name) {
    for (const auto& [n, v] : sim.diagnose().extra)
      if (n == name) return v;
    ADD_FAILURE() << "no stats column " << name;
    return 0.0;
  };
  EXPECT_EQ(extra(*guarded, "substeps"), 3);
  EXPECT_EQ(extra(*broken, "substeps"), 1);
  for (int step = 0; step < 30; ++step) guarded->step(), broken->step();
  // Protected: the maximum principle (1e-6: fp32 rounding of values <= 1).
  EXPECT_LE(guarded->field().downloadChannel(0).maxCoeff(), hi + 1e-6f);
  // Unprotected: orders of magnitude beyond the start (the factor 1e3 is far below the 1e12
  // measured, far above anything a stable scheme could reach), still finite...
  const Grid u = broken->field().downloadChannel(0);
  EXPECT_EQ(broken->diagnose().nan_count, 0);
  Eigen::Index j = 0, i = 0;
  const float top = u.maxCoeff(&j, &i);
  EXPECT_GT(top, 1e3f * hi);
  // ... and a checkerboard: the largest cell's four neighbours have the other sign.
  ASSERT_TRUE(i > 0 && j > 0 && i < u.cols() - 1 && j < u.rows() - 1) << "at " << i << ", " << j;
  for (const float nb : {u(j, i - 1), u(j, i + 1), u(j - 1, i), u(j + 1, i)}) EXPECT_LT(nb, 0.0f);
}

TEST(HelloGrid, UniformFieldStaysUniform) {
  Fixture f;
  auto sim = f.make();
  sim->field().fill(0.7f);
  for (int step = 0; step < 20; ++step) sim->step();
  const Grid u = sim->field().downloadChannel(0);
  EXPECT_FLOAT_EQ(u.minCoeff(), 0.7f);
  EXPECT_FLOAT_EQ(u.maxCoeff(), 0.7f);
}

TEST(HelloGrid, SymmetricStartStaysSymmetric) {
  Fixture f;
  f.scene = Scene::load(sf::sourceRoot() / "chapters/00_hello_grid/scenes/centered_disk.toml");
  auto sim = f.make();
  for (int step = 0; step < 30; ++step) sim->step();
  const Grid u = sim->field().downloadChannel(0);
  EXPECT_LT((u - u.rowwise().reverse()).abs().maxCoeff(), 1e-6f) << "mirror in x";
  EXPECT_LT((u - u.colwise().reverse()).abs().maxCoeff(), 1e-6f) << "mirror in y";
  EXPECT_LT((u - u.transpose()).abs().maxCoeff(), 1e-6f) << "mirror in the diagonal";
}

TEST(HelloGrid, BrushMatchesCpuTwin) {
  Fixture f;
  auto sim = f.make();
  Grid cpu = sim->field().downloadChannel(0);
  sf::app::Brush b;
  b.x = 0.3f, b.y = 0.6f;
  sim->paint(b);
  b.erase = true, b.x = 0.35f;
  sim->paint(b);
  const float r = float(f.params.number("brush_radius") * 64), amount = f.params.f("brush_amount");
  paint(cpu, 0.3f * 64, 0.6f * 64, r, amount, 1);
  paint(cpu, 0.35f * 64, 0.6f * 64, r, amount, -1);
  EXPECT_LT(maxAbsDiff(sim->field().downloadChannel(0), cpu), 1e-6f);
  EXPECT_GE(sim->field().downloadChannel(0).minCoeff(), 0.0f);
}

TEST(HelloGrid, NoiseSceneIsDeterministicForASeed) {
  Fixture f;
  f.scene = Scene::load(sf::sourceRoot() / "chapters/00_hello_grid/scenes/noise.toml");
  const Grid a = f.make(5)->field().downloadChannel(0), b = f.make(5)->field().downloadChannel(0),
             c = f.make(6)->field().downloadChannel(0);
  EXPECT_TRUE((a == b).all());
  EXPECT_FALSE((a == c).all());
}

// ---- live refusals -------------------------------------------------------------------------------

// With substeps = off, a run whose one pass keeps alpha = D dt/dx^2 within 1/4 (D 0.005, dt 0.01
// on 64^2: alpha 0.2) is refused live a change that takes it beyond: dt raised (0.02: 0.41), D
// raised (0.01: 0.41); and so is switching the substeps off at a dt that needs them. Each names
// the diffusion limit; the window puts the value back, as done here. With substeps = auto nothing
// is refused (the passes keep alpha within), and a run started beyond the limit is the learner's.
TEST(HelloGrid, ALiveChangeThatTakesTheOnePassBeyondItsLimitIsRefused) {
  Fixture f({"diffusivity=0.005", "dt=0.01", "substeps=off"});
  auto sim = f.make();
  sim->step();
  EXPECT_EQ(sim->refuseLive(f.params), "");
  for (const auto& [set, back] : std::vector<std::pair<std::string, std::string>>{{"dt=0.02", "dt=0.01"},
                                                                                 {"diffusivity=0.01", "diffusivity=0.005"}}) {
    f.params.assign(set);
    const std::string why = sim->refuseLive(f.params);
    EXPECT_NE(why.find("above the diffusion limit 1/4"), std::string::npos) << set << ": " << why;
    f.params.assign(back);
    EXPECT_EQ(sim->refuseLive(f.params), "") << "back from " << set;
  }
  f.params.assign("substeps=auto");
  f.params.assign("dt=0.05");
  EXPECT_EQ(sim->refuseLive(f.params), "") << "substeps = auto keeps every pass within";
  sim->step();
  f.params.assign("substeps=off");
  EXPECT_NE(sim->refuseLive(f.params).find("substeps = off"), std::string::npos) << "switching the substeps off at alpha 1";

  Fixture g({"diffusivity=0.01", "dt=0.05", "substeps=off"});
  auto shown = g.make();
  shown->step();
  g.params.assign("dt=0.1");
  EXPECT_EQ(shown->refuseLive(g.params), "") << "a run started beyond the limit: its changes are not refused";
}
