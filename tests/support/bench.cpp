#include "support/bench.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace sf::test {

namespace {

bool hasComment(const Csv& csv, const std::string& start) {
  return std::any_of(csv.comments.begin(), csv.comments.end(), [&](const std::string& c) { return c.rfind(start, 0) == 0; });
}

}  // namespace

bool QuickBench::namesRenderer() const { return hasComment(csv, "renderer "); }
bool QuickBench::noted(const std::string& start) const { return hasComment(csv, "note " + start); }

QuickBench runQuickBench(const std::string& program, const std::string& csvName) {
  QuickBench bench;
  bench.dir = scratchDir();
  bench.run = runCommand(sf::test::program(program) + " --quick --warmup 0 --repeats 1 --out " + bench.dir);
  if (bench.run.exitCode != 0) return bench;
  bench.text = readText(bench.dir + "/" + csvName);
  bench.csv = parseCsv(bench.text);
  EXPECT_TRUE(bench.namesRenderer()) << program << "'s CSV names no renderer:\n" << bench.text;
  return bench;
}

std::map<std::string, size_t> rowOfEachConfig(const QuickBench& bench) {
  std::map<std::string, size_t> row;
  const std::vector<std::string> config = bench.csv.text("config");
  for (size_t k = 0; k < config.size(); ++k) EXPECT_TRUE(row.emplace(config[k], k).second) << "config " << config[k] << " twice\n" << bench.text;
  return row;
}

void expectTimedRows(const QuickBench& bench) {
  const Csv& csv = bench.csv;
  const auto config = csv.text("config");
  const auto stepMs = csv.numbers("step_ms"), wallMs = csv.numbers("step_wall_ms"), cpuMs = csv.numbers("step_cpu_ms");
  const auto stepsPerS = csv.numbers("steps_per_s");
  for (size_t k = 0; k < config.size(); ++k) {
    EXPECT_TRUE(std::isfinite(stepMs[k]) && stepMs[k] > 0) << config[k] << ": step_ms " << stepMs[k];
    EXPECT_TRUE(std::isfinite(wallMs[k]) && wallMs[k] > 0) << config[k] << ": step_wall_ms " << wallMs[k];
    EXPECT_TRUE(std::isfinite(cpuMs[k]) && cpuMs[k] >= 0) << config[k] << ": step_cpu_ms " << cpuMs[k];
    EXPECT_NEAR(stepsPerS[k] * wallMs[k], 1000, 0.011) << config[k];
  }
}

void expectOneRowPerSplatMethod(const QuickBench& bench, const std::string& fastest) {
  const Csv& csv = bench.csv;
  const auto config = csv.text("config"), method = csv.text("method");
  const auto particles = csv.numbers("particles"), wallMs = csv.numbers("step_wall_ms");
  const auto base = std::find(config.begin(), config.end(), fastest) - config.begin();
  ASSERT_LT(size_t(base), config.size()) << "no row " << fastest << "\n" << bench.text;
  std::set<std::string> methods;
  for (size_t k = 0; k < config.size(); ++k)
    if (config[k] == fastest || config[k].rfind("splat-", 0) == 0) {
      EXPECT_TRUE(methods.insert(method[k]).second) << method[k] << " twice";
      EXPECT_EQ(particles[k], particles[base]) << config[k];
      if (config[k] != fastest) {
        EXPECT_EQ(config[k], "splat-" + method[k]);
        EXPECT_LE(wallMs[base], wallMs[k]) << fastest << " is the fastest method's row, not " << config[k];
      }
    }
  EXPECT_TRUE(methods.count("rasterizer-instanced") && methods.count("rasterizer-geometry")) << bench.text;
  if (bench.run.output.find("no atomics or gather rows") == std::string::npos) {
    EXPECT_TRUE(methods.count("atomics-float") || methods.count("atomics-fixed")) << bench.text;
    EXPECT_TRUE(methods.count("gather")) << bench.text;
  }
}

void expectTargetWithItsVerdict(const QuickBench& bench, const std::string& target) {
  EXPECT_TRUE(bench.noted(target)) << target << "\n" << bench.text;
  const std::string& out = bench.run.output;
  EXPECT_TRUE(out.find(" steps/s") != std::string::npos && (out.find(", met") != std::string::npos || out.find(", missed") != std::string::npos))
      << "the target is printed with its verdict:\n" << out;
}

}  // namespace sf::test
