// The chapter 01 benchmark runs, names the device, and its accuracy columns order the schemes
// as the theory says. Timings are written, never judged.
#include <algorithm>
#include <gtest/gtest.h>
#include <map>

#include "support/bench.h"

TEST(Bench01, QuickRunOrdersTheSchemesByZalesakError) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench01_advection", "01.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& table = bench.csv;
  const std::string& csv = bench.text;
  const auto scheme = table.text("scheme"), limiter = table.text("limiter"), precision = table.text("precision"),
             sampling = table.text("sampling"), l1Error = table.text("l1_error"), areaRatio = table.text("area_ratio");
  std::map<std::string, std::pair<double, double>> accuracy;  // "scheme/limiter" -> (l1_error, area_ratio)
  for (size_t k = 0; k < scheme.size(); ++k)
    if (precision[k] == "fp32" && sampling[k] == "bilinear" && l1Error[k] != "-")
      accuracy[scheme[k] + "/" + limiter[k]] = {std::stod(l1Error[k]), std::stod(areaRatio[k])};
  ASSERT_TRUE(accuracy.count("semi-lagrangian/-")) << csv;
  ASSERT_TRUE(accuracy.count("maccormack/on")) << csv;
  ASSERT_TRUE(accuracy.count("bfecc/on")) << csv;
  auto l1 = [&](const std::string& k) { return accuracy[k].first; };
  auto areaMiss = [&](const std::string& k) { return std::abs(1 - accuracy[k].second); };
  EXPECT_GT(l1("semi-lagrangian/-"), l1("maccormack/on")) << csv;
  EXPECT_GT(l1("maccormack/on"), l1("bfecc/on")) << csv;
  EXPECT_GT(areaMiss("semi-lagrangian/-"), areaMiss("maccormack/on")) << csv;
}

TEST(Bench01, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench01_advection") + " --repeats 0").exitCode, 2);
}
