#include "support/bench.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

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

Csv expectCompressibilitySweep(const QuickBench& bench, const std::string& id, bool compressible) {
  const std::string file = bench.dir + "/" + id + "-compressibility.csv";
  Csv csv;
  try {
    csv = readCsv(file);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what() << "\n" << bench.run.output;
    return csv;
  }
  EXPECT_TRUE(hasComment(csv, "renderer ")) << file << " names no renderer";
  for (const char* column : {"config", "k", "c", "dt", "steps", "steps_per_s", "realtime_factor", "density_error", "mach", "size",
                             "particles", "realtime_60fps"})
    if (!csv.has(column)) {
      ADD_FAILURE() << file << " has no column " << column;
      return csv;
    }
  const auto config = csv.text("config"), density = csv.text("density_error"), fps = csv.text("realtime_60fps");
  const auto k = csv.numbers("k"), c = csv.numbers("c"), dt = csv.numbers("dt"), stepsPerS = csv.numbers("steps_per_s"),
             factor = csv.numbers("realtime_factor"), mach = csv.numbers("mach"), size = csv.numbers("size");

  std::vector<size_t> sweep;
  for (size_t r = 0; r < config.size(); ++r) {
    // Consistency, never a timing: each row's factor is its step times its rate (6 digits each).
    EXPECT_NEAR(factor[r], dt[r] * stepsPerS[r], 2e-5 * factor[r]) << config[r] << " at k " << k[r];
    EXPECT_NEAR(c[r] * c[r] / k[r], c[0] * c[0] / k[0], 1e-4 * c[0] * c[0] / k[0]) << "c = sqrt(k gamma / rho0): " << config[r] << " at k " << k[r];
    if (config[r] == "sweep") sweep.push_back(r);
  }
  if (sweep.size() < 5) {
    ADD_FAILURE() << "fewer than five sweep rows:\n" << readText(file);
    return csv;
  }
  for (size_t s = 1; s < sweep.size(); ++s) {
    EXPECT_GT(k[sweep[s]], k[sweep[s - 1]]) << "the sweep's k ascend";
    EXPECT_EQ(size[sweep[s]], size[sweep[0]]) << "one scene, one grid";
  }
  const size_t soft = sweep.front(), stiff = sweep.back();
  EXPECT_GE(k[stiff] / k[soft], 30) << "k over a factor of 30 at least";

  if (compressible) {
    // The independent reading of the rows: at (roughly) fixed velocities, the density error of a
    // weakly compressible fluid is of order Mach^2, so it falls as 1/k, and Mach as 1/sqrt(k).
    // Loosely: the density error falls at every step of k, and over the whole sweep as k^p with p
    // between -1.3 and -0.5 (1/k with the flow itself changing a little as the fluid stiffens:
    // a liquid's softest runs splash faster); Mach as k^q, q between -0.75 and -0.35, and
    // mach sqrt(k) the same in every row within a factor of 2.
    std::vector<double> error;
    for (size_t r : sweep) {
      if (density[r] == "-") {
        ADD_FAILURE() << "a compressible fluid has a density error:\n" << readText(file);
        return csv;
      }
      error.push_back(std::stod(density[r]));
    }
    for (size_t s = 1; s < sweep.size(); ++s) {
      EXPECT_LT(error[s], error[s - 1]) << "density error at k " << k[sweep[s]] << " against " << k[sweep[s - 1]];
      EXPECT_LT(mach[sweep[s]], mach[sweep[s - 1]]) << "mach at k " << k[sweep[s]] << " against " << k[sweep[s - 1]];
    }
    const double decades = std::log(k[stiff] / k[soft]);
    const double p = std::log(error.back() / error.front()) / decades, q = std::log(mach[stiff] / mach[soft]) / decades;
    EXPECT_GT(p, -1.3) << "density error against k";
    EXPECT_LT(p, -0.5) << "density error against k";
    EXPECT_GT(q, -0.75) << "mach against k";
    EXPECT_LT(q, -0.35) << "mach against k";
    double lowest = 1e300, highest = 0;
    for (size_t r : sweep) lowest = std::min(lowest, mach[r] * std::sqrt(k[r])), highest = std::max(highest, mach[r] * std::sqrt(k[r]));
    EXPECT_LT(highest, 2 * lowest) << "mach sqrt(k) across the sweep";
  }

  // The realtime k, worked out again from the sweep's rows: the stiffest that kept up with the
  // wall clock (below Mach 1, for a compressible fluid), else the softest.
  double realtimeK = k[soft];
  for (size_t r : sweep)
    if (factor[r] >= 1 && (!compressible || mach[r] < 1)) realtimeK = k[r];
  for (size_t r = 0; r < config.size(); ++r)
    if (config[r] == "frontier-realtime") {
      EXPECT_EQ(k[r], realtimeK) << "the frontier's realtime k";
    }

  for (const std::string frontier : {"frontier-default", "frontier-realtime"}) {
    std::vector<size_t> rows;
    for (size_t r = 0; r < config.size(); ++r)
      if (config[r] == frontier) rows.push_back(r);
    if (rows.empty()) {
      ADD_FAILURE() << "no " << frontier << " rows";
      continue;
    }
    for (size_t s = 0; s < rows.size(); ++s) {
      const size_t r = rows[s];
      const bool keepsUp = factor[r] >= 1 && stepsPerS[r] >= 60;
      EXPECT_EQ(fps[r], keepsUp ? "1" : "0") << frontier << " at " << size[r];
      if (s > 0) {
        EXPECT_GT(size[r], size[rows[s - 1]]) << frontier << ": the sizes grow";
      }
      if (s + 1 < rows.size()) {
        EXPECT_EQ(fps[r], "1") << frontier << ": only the last size tried misses";
      }
      EXPECT_EQ(k[r], k[rows[0]]) << frontier << ": one k";
    }
  }
  return csv;
}

void expectVortexSweep(const QuickBench& bench, const std::string& id) {
  const Csv csv = expectCompressibilitySweep(bench, id, true);
  if (!csv.has("nu_implied")) {
    ADD_FAILURE() << "no nu_implied column";
    return;
  }
  const auto config = csv.text("config"), divergence = csv.text("divergence_l2"), implied = csv.text("nu_implied"), nu = csv.text("nu");
  for (size_t r = 0; r < config.size(); ++r) {
    if (config[r] != "sweep") continue;
    EXPECT_TRUE(std::isfinite(std::stod(divergence[r])) && std::stod(divergence[r]) >= 0) << divergence[r];
    EXPECT_GT(std::stod(implied[r]), std::stod(nu[r])) << "row " << r;
  }
}

}  // namespace sf::test
