// The chapter 00 benchmark runs and writes its CSV with the device named (no timing is judged).
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "support/run_command.h"

TEST(Bench00, QuickRunWritesTheTableWithTheRenderer) {
  const std::string dir = sf::test::scratchDir();
  const auto r = sf::test::runCommand(sf::test::program("bench00_hello_grid") + " --quick --warmup 0 --repeats 1 --out " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = sf::test::readText(dir + "/00.csv");
  EXPECT_NE(csv.find("\n# renderer "), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nsize,precision,diffuse_ms,copy_ms,ratio"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n128,fp16,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n256,fp32,"), std::string::npos) << csv;
}

TEST(Bench00, BadFlagIsUsageError) {
  const auto r = sf::test::runCommand(sf::test::program("bench00_hello_grid") + " --repeats 0");
  EXPECT_EQ(r.exitCode, 2) << r.output;
}
