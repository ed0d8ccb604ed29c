// The chapter 01 benchmark runs, names the device, and its accuracy columns order the schemes
// as the theory says. Timings are written, never judged.
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

#include "support/run_command.h"

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cells.push_back(c);
  return cells;
}
}  // namespace

TEST(Bench01, QuickRunOrdersTheSchemesByZalesakError) {
  const std::string dir = sf::test::scratchDir();
  const auto r = sf::test::runCommand(sf::test::program("bench01_advection") + " --quick --warmup 0 --repeats 1 --out " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream in(dir + "/01.csv");
  std::string line, csv;
  std::vector<std::string> header;
  std::map<std::string, std::map<std::string, std::string>> accuracy;  // "scheme/limiter" -> column -> value
  while (std::getline(in, line)) {
    csv += line + "\n";
    if (line.empty() || line[0] == '#') continue;
    auto cells = split(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    if (row["precision"] == "fp32" && row["sampling"] == "bilinear" && row["l1_error"] != "-")
      accuracy[row["scheme"] + "/" + row["limiter"]] = row;
  }
  EXPECT_NE(csv.find("# renderer "), std::string::npos) << csv;
  ASSERT_TRUE(accuracy.count("semi-lagrangian/-")) << csv;
  ASSERT_TRUE(accuracy.count("maccormack/on")) << csv;
  ASSERT_TRUE(accuracy.count("bfecc/on")) << csv;
  auto l1 = [&](const std::string& k) { return std::stod(accuracy[k]["l1_error"]); };
  auto areaMiss = [&](const std::string& k) { return std::abs(1 - std::stod(accuracy[k]["area_ratio"])); };
  EXPECT_GT(l1("semi-lagrangian/-"), l1("maccormack/on")) << csv;
  EXPECT_GT(l1("maccormack/on"), l1("bfecc/on")) << csv;
  EXPECT_GT(areaMiss("semi-lagrangian/-"), areaMiss("maccormack/on")) << csv;
}

TEST(Bench01, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench01_advection") + " --repeats 0").exitCode, 2);
}
