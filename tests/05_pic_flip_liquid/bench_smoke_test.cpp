// The chapter 05 benchmark runs, names the device, writes the dam break's row for every splat
// method the context has (the fastest as dam-break-65k), the sweeps of r, radius, particles per
// cell and Jacobi iterations of its quick mode, each row split by pass, and prints the 30 steps/s
// target as met or missed. Timings are written, never judged: only that each is a positive number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "support/csv.h"
#include "support/run_command.h"

namespace {

bool noted(const sf::test::Csv& table, const std::string& start) {
  return std::any_of(table.comments.begin(), table.comments.end(), [&](const std::string& c) { return c.rfind("note " + start, 0) == 0; });
}

}  // namespace

TEST(Bench05, QuickRunHasEveryMethodSweepAndPass) {
  const std::string dir = sf::test::scratchDir();
  const auto r = sf::test::runCommand(sf::test::program("bench05_pic_flip_liquid") + " --quick --warmup 0 --repeats 1 --out " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = sf::test::readText(dir + "/05.csv");
  const sf::test::Csv table = sf::test::parseCsv(csv);
  const bool renderer = std::any_of(table.comments.begin(), table.comments.end(), [](const std::string& c) { return c.rfind("renderer ", 0) == 0; });
  EXPECT_TRUE(renderer) << csv;

  const auto config = table.text("config"), method = table.text("method");
  const auto particles = table.numbers("particles"), grid = table.numbers("grid"), radius = table.numbers("radius");
  const auto perCell = table.numbers("particles_per_cell"), rs = table.numbers("r"), jacobi = table.numbers("jacobi");
  const auto stepMs = table.numbers("step_ms"), wallMs = table.numbers("step_wall_ms"), stepsPerS = table.numbers("steps_per_s");
  const auto cpuMs = table.numbers("step_cpu_ms");
  std::map<std::string, size_t> row;  // config -> its row
  for (size_t k = 0; k < config.size(); ++k) {
    EXPECT_TRUE(row.emplace(config[k], k).second) << "config " << config[k] << " twice\n" << csv;
    EXPECT_TRUE(std::isfinite(stepMs[k]) && stepMs[k] > 0) << config[k] << ": step_ms " << stepMs[k];
    EXPECT_TRUE(std::isfinite(wallMs[k]) && wallMs[k] > 0) << config[k] << ": step_wall_ms " << wallMs[k];
    EXPECT_TRUE(std::isfinite(cpuMs[k]) && cpuMs[k] >= 0) << config[k] << ": step_cpu_ms " << cpuMs[k];
    // steps_per_s is 1000 / step_wall_ms. The CSV rounds each to 6 significant digits, at most
    // half a unit of the sixth, 5e-6 relative: the product is within 1e-5 relative, 0.01 of 1000.
    EXPECT_NEAR(stepsPerS[k] * wallMs[k], 1000, 0.011) << config[k];
    EXPECT_EQ(grid[k], 256) << config[k];
  }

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
  std::set<std::string> methods;
  for (size_t k = 0; k < config.size(); ++k)
    if (config[k] == "dam-break-65k" || config[k].rfind("splat-", 0) == 0) {
      EXPECT_TRUE(methods.insert(method[k]).second) << method[k] << " twice";
      EXPECT_EQ(particles[k], 65536) << config[k];
      if (config[k] != "dam-break-65k") {
        EXPECT_EQ(config[k], "splat-" + method[k]);
        EXPECT_LE(wallMs[base], wallMs[k]) << "dam-break-65k is the fastest method's row, not " << config[k];
      }
    }
  EXPECT_TRUE(methods.count("rasterizer-instanced") && methods.count("rasterizer-geometry")) << csv;
  if (r.output.find("no atomics or gather rows") == std::string::npos) {
    EXPECT_TRUE(methods.count("atomics-float") || methods.count("atomics-fixed")) << csv;
    EXPECT_TRUE(methods.count("gather")) << csv;
  }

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

  // The notes: the target as met or missed, the split by pass, by method, and each sweep.
  const bool target = noted(table, "target dam-break-65k >= 30 steps/s on llvmpipe: ");
  EXPECT_TRUE(target) << csv;
  EXPECT_TRUE(r.output.find(" steps/s") != std::string::npos && (r.output.find(", met") != std::string::npos ||
                                                                  r.output.find(", missed") != std::string::npos))
      << "the target is printed with its verdict:\n" << r.output;
  for (const std::string start : {"dam-break-65k by pass (GPU ms): ", "steps/s by splat method: ", "r ", "radius ",
                                  "particles per cell ", "jacobi "})
    EXPECT_TRUE(noted(table, start)) << start << "\n" << csv;
}

TEST(Bench05, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench05_pic_flip_liquid") + " --repeats -1").exitCode, 2);
}
