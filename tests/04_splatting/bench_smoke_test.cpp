// The chapter 04 benchmark runs, names the device, writes a row for every method at every radius
// and particle count of its quick mode, and notes the crossovers and the paper's configuration
// against the budget. Timings are written, never judged: only that each is a positive number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "support/bench.h"

TEST(Bench04, QuickRunHasEveryMethodRadiusAndCount) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench04_splatting", "04.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& table = bench.csv;
  const std::string& csv = bench.text;
  const auto& r = bench.run;
  const auto method = table.text("method"), layout = table.text("layout");
  const auto particles = table.numbers("particles"), radius = table.numbers("radius");
  const auto ms = table.text("splat_ms");  // "-" in a stage row, which has its wall time only

  // llvmpipe has compute shaders and float atomics: all four methods. A context without them
  // has fewer, and the benchmark says so on its output.
  const std::set<std::string> methods(method.begin(), method.end());
  EXPECT_TRUE(methods.count("rasterizer")) << csv;
  if (r.output.find("no atomics or gather rows") == std::string::npos) {
    EXPECT_TRUE(methods.count("atomics-fixed")) << csv;
    EXPECT_TRUE(methods.count("gather")) << csv;
  }

  std::set<std::tuple<std::string, double, double>> uniform;  // (method, particles, radius)
  for (size_t k = 0; k < method.size(); ++k) {
    if (method[k].find(':') == std::string::npos) {
      const double t = std::stod(ms[k]);
      EXPECT_TRUE(std::isfinite(t) && t > 0) << "row " << k << ": splat_ms " << ms[k];
    }
    if (layout[k] == "uniform") uniform.insert({method[k], particles[k], radius[k]});
  }
  // Quick mode: the cost against radius at 16k particles, and the paper's 65k at radius 3, for
  // every method (the gather's stages below).
  for (const std::string& m : methods) {
    if (m.find(':') != std::string::npos) continue;
    for (double l : {1.0, 3.0, 5.0}) EXPECT_TRUE(uniform.count({m, 16384.0, l})) << m << ", radius " << l << "\n" << csv;
    EXPECT_TRUE(uniform.count({m, 65536.0, 3.0})) << m << ", 65536 particles at radius 3\n" << csv;
  }
  EXPECT_TRUE(std::find(layout.begin(), layout.end(), "clump") != layout.end()) << "the clumped layout, where contention shows";

  // The notes: the fastest method per count, and the paper's configuration against 15 ms.
  auto noted = [&](const std::string& start) {
    return std::any_of(table.comments.begin(), table.comments.end(), [&](const std::string& c) { return c.rfind("note " + start, 0) == 0; });
  };
  EXPECT_TRUE(noted("16384 particles, fastest: ")) << csv;  // of the methods timed at that count
  EXPECT_TRUE(noted("65536 particles, fastest: ")) << csv;
  EXPECT_TRUE(noted("65536 particles at radius 3 on 256^2: fastest ")) << csv;
  EXPECT_NE(r.output.find("ms budget"), std::string::npos) << "the budget is printed too:\n" << r.output;

  // The plain CPU loop, timed on every case a method is: each row's vs_cpu_loop is its wall time
  // over the loop's for the same layout, count and radius (1 for the loop itself).
  EXPECT_TRUE(methods.count("cpu-loop")) << csv;
  const auto wall = table.numbers("splat_wall_ms"), ratio = table.numbers("vs_cpu_loop");
  std::map<std::tuple<std::string, double, double>, double> loopMs;
  for (size_t k = 0; k < method.size(); ++k)
    if (method[k] == "cpu-loop") loopMs[{layout[k], particles[k], radius[k]}] = wall[k];
  for (size_t k = 0; k < method.size(); ++k) {
    const auto loop = loopMs.find({layout[k], particles[k], radius[k]});
    ASSERT_NE(loop, loopMs.end()) << "no cpu-loop row for row " << k << "\n" << csv;
    EXPECT_NEAR(ratio[k], wall[k] / loop->second, 1e-3 * ratio[k]) << "row " << k << "\n" << csv;
  }
  EXPECT_TRUE(noted("65536 particles at radius 3 on 256^2: cpu-loop ")) << csv;
  // The gather at the paper's configuration, whole and by stage.
  if (methods.count("gather")) {
    for (const char* m : {"gather", "gather:sort", "gather:sum"}) EXPECT_TRUE(uniform.count({m, 65536.0, 3.0})) << m << "\n" << csv;
  }
}

TEST(Bench04, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench04_splatting") + " --warmup -1").exitCode, 2);
}
