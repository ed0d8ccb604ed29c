// Chapter 08's program as a user runs it: a headless run of the small smoke to a time with --dump
// gives 3D fields (axes z, y, x, read back by the test's own .npy reader) and the particles
// (particles_x.npy of shape [N, 3], inside the box); --describe lists the passes and the fields
// with their bytes (16 bytes a cell for the RGBA32F state, 2 a cell for an fp16 scalar); bad
// scenes exit 2 with the reason; and the benchmark's quick run has its rows, columns and target.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "gl/paths.h"
#include "support/bench.h"
#include "support/default_scene.h"
#include "support/gl_environment.h"
#include "support/npy.h"
#include "support/run_command.h"

using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch08_going_3d");
const std::string kSmall = (sf::sourceRoot() / "chapters/08_going_3d/scenes/smoke_small.toml").string();
}  // namespace

TEST(Cli08, ADumpHoldsTheVolumesAsZYXAndTheParticlesAsNBy3) {
  const std::string dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --scene " + kSmall + " --until 1 --dump " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string json = sf::test::readText(dir + "/fields.json");
  for (const char* name : {"density", "u", "v", "w", "smoke", "temperature"}) {
    const std::regex entry(std::string("\\{\"name\": \"") + name + "\", \"file\": \"" + name + ".npy\", \"axes\": \"z,y,x\", \"shape\": \\[24, 24, 24\\]\\}");
    EXPECT_TRUE(std::regex_search(json, entry)) << name << " in fields.json:\n" << json;
    const sf::test::Npy a = sf::test::loadNpy(dir + "/" + name + ".npy");
    EXPECT_EQ(a.shape, (std::vector<size_t>{24, 24, 24})) << name;
  }
  EXPECT_NE(json.find("{\"name\": \"particles_x\", \"file\": \"particles_x.npy\", \"axes\": \"particle,component\", \"shape\": [4096, 3]}"),
            std::string::npos)
      << json;
  const sf::test::Npy x = sf::test::loadNpy(dir + "/particles_x.npy");
  ASSERT_EQ(x.shape, (std::vector<size_t>{4096, 3}));
  for (float v : x.data) ASSERT_TRUE(v > 0 && v < 1) << "a particle outside the box: " << v;
  // The smoke rose from its ball at y = 0.12: its centre of mass in y (axis 1) lies above it.
  const sf::test::Npy smoke = sf::test::loadNpy(dir + "/smoke.npy");
  double mass = 0, moment = 0;
  for (size_t k = 0; k < 24; ++k)
    for (size_t j = 0; j < 24; ++j)
      for (size_t i = 0; i < 24; ++i) {
        const double s = smoke.data[(k * 24 + j) * 24 + i];
        mass += s, moment += s * (j + 0.5) / 24;
      }
  ASSERT_GT(mass, 0);
  // The ball alone, emitting into still gas, would leave it at 0.12.
  EXPECT_GT(moment / mass, 0.13) << "the smoke's centre of mass in y: the smoke rises (axis 1 is y)";
}

// Without --scene: the paper's 64^3 smoke (scenes/smoke_64.toml), or on a software renderer its
// 24^3 variant, the note naming the cube's three sides and the way back.
TEST(Cli08, WithoutASceneItRunsThePapersSmokeOrItsSmallOneWithoutAGpu) {
  sf::test::expectTheDefaultSceneFitsTheRenderer(kProgram, "08_going_3d",
                                                 "): running smoke_small.toml (24x24x24 cells); --full (or --scene "
                                                 "chapters/08_going_3d/scenes/smoke_64.toml) for the full-size default\n",
                                                 "smoke_3d, 24^3", "smoke_3d, 64^3");
}

TEST(Cli08, DescribeListsThePassesAndTheFieldsWithTheirBytes) {
  const auto r = runCommand(kProgram + " --headless --scene " + kSmall + " --set precision=fp16 --describe");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* pass : {"smoke: emit  (smoke)  reads 0 texels a cell", "buoyancy  (buoyancy)  reads 3 texels a cell", "one pass  reads 23 texels a cell",
                           "temperature: advect + cool  (temperature)  reads 17 texels a cell", "particles: move"})
    EXPECT_NE(r.output.find(pass), std::string::npos) << pass << "\n" << r.output;
  // 24^3 cells: RGBA16F 8 bytes a cell, R16F 2.
  EXPECT_TRUE(std::regex_search(r.output, std::regex("state +24x24x24 +RGBA16F +110592"))) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("smoke +24x24x24 +R16F +27648"))) << r.output;
  EXPECT_NE(r.output.find("total: 6 fields, 331776 bytes"), std::string::npos) << r.output;
  // Without the effects, only the state.
  const auto bare = runCommand(kProgram + " --headless --scene " + kSmall + " --set smoke=false --set temperature=false --set buoyancy=false --describe");
  EXPECT_NE(bare.output.find("total: 2 fields"), std::string::npos) << bare.output;
  EXPECT_EQ(bare.output.find("smoke: advect"), std::string::npos) << bare.output;
}

TEST(Cli08, BadScenesExitTwoWithTheReason) {
  const std::string outside = sf::test::scratchFile("outside.toml", "[[emitter]]\nx = 0.5\ny = 0.5\nz = 1.5\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + outside, {outside + ":4:5:", "lies outside the unit cube"});
  const std::string liquid = sf::test::scratchFile("lava.toml", "fluid = \"lava\"\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + liquid, {liquid + ":1:9:", "chapter 08 runs \"smoke\""});
  const std::string rate = sf::test::scratchFile("rate.toml", "[[emitter]]\nsmoke = -1\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + rate, {"emitter smoke rate is negative"});
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set nu=0", {"nu = 0 with timestep = auto"});
}

TEST(Bench08, TheQuickRunHasItsRowsColumnsAndTarget) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench08_going_3d", "08.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const std::map<std::string, size_t> rows = sf::test::rowOfEachConfig(bench);
  for (const char* config : {"smoke-32", "smoke-32-100k", "smoke-64", "smoke-64-100k"}) EXPECT_EQ(rows.count(config), 1u) << config;
  for (const char* column : {"config", "grid", "particles", "step_ms", "render_ms", "steps_per_s", "one_pass_ms", "particles_ms"})
    EXPECT_TRUE(bench.csv.has(column)) << column << "\n" << bench.text;
  sf::test::expectTimedRows(bench);
  if (rows.count("smoke-64-100k")) {
    EXPECT_EQ(bench.csv.numbers("grid").at(rows.at("smoke-64-100k")), 64);
    EXPECT_EQ(bench.csv.numbers("particles").at(rows.at("smoke-64-100k")), 100000);
  }
  sf::test::expectTargetWithItsVerdict(bench, "target smoke-64-100k >= 20 steps/s");
}
