// Chapter 09's GPU passes against their CPU twin (wcsph_cpu.cpp): the counting sort's cell lists
// against a brute-force binning (cell edges, outside the box, all in one cell), and a few whole
// steps of the small dam break (dt, density, accelerations, positions); the seeding and the two
// configurations' constants against their definitions; the program's solver switch and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "bins.h"
#include "measuring.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"
#include "wcsph.h"

using namespace measuring;
using namespace measuring::test;

namespace {

struct Fixture : sf::test::SceneFixture<Wcsph, chapter> {
  explicit Fixture(std::vector<std::string> sets = {}, const std::string& sceneFile = "dam_break_small.toml")
      : SceneFixture("chapters/09_measuring/scenes/", sets, sceneFile) {}
};

}  // namespace

TEST(GpuSort, EqualsBruteForceBinning) {
  Fixture f;
  auto s = f.make();
  const int across = s->cellGrid().across;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> xy;
  for (int p = 0; p < 2000; ++p) xy.push_back(u(rng)), xy.push_back(u(rng));
  for (int k = 0; k <= across; ++k) xy.push_back(float(k) / float(across)), xy.push_back(float(k % 5) / float(across));  // on cell edges
  xy.insert(xy.end(), {-0.2f, 0.5f, 1.3f, 0.5f, 0.5f, -3.0f, 2.0f, 2.0f, -1.0f, -1.0f, 1.0f, 1.0f, 0.0f, 0.0f});  // outside the box, corners
  const Points x = pointsOf(xy);
  s->setParticles(x, Points::Zero(x.rows(), 2));
  s->sortOnly();
  const CellLists l = s->readCellLists();
  EXPECT_EQ(listsOf(l, across * across), bruteForceBins(x, across));
  EXPECT_EQ(l.start.back(), int(x.rows()));
  const CellLists twin = countingSort(x, s->cellGrid());
  EXPECT_EQ(l.cellOfParticle, twin.cellOfParticle);
  EXPECT_EQ(l.counts, twin.counts);
  EXPECT_EQ(l.start, twin.start);
}

TEST(GpuSort, AllInOneCell) {
  Fixture f;
  auto s = f.make();
  std::vector<float> xy;
  for (int p = 0; p < 3000; ++p) xy.push_back(0.5f + 1e-4f * float(p % 13)), xy.push_back(0.5f + 1e-4f * float(p % 7));
  const Points x = pointsOf(xy);
  s->setParticles(x, Points::Zero(x.rows(), 2));
  s->sortOnly();
  const int across = s->cellGrid().across;
  EXPECT_EQ(listsOf(s->readCellLists(), across * across), bruteForceBins(x, across));
}

TEST(Seeding, TheSmallDamBreakIsALatticeOfTheColumn) {
  Fixture f;
  auto s = f.make();
  const Constants& k = s->constants();
  EXPECT_FLOAT_EQ(k.spacing, float(1 / (64 * std::sqrt(8.0))));
  const Points x = s->particles().positions();
  // The lattice points (i + 1/2) dp inside the box [0, 0.25] x [0, 0.5].
  const int columns = int(std::floor(0.25 / k.spacing - 0.5)) + 1, rows = int(std::floor(0.5 / k.spacing - 0.5)) + 1;
  EXPECT_EQ(x.rows(), columns * rows);
  EXPECT_LE(x.col(0).maxCoeff(), 0.25f);
  EXPECT_LE(x.col(1).maxCoeff(), 0.5f);
  // config = wcsph: c0 = 10 sqrt(2 g H), gamma 7, h = 1.3 dp, and the kernel's support inside a cell.
  const double height = double(x.col(1).maxCoeff() - x.col(1).minCoeff()) + k.spacing;
  EXPECT_NEAR(k.c0, 10 * std::sqrt(2 * 9.81 * height), 1e-3);
  EXPECT_EQ(k.gamma, 7);
  EXPECT_NEAR(k.h, 1.3 * k.spacing, 1e-7);
  EXPECT_GE(1.0 / s->cellGrid().across, 2 * k.h);
}

TEST(Seeding, FluidCS11KeepsTheSamplesMachScale) {
  // The sample: B = 200 Pa, gamma 3, rho0 1000 (c0 = sqrt(gamma B / rho0)), gravity 0.5 and a
  // block of 128 rows at 0.0045 m; its c0 over its fall speed sqrt(2 g H) is kept here.
  Fixture f({"config=fluidcs11"});
  auto s = f.make();
  const Constants& k = s->constants();
  const Points x = s->particles().positions();
  const double height = double(x.col(1).maxCoeff() - x.col(1).minCoeff()) + k.spacing;
  const double ratio = std::sqrt(3 * 200.0 / 1000) / std::sqrt(2 * 0.5 * 128 * 0.0045);
  EXPECT_NEAR(k.c0 / std::sqrt(2 * 9.81 * height), ratio, 1e-4);
  EXPECT_EQ(k.gamma, 3);
  EXPECT_NEAR(k.h, 0.012 / 0.0045 / 2 * k.spacing, 1e-7);
  EXPECT_LT(k.dtMax, 0.005);
}

TEST(GpuTwin, FortyStepsOfTheSmallDamBreak) {
  // Forty steps of the dam break on both: the sums run over the same neighbours in another order
  // (the atomics'), so they agree to float rounding, a few units in the last place of each term,
  // which the steps carry on. Tolerances: density 1e-5 relative, positions 1e-6 m (a lattice
  // spacing is 5e-3 m; an explicit Euler drift in place of the symplectic one is off by about
  // n^2 dt^2 g / 2, tens of times that), accelerations 1e-3 of the largest.
  Fixture f;
  auto s = f.make();
  State twin;
  twin.x = s->particles().positions(), twin.v = s->particles().velocities();
  for (int n = 0; n < 40; ++n) {
    s->step();
    const double dt = step(twin, s->constants());
    EXPECT_NEAR(s->dt(), dt, 1e-6 * dt) << "step " << n;
  }
  const Eigen::VectorXf rho = s->readDensity();
  EXPECT_LT(((rho - twin.rho).array().abs() / kRho0).maxCoeff(), 1e-5f);
  const Points a = s->readAccelerations();
  EXPECT_LT((a - twin.a).abs().maxCoeff(), 1e-3 * twin.a.abs().maxCoeff());
  EXPECT_LT((s->particles().positions() - twin.x).abs().maxCoeff(), 1e-6f);
  EXPECT_LT((s->particles().velocities() - twin.v).abs().maxCoeff(), 1e-4f * float(maxNorm(twin.v)));
  std::printf("GPU against twin after 40 steps: positions within %.3g m, velocities %.3g m/s\n",
              double((s->particles().positions() - twin.x).abs().maxCoeff()), double((s->particles().velocities() - twin.v).abs().maxCoeff()));
  EXPECT_GT(maxNorm(twin.v), 0.0) << "the column did start to fall";
}

TEST(Program, RunsBothSolversFromOneScene) {
  for (const char* solver : {"wcsph", "flip"}) {
    const std::string run = sf::test::program("ch09_measuring") + " --headless --set solver=" + solver;
    const sf::test::CommandResult steps = sf::test::runCommand(run + " --steps 3 2>&1");
    EXPECT_EQ(steps.exitCode, 0) << steps.output;
    const sf::test::CommandResult r = sf::test::runCommand(run + " --describe 2>&1");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    if (std::string(solver) == "wcsph")
      for (const char* pass : {"count", "scan", "scatter", "density", "forces", "integrate"})
        EXPECT_NE(r.output.find(pass), std::string::npos) << "--describe lists " << pass << ":\n" << r.output;
    else
      EXPECT_NE(r.output.find("splat"), std::string::npos) << "solver=flip runs chapter 05's passes:\n" << r.output;
  }
}

TEST(Program, RefusesASceneWithoutLiquid) {
  const std::string file = sf::test::scratchFile("empty.toml", "[params]\nresolution = 32\n");
  sf::test::expectRefused(sf::test::program("ch09_measuring") + " --headless --steps 1 --scene " + file, {"seeds no particle"});
}
