// The chapter 07 benchmark's quick run (and its k sweep, 07-compressibility.csv, read as the issue
// asks: support/bench.h): it exits 0, names the device, and writes one row per
// config (each fluid without obstacles, each kind with the fd gradient, the analytic kinds with
// the analytic one, the moving circle; no cylinder with --quick), each with the columns the book
// plots. Timings are written, never judged: only that each is a positive number, and which pass
// columns a row has (a scene without obstacles has none of their passes and none of their
// fields). The normal's accuracy is judged as far as it is known without the solver: the
// analytic gradient is the shape's own (to float rounding); the fd one is off, but by little on
// a circle 6 cells across; the band is the ring 0 <= phi < dx round the circle, about 2 pi r / dx
// cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "support/bench.h"

TEST(Bench07, QuickRunHasEveryKindGradientAndFluid) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench07_obstacles", "07.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const sf::test::Csv& table = bench.csv;
  const std::string& csv = bench.text;
  for (const std::string c : {"config", "fluid", "kind", "gradient", "moving", "grid", "particles", "steps", "texture_bytes",
                              "obstacle_bytes", "step_ms", "step_wall_ms", "step_cpu_ms", "steps_per_s", "fluid_ms", "mask_distance_ms",
                              "obstacle_field_ms", "obstacle_gradient_ms", "obstacle_boundary_ms", "push_out_ms", "band_cells",
                              "normal_err_mean_deg", "normal_err_max_deg", "reynolds", "reynolds_eff", "mach", "shedding_hz", "strouhal",
                              "strouhal_spectral"})
    EXPECT_TRUE(table.has(c)) << c;

  // One row per config, exactly these.
  std::set<std::string> expected;
  for (const std::string fluid : {"smoke", "liquid"}) {
    for (const std::string kind : {"none", "circle", "box", "capsule", "metaballs", "terrain", "mask"}) expected.insert(fluid + "-" + kind);
    for (const std::string kind : {"circle", "box", "capsule", "metaballs", "terrain"}) expected.insert(fluid + "-" + kind + "-analytic");
    expected.insert(fluid + "-circle-moving");
  }
  const auto config = table.text("config"), fluid = table.text("fluid"), kind = table.text("kind"), gradient = table.text("gradient");
  std::map<std::string, size_t> row = sf::test::rowOfEachConfig(bench);
  EXPECT_EQ(std::set<std::string>(config.begin(), config.end()), expected) << csv;

  const auto moving = table.numbers("moving"), grid = table.numbers("grid"), particles = table.numbers("particles");
  const auto steps = table.numbers("steps"), bytes = table.numbers("texture_bytes"), obstacleBytes = table.numbers("obstacle_bytes");
  sf::test::expectTimedRows(bench);
  for (size_t k = 0; k < config.size(); ++k) {
    EXPECT_EQ(grid[k], 64) << config[k];
    EXPECT_EQ(steps[k], 1) << config[k];
    EXPECT_EQ(fluid[k] == "liquid", particles[k] > 0) << config[k] << ": particles only in the liquid";
    EXPECT_EQ(config[k].rfind(fluid[k] + "-" + kind[k], 0), 0u) << config[k] << ": fluid " << fluid[k] << ", kind " << kind[k];
    EXPECT_EQ(gradient[k], config[k].find("-analytic") != std::string::npos ? "analytic" : "fd") << config[k];
    EXPECT_EQ(moving[k], config[k].find("-moving") != std::string::npos ? 1 : 0) << config[k];
    // The obstacle's fields: none without one; with one, the field (and, moving, its velocity).
    EXPECT_EQ(kind[k] == "none", obstacleBytes[k] == 0) << config[k] << ": obstacle_bytes " << obstacleBytes[k];
    EXPECT_GT(bytes[k], obstacleBytes[k]) << config[k] << ": the fluid's own fields too";
  }
  for (const std::string f : {"smoke", "liquid"}) {
    EXPECT_GT(obstacleBytes[row[f + "-circle-moving"]], obstacleBytes[row[f + "-circle"]]) << f << ": the moving circle's velocity field";
  }
  // The liquid's particles seeded inside the circle (r 0.1 in the pool 0.4 deep) are removed: pi r^2 / 0.4 of them.
  const double kept = particles[row["liquid-circle"]] / particles[row["liquid-none"]];
  EXPECT_NEAR(kept, 1 - std::acos(-1.0) * 0.01 / 0.4, 0.03) << csv;

  // The passes each row has: the fluid's always; the obstacle's only with an obstacle, the
  // gradient only with fd, the push-out only in the liquid.
  const auto fluidMs = table.text("fluid_ms"), fieldMs = table.text("obstacle_field_ms"), gradMs = table.text("obstacle_gradient_ms");
  const auto boundaryMs = table.text("obstacle_boundary_ms"), pushMs = table.text("push_out_ms"), maskMs = table.text("mask_distance_ms");
  auto timed = [](const std::string& cell) { return cell != "-" && std::isfinite(std::stod(cell)) && std::stod(cell) >= 0; };
  for (size_t k = 0; k < config.size(); ++k) {
    const bool has = kind[k] != "none";
    EXPECT_TRUE(timed(fluidMs[k])) << config[k];
    EXPECT_EQ(timed(fieldMs[k]), has) << config[k] << ": obstacle_field_ms " << fieldMs[k];
    EXPECT_EQ(timed(boundaryMs[k]), has) << config[k] << ": obstacle_boundary_ms " << boundaryMs[k];
    EXPECT_EQ(timed(gradMs[k]), has && gradient[k] == "fd") << config[k] << ": obstacle_gradient_ms " << gradMs[k];
    EXPECT_EQ(timed(pushMs[k]), has && fluid[k] == "liquid") << config[k] << ": push_out_ms " << pushMs[k];
    if (kind[k] != "mask") {
      EXPECT_EQ(maskMs[k], "-") << config[k];
    }
  }

  // The normals in the band.
  const auto band = table.text("band_cells"), errMean = table.text("normal_err_mean_deg"), errMax = table.text("normal_err_max_deg");
  const double pi = std::acos(-1.0);
  for (size_t k = 0; k < config.size(); ++k) {
    if (kind[k] == "none") {
      EXPECT_EQ(band[k], "-") << config[k];
      EXPECT_EQ(errMean[k], "-") << config[k];
      continue;
    }
    ASSERT_NE(band[k], "-") << config[k];
    EXPECT_GT(std::stod(band[k]), 10) << config[k] << ": a band round a shape tens of cells long";
    EXPECT_LE(std::stod(errMean[k]), std::stod(errMax[k])) << config[k];
    if (gradient[k] == "analytic") {
      EXPECT_LT(std::stod(errMax[k]), 0.1) << config[k] << ": the analytic gradient is the shape's own";
    }
  }
  for (const std::string f : {"smoke", "liquid"}) {
    // The circle (r = 0.1 on 64^2: 6.4 cells): the ring 0 <= phi < dx holds about 2 pi (r + dx/2) / dx cells.
    const size_t c = row[f + "-circle"];
    EXPECT_NEAR(std::stod(band[c]), 2 * pi * (6.4 + 0.5), 0.2 * 2 * pi * 6.9) << f;
    EXPECT_GT(std::stod(errMax[c]), 0) << f << ": centred differences are not exact on a curve";
    EXPECT_LT(std::stod(errMax[c]), 5) << f << ": but close on a circle 13 cells across";
    // The mask (a disk of radius 0.12 drawn into a PNG, its distance by the jump flood).
    EXPECT_LT(std::stod(errMean[row[f + "-mask"]]), 15) << f;
  }

  // No cylinder with --quick; its columns empty everywhere.
  for (const std::string c : {"reynolds", "reynolds_eff", "mach", "shedding_hz", "strouhal", "strouhal_spectral"}) {
    const auto cells = table.text(c);
    for (size_t k = 0; k < cells.size(); ++k) EXPECT_EQ(cells[k], "-") << config[k] << ": " << c;
  }
  // The liquid's look timed beside the step where the liquid has no obstacle and a still circle.
  ASSERT_TRUE(table.has("look_ms")) << csv;
  const auto look = table.text("look_ms");
  for (size_t k = 0; k < look.size(); ++k) {
    if (config[k] == "liquid-none" || config[k] == "liquid-circle") EXPECT_GT(std::stod(look[k]), 0) << config[k];
    else EXPECT_EQ(look[k], "-") << config[k];
  }
  EXPECT_TRUE(bench.noted("liquid look at 1024^2")) << csv;

  for (const std::string start : {"smoke obstacle passes by kind", "liquid obstacle passes by kind", "smoke normal error in the band",
                                  "liquid normal error in the band", "smoke circle moving against still",
                                  "liquid circle moving against still", "cylinder: not run with --quick"})
    EXPECT_TRUE(bench.noted(start)) << start << "\n" << csv;
  sf::test::expectCompressibilitySweep(bench, "07", true);  // what compressibility buys
}

TEST(Bench07, BadFlagIsUsageError) {
  EXPECT_EQ(sf::test::runCommand(sf::test::program("bench07_obstacles") + " --repeats -1").exitCode, 2);
}
