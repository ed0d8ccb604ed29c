// The chapter 06 benchmark runs (its gravity sweep, 06-compressibility.csv, self-similar in g: see
// expectCompressibilityRows), names the device, writes the waves row for every splat method the
// context has (the fastest as waves-41k) and the eulerian variant's, each split by pass, the
// accuracy rows against Ritter for both variants and the quick sweeps, and prints the 60 steps/s
// target as met or missed. Timings are written, never judged: only that each is a positive
// number. The accuracy is judged only as far as a number can be wrong whatever the solver: an
// L1 error of the height is positive and below the water's whole cross-section (physics_test.cpp
// measures the solver against Ritter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "support/bench.h"

namespace {

// What compressibility buys, chapter 06's way (OUT/06-compressibility.csv): gravity swept, no
// density error ('-'). The dam break is self-similar in g: the speeds scale with sqrt(g h0), the
// auto dt with 1/sqrt(g h0) and Ritter's time with it, so every run takes the same steps (one
// more or less where T falls on a step, by rounding) to the same shape: the Froude number and Ritter's relative L1 are the same in every row (to 1 %: the
// runs differ by fp32 rounding only), and only the time scale, so the realtime factor, changes.
void expectCompressibilityRows(const sf::test::QuickBench& bench) {
  const sf::test::Csv csv = sf::test::expectCompressibilitySweep(bench, "06", false);
  if (!csv.has("ritter_rel")) {
    ADD_FAILURE() << "no ritter_rel column";
    return;
  }
  const auto config = csv.text("config"), density = csv.text("density_error"), rel = csv.text("ritter_rel");
  const auto froude = csv.numbers("mach"), steps = csv.numbers("steps");
  size_t first = config.size();
  for (size_t r = 0; r < config.size(); ++r) {
    EXPECT_EQ(density[r], "-") << "shallow water has no density error";
    if (config[r] != "sweep") continue;
    if (first == config.size()) first = r;
    EXPECT_NEAR(steps[r], steps[first], 1) << "row " << r << " (the last step may fall either side of T by rounding)";
    EXPECT_NEAR(froude[r], froude[first], 0.01 * froude[first]) << "row " << r;
    EXPECT_NEAR(std::stod(rel[r]), std::stod(rel[first]), 0.01 * std::stod(rel[first])) << "row " << r;
  }
}

}  // namespace

TEST(Bench06, QuickRunHasEveryMethodVariantAccuracyRowAndPass) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench06_shallow_water", "06.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& table = bench.csv;
  const std::string& csv = bench.text;

  const auto config = table.text("config"), scene = table.text("scene"), solver = table.text("solver"), method = table.text("method");
  const auto particles = table.numbers("particles"), grid = table.numbers("grid"), radius = table.numbers("radius");
  const auto across = table.numbers("particles_across"), steps = table.numbers("steps");
  std::map<std::string, size_t> row = sf::test::rowOfEachConfig(bench);
  sf::test::expectTimedRows(bench);
  for (size_t k = 0; k < config.size(); ++k) {
    EXPECT_GE(steps[k], 1) << config[k];
    EXPECT_EQ(solver[k] == "particles", particles[k] > 0) << config[k] << ": particles only in the particles variant";
  }

  // The row: the waves scene's 41k particles (203 across, less any dry lattice cells) on 256^2 at radius 3.
  ASSERT_TRUE(row.count("waves-41k")) << csv;
  const size_t base = row["waves-41k"];
  EXPECT_EQ(scene[base], "waves");
  EXPECT_EQ(solver[base], "particles");
  EXPECT_GT(particles[base], 40000) << csv;
  EXPECT_LE(particles[base], 203 * 203) << csv;
  EXPECT_EQ(grid[base], 256);
  EXPECT_EQ(radius[base], 3);
  EXPECT_EQ(across[base], 203);

  // Every method the context has, one row each; the fastest is waves-41k, the others splat-<method>.
  sf::test::expectOneRowPerSplatMethod(bench, "waves-41k");

  // The eulerian variant on the same scene and grid: no particles, no splat method.
  ASSERT_TRUE(row.count("waves-eulerian")) << csv;
  const size_t e = row["waves-eulerian"];
  EXPECT_EQ(solver[e], "eulerian");
  EXPECT_EQ(method[e], "-");
  EXPECT_EQ(grid[e], 256);

  // Each row split by pass: a variant's own passes timed, the other's '-'.
  for (const std::string pass : {"dt_limits_ms", "splat_ms", "normalise_ms", "surface_ms", "forces_ms", "walls_ms", "blend_ms", "move_ms",
                                 "advect_ms", "continuity_ms"}) {
    const auto ms = table.text(pass);
    const bool particlesOnly = pass == "splat_ms" || pass == "normalise_ms" || pass == "blend_ms" || pass == "move_ms";
    const bool eulerianOnly = pass == "advect_ms" || pass == "continuity_ms";
    for (size_t k = 0; k < ms.size(); ++k) {
      const bool has = solver[k] == "particles" ? !eulerianOnly : !particlesOnly;
      if (!has) {
        EXPECT_EQ(ms[k], "-") << config[k] << ": " << pass;
      } else {
        EXPECT_TRUE(std::isfinite(std::stod(ms[k])) && std::stod(ms[k]) >= 0) << config[k] << ": " << pass << " " << ms[k];
      }
    }
  }

  // The look's cost in the timing rows (waves-*, splat-*), none in the accuracy rows.
  const auto lookMs = table.text("look_ms"), lookPerStep = table.text("look_per_step");
  for (size_t k = 0; k < config.size(); ++k) {
    if (scene[k] == "waves") {
      EXPECT_TRUE(std::isfinite(std::stod(lookMs[k])) && std::stod(lookMs[k]) >= 0) << config[k] << ": look_ms " << lookMs[k];
      EXPECT_TRUE(std::isfinite(std::stod(lookPerStep[k])) && std::stod(lookPerStep[k]) >= 0) << config[k] << ": look_per_step " << lookPerStep[k];
    } else {
      EXPECT_EQ(lookMs[k], "-") << config[k];
      EXPECT_EQ(lookPerStep[k], "-") << config[k];
    }
  }

  // The accuracy rows: both variants and the quick sweeps on the dry dam break, each with its
  // settings, all at one time; timing rows have none.
  const auto ritterT = table.text("ritter_t"), l1 = table.text("ritter_l1"), rel = table.text("ritter_rel");
  struct Accuracy {
    std::string config, solver;
    double grid, radius, across;
  };
  double t = -1;
  for (const Accuracy& a : {Accuracy{"ritter-particles", "particles", 64, 3, 51}, Accuracy{"ritter-eulerian", "eulerian", 64, 3, 51},
                            Accuracy{"radius-2", "particles", 64, 2, 51}, Accuracy{"across-32", "particles", 64, 3, 32},
                            Accuracy{"resolution-32", "particles", 32, 3, 51}, Accuracy{"eulerian-resolution-32", "eulerian", 32, 3, 51}}) {
    ASSERT_TRUE(row.count(a.config)) << a.config << "\n" << csv;
    const size_t k = row[a.config];
    EXPECT_EQ(scene[k], "dam_break_dry") << a.config;
    EXPECT_EQ(solver[k], a.solver) << a.config;
    EXPECT_EQ(grid[k], a.grid) << a.config;
    if (a.solver == "particles") {
      EXPECT_EQ(radius[k], a.radius) << a.config;
      EXPECT_EQ(across[k], a.across) << a.config;
      EXPECT_EQ(method[k], method[base]) << a.config << ": the fastest method";
    }
    ASSERT_NE(ritterT[k], "-") << a.config;
    if (t < 0) t = std::stod(ritterT[k]);
    // The time the heights belong to: T, within a step (the particles: the splat of the last step's start).
    EXPECT_NEAR(std::stod(ritterT[k]), t, 0.1 * t) << a.config;
    EXPECT_GT(std::stod(ritterT[k]), 0) << a.config;
    EXPECT_GT(std::stod(l1[k]), 0) << a.config << ": a discrete solution is never exact";
    EXPECT_LT(std::stod(rel[k]), 1) << a.config << ": an error larger than the whole water";
    EXPECT_GT(steps[k], 5) << a.config << ": run to T, not a few steps";
  }
  for (size_t k = 0; k < config.size(); ++k)
    if (scene[k] == "waves") {
      EXPECT_EQ(ritterT[k], "-") << config[k];
    }

  // The notes: the target with its verdict, the split by pass, by method, the variants, each sweep.
  sf::test::expectTargetWithItsVerdict(bench, "target waves-41k >= 60 steps/s on llvmpipe: ");
  for (const std::string start : {"waves-41k by pass (GPU ms): ", "steps/s by splat method: ", "particles against eulerian: ",
                                  "radius ", "particles_across ", "resolution ", "eulerian resolution "})
    EXPECT_TRUE(bench.noted(start)) << start << "\n" << csv;
  expectCompressibilityRows(bench);
}

TEST(Bench06, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench06_shallow_water") + " --repeats -1").exitCode, 2);
}
