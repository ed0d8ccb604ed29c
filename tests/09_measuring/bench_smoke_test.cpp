// The chapter 09 benchmark runs, names the device, and writes the rows and columns the course's
// atlas reads (config, particles, step_ms, dt, cost_s_per_sim_s, density_error, front_error):
// flip-65k, wcsph-65k, fluidcs11-65k and the small dam break's rows, whose fronts it measured, and
// prints the FLIP / WCSPH ratio per simulated second. Timings are written, never judged: only
// that each is a positive number and the cost the step over its dt.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/bench.h"

TEST(Bench09, QuickRunHasEveryLiquidAndItsCost) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench09_measuring", "09.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& csv = bench.csv;
  for (const char* column : {"config", "particles", "step_ms", "dt", "cost_s_per_sim_s", "density_error", "front_error"})
    ASSERT_TRUE(csv.has(column)) << "no column " << column << " in\n" << bench.text;
  const auto row = sf::test::rowOfEachConfig(bench);
  for (const char* config : {"flip-65k", "wcsph-65k", "fluidcs11-65k", "flip-4k", "wcsph-4k", "fluidcs11-4k", "wcsph-16k"})
    EXPECT_TRUE(row.count(config)) << "no row " << config << " in\n" << bench.text;
  const auto config = csv.text("config"), front = csv.text("front_error");
  const auto particles = csv.numbers("particles"), step = csv.numbers("step_ms"), dt = csv.numbers("dt");
  const auto cost = csv.numbers("cost_s_per_sim_s");
  for (size_t r = 0; r < config.size(); ++r) {
    EXPECT_GT(step[r], 0) << config[r];
    EXPECT_GT(dt[r], 0) << config[r];
    EXPECT_NEAR(cost[r], step[r] / 1000 / dt[r], 1e-4 * cost[r]) << config[r] << ": the wall seconds a simulated second takes";
    if (config[r].find("65k") != std::string::npos) EXPECT_GT(particles[r], 65000) << config[r];
    if (config[r].find("-4k") != std::string::npos) EXPECT_NE(front[r], "-") << config[r] << " ran past Martin & Moyce's times";
  }
  EXPECT_TRUE(bench.noted("FLIP / WCSPH per simulated second")) << bench.text;
  EXPECT_NE(bench.run.output.find("FLIP / WCSPH per simulated second"), std::string::npos) << bench.run.output;
}
