// The chapter 00 benchmark runs and writes its CSV with the device named (no timing is judged).
#include <gtest/gtest.h>

#include "support/bench.h"

TEST(Bench00, QuickRunWritesTheTableWithTheRenderer) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench00_hello_grid", "00.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const std::string& csv = bench.text;
  EXPECT_NE(csv.find("\nsize,precision,diffuse_ms,copy_ms,ratio"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n128,fp16,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n256,fp32,"), std::string::npos) << csv;
}

TEST(Bench00, BadFlagIsUsageError) {
  const auto r = sf::test::runCommand(sf::test::program("bench00_hello_grid") + " --repeats 0");
  EXPECT_EQ(r.exitCode, 2) << r.output;
}
