// The chapter 02 benchmark runs, names the device, has the rows and columns the book and its plot
// read, and its accuracy columns order the choices as the theory says: the divergence falls
// with the Jacobi iterations and the exact projection is below them all; the conservative form
// keeps the mass of the closed box. Its k sweep (02-compressibility.csv) reads as the issue asks:
// density error and Mach falling with k as Mach^2 and 1/sqrt(k), loosely. Timings are written,
// never judged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "support/bench.h"

TEST(Bench02, QuickRunOrdersTheProjectionsAndKeepsTheMass) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench02_density_pressure", "02.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& csv = bench.csv;
  const std::string& text = bench.text;
  for (const char* column : {"config", "size", "jacobi", "step_ms", "divergence_l2", "mass_drift", "cpu_ms"})
    ASSERT_TRUE(csv.has(column)) << column << " missing:\n" << text;

  const auto config = csv.text("config"), size = csv.text("size"), divergence = csv.text("divergence_l2"),
             drift = csv.text("mass_drift"), stepMs = csv.text("step_ms"), cpuMs = csv.text("cpu_ms");
  std::map<std::string, double> div, massDrift;  // "config/size" ->
  for (size_t k = 0; k < config.size(); ++k) {
    const std::string key = config[k] + "/" + size[k];
    ASSERT_FALSE(div.count(key)) << "two rows " << key << "\n" << text;
    div[key] = std::stod(divergence[k]);
    if (drift[k] != "-") massDrift[key] = std::stod(drift[k]);
    // Every row is timed: on the GPU, or (cg) on the CPU.
    EXPECT_TRUE(stepMs[k] != "-" || cpuMs[k] != "-") << key;
  }
  for (const std::string n : {"128", "256"}) {
    double last = 1e30;
    for (const std::string c : {"explicit", "jacobi-5", "jacobi-10", "jacobi-20", "jacobi-40", "jacobi-80", "jacobi-160"}) {
      ASSERT_TRUE(div.count(c + "/" + n)) << c << " at " << n << "\n" << text;
      // Non-increasing (the residual of Jacobi never grows), up to fp32 rounding.
      EXPECT_LE(div[c + "/" + n], last * (1 + 1e-5)) << c << " at " << n << "\n" << text;
      last = div[c + "/" + n];
    }
    ASSERT_TRUE(div.count("cg/" + n)) << text;
    EXPECT_LT(div["cg/" + n], 0.01 * div["jacobi-160/" + n]) << "CG is the exact projection, at " << n << "\n" << text;
    EXPECT_LT(div["jacobi-160/" + n], div["explicit/" + n]) << "the iterations do something, at " << n << "\n" << text;
  }
  // The 1000-step runs (64^2 in quick mode), no clamp: the conservative form keeps the mass to
  // fp32 rounding (a random walk of ~sqrt(1000) x 6e-8; 1e-5), the advective form's
  // semi-Lagrangian transport does not.
  for (const char* c : {"linear", "tait-7", "advective", "conservative"}) ASSERT_TRUE(massDrift.count(std::string(c) + "/64")) << c << "\n" << text;
  EXPECT_LT(std::abs(massDrift["conservative/64"]), 1e-5) << text;
  EXPECT_LT(std::abs(massDrift["conservative/64"]), std::abs(massDrift["advective/64"])) << text;
  sf::test::expectVortexSweep(bench, "02");
}

TEST(Bench02, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench02_density_pressure") + " --repeats 0").exitCode, 2);
}
