// The chapter 05 benchmark runs, names the device, writes the dam break's row for every splat
// method the context has (the fastest as dam-break-65k), the sweeps of r, radius, particles per
// cell and Jacobi iterations of its quick mode, each row split by pass, and prints the 30 steps/s
// target as met or missed; its k sweep (05-compressibility.csv) reads as the issue asks and keeps
// the front near Martin & Moyce's. Timings are written, never judged: only that each is a positive
// number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "support/bench.h"

namespace {

// What compressibility buys (OUT/05-compressibility.csv): the sweep reads as the issue asks
// (support/bench.h), and the front of every run is near Martin & Moyce's at T = 1.997: within
// 10 % at the default k (the physics test's tolerance, reasoned there), within 15 % over the
// sweep (a softer liquid is a faster one: its front runs ahead).
void expectCompressibilityRows(const sf::test::QuickBench& bench) {
  const sf::test::Csv csv = sf::test::expectCompressibilitySweep(bench, "05", true);
  if (!csv.has("front_error")) {
    ADD_FAILURE() << "no front_error column";
    return;
  }
  const auto config = csv.text("config"), error = csv.text("front_error");
  const auto k = csv.numbers("k");
  for (size_t r = 0; r < config.size(); ++r) {
    if (config[r] != "sweep") continue;
    EXPECT_LT(std::abs(std::stod(error[r])), k[r] == 200 ? 0.10 : 0.15) << "front against Martin & Moyce at k " << k[r];
  }
}

}  // namespace

TEST(Bench05, QuickRunHasEveryMethodSweepAndPass) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench05_pic_flip_liquid", "05.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& table = bench.csv;
  const std::string& csv = bench.text;

  const auto config = table.text("config"), method = table.text("method");
  const auto particles = table.numbers("particles"), grid = table.numbers("grid"), radius = table.numbers("radius");
  const auto perCell = table.numbers("particles_per_cell"), rs = table.numbers("r"), jacobi = table.numbers("jacobi");
  std::map<std::string, size_t> row = sf::test::rowOfEachConfig(bench);
  sf::test::expectTimedRows(bench);
  for (size_t k = 0; k < config.size(); ++k) EXPECT_EQ(grid[k], 256) << config[k];

  // The row: the scene's 65,536 particles (8 a cell in the 64 x 128-cell column) at
  // radius 3, r 0.05, no projection.
  ASSERT_TRUE(row.count("dam-break-65k")) << csv;
  const size_t base = row["dam-break-65k"];
  EXPECT_EQ(particles[base], 65536) << csv;
  EXPECT_EQ(radius[base], 3);
  EXPECT_EQ(perCell[base], 8);
  EXPECT_NEAR(rs[base], 0.05, 1e-9);
  EXPECT_EQ(jacobi[base], 0);

  // Every method the context has, one row each; the fastest is dam-break-65k, the others splat-<method>.
  sf::test::expectOneRowPerSplatMethod(bench, "dam-break-65k");

  // The quick sweeps, each the base row with one setting changed, and with the fastest method.
  struct Sweep {
    std::string config;
    double particles, radius, perCell, r, jacobi;
  };
  for (const Sweep& s : {Sweep{"r-1", 65536, 3, 8, 1, 0}, Sweep{"radius-1", 65536, 1, 8, 0.05, 0},
                         Sweep{"ppc-1", 8192, 3, 1, 0.05, 0}, Sweep{"jacobi-10", 65536, 3, 8, 0.05, 10}}) {
    ASSERT_TRUE(row.count(s.config)) << s.config << "\n" << csv;
    const size_t k = row[s.config];
    EXPECT_EQ(method[k], method[base]) << s.config;
    EXPECT_EQ(particles[k], s.particles) << s.config;
    EXPECT_EQ(radius[k], s.radius) << s.config;
    EXPECT_EQ(perCell[k], s.perCell) << s.config;
    EXPECT_NEAR(rs[k], s.r, 1e-9) << s.config;
    EXPECT_EQ(jacobi[k], s.jacobi) << s.config;
  }

  // Every row split by pass: the passes every step has are timed, the projection's only with it.
  for (const std::string pass : {"dt_limits_ms", "splat_ms", "normalise_ms", "forces_ms", "walls_ms", "blend_ms", "move_ms"}) {
    const auto ms = table.numbers(pass);
    for (size_t k = 0; k < ms.size(); ++k) EXPECT_TRUE(std::isfinite(ms[k]) && ms[k] >= 0) << config[k] << ": " << pass << " " << ms[k];
  }
  const auto projection = table.text("projection_ms");
  for (size_t k = 0; k < projection.size(); ++k) {
    if (jacobi[k] == 0) EXPECT_EQ(projection[k], "-") << config[k];
    else EXPECT_GT(std::stod(projection[k]), 0) << config[k];
  }

  // The look's picture passes timed beside the step on the method rows (the sweeps: '-').
  const auto look = table.text("look_ms"), lookOverStep = table.text("look_over_step");
  for (size_t k = 0; k < look.size(); ++k) {
    if (config[k] == "dam-break-65k" || config[k].rfind("splat-", 0) == 0) {
      EXPECT_GT(std::stod(look[k]), 0) << config[k];
      EXPECT_GT(std::stod(lookOverStep[k]), 0) << config[k];
    } else {
      EXPECT_EQ(look[k], "-") << config[k];
    }
  }

  // The notes: the target as met or missed, the split by pass, by method, and each sweep.
  sf::test::expectTargetWithItsVerdict(bench, "target dam-break-65k >= 30 steps/s on llvmpipe: ");
  for (const std::string start : {"dam-break-65k by pass (GPU ms): ", "steps/s by splat method: ", "r ", "radius ",
                                  "particles per cell ", "jacobi ", "look at 1024^2: "})
    EXPECT_TRUE(bench.noted(start)) << start << "\n" << csv;
  expectCompressibilityRows(bench);
}

TEST(Bench05, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench05_pic_flip_liquid") + " --repeats -1").exitCode, 2);
}
