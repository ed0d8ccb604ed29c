// Chapter 08's liquid as a user runs it: a headless run of the small liquid (scenes/
// liquid_small.toml) to a time with --dump gives 3D fields (axes z, y, x) and the particles
// (particles_x.npy of shape [N, 3]) that this test reads with its own .npy reader and checks with
// its own distances: every particle inside the box, none inside the stone or under the terrain,
// the scene's numbers written out here rather than taken from the solver; --describe lists the
// liquid's passes with their effects; the small jet pours; bad scenes exit 2 with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

#include "gl/paths.h"
#include "support/bench.h"
#include "support/csv.h"
#include "support/npy.h"
#include "support/run_command.h"

using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch08_going_3d");
const std::string kSmall = (sf::sourceRoot() / "chapters/08_going_3d/scenes/liquid_small.toml").string();
const std::string kJet = (sf::sourceRoot() / "chapters/08_going_3d/scenes/jet_small.toml").string();

// liquid_small.toml's obstacles, as its text says them.
double terrainHeight(double x, double z) {
  return 0.03 + 0.12 * std::exp(-((x - 0.65) * (x - 0.65) + (z - 0.35) * (z - 0.35)) / (0.15 * 0.15));
}
double stoneDistance(double x, double y, double z) {
  return std::sqrt((x - 0.6) * (x - 0.6) + (y - 0.25) * (y - 0.25) + (z - 0.6) * (z - 0.6)) - 0.12;
}
}  // namespace

TEST(LiquidCli08, ADumpHoldsTheVolumesAsZYXAndNoParticleInAnObstacle) {
  const std::string dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --scene " + kSmall + " --until 0.3 --dump " + dir);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("liquid_3d:"), std::string::npos) << "the scene's fluid = \"liquid\" ran the liquid:\n" << r.output;
  const std::string json = sf::test::readText(dir + "/fields.json");
  for (const char* name : {"density", "u", "v", "w", "u_new", "v_new", "w_new", "wall_density", "obstacle_density"}) {
    const std::regex entry(std::string("\\{\"name\": \"") + name + "\", \"file\": \"" + name + ".npy\", \"axes\": \"z,y,x\", \"shape\": \\[24, 24, 24\\]\\}");
    EXPECT_TRUE(std::regex_search(json, entry)) << name << " in fields.json:\n" << json;
  }
  const sf::test::Npy x = sf::test::loadNpy(dir + "/particles_x.npy");
  ASSERT_EQ(x.shape.size(), 2u);
  ASSERT_EQ(x.shape[1], 3u);
  ASSERT_GT(x.shape[0], 4000u);
  ASSERT_LE(x.shape[0], 8192u);
  EXPECT_NE(json.find("{\"name\": \"particles_x\", \"file\": \"particles_x.npy\", \"axes\": \"particle,component\", \"shape\": [" +
                      std::to_string(x.shape[0]) + ", 3]}"),
            std::string::npos)
      << json;
  size_t underTerrain = 0, inStone = 0, outside = 0;
  for (size_t p = 0; p < x.shape[0]; ++p) {
    const double px = x.data[3 * p], py = x.data[3 * p + 1], pz = x.data[3 * p + 2];
    outside += !(px > 0 && px < 1 && py > 0 && py < 1 && pz > 0 && pz < 1);
    underTerrain += py < terrainHeight(px, pz);
    inStone += stoneDistance(px, py, pz) < 0;
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(underTerrain, 0u);
  EXPECT_EQ(inStone, 0u);
  // The liquid fell: the block at the side (up to y = 0.5) has come down, so the particles' mean
  // height is below that of a run of one step.
  const std::string first = sf::test::scratchDir() + "/first";
  ASSERT_EQ(runCommand(kProgram + " --headless --scene " + kSmall + " --steps 1 --dump " + first).exitCode, 0);
  const sf::test::Npy x0 = sf::test::loadNpy(first + "/particles_x.npy");
  ASSERT_EQ(x0.shape, x.shape) << "the particles are kept";
  double y0 = 0, y = 0;
  for (size_t p = 0; p < x.shape[0]; ++p) y0 += x0.data[3 * p + 1], y += x.data[3 * p + 1];
  std::printf("mean height: %.4g after a step, %.4g at t = 0.3 s\n", y0 / x.shape[0], y / x.shape[0]);
  EXPECT_LT(y / x.shape[0], y0 / x.shape[0] - 0.01);
}

TEST(LiquidCli08, DescribeListsTheLiquidsPassesAndItsEffects) {
  const auto r = runCommand(kProgram + " --headless --scene " + kSmall + " --describe");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* pass : {"dt limits", "obstacle density  (obstacles)", "normalise", "forces  reads 21 texels a cell", "obstacle boundary  (obstacles)  reads 1 texel a cell",
                           "blend", "move", "push out  (obstacles)"})
    EXPECT_NE(r.output.find(pass), std::string::npos) << pass << "\n" << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("velocity new +24x24x24 +RGBA32F"))) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("wall density +24x24x24 +R32F"))) << r.output;
}

TEST(LiquidCli08, TheSmallJetPours) {
  const std::string dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --scene " + kJet + " --steps 30 --stats " + dir + "/stats.csv");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv stats = sf::test::readCsv(dir + "/stats.csv");
  const std::vector<double> particles = stats.numbers("particles");
  ASSERT_GE(particles.size(), 2u);
  // jet_small.toml's 6,000 a second for the 30 steps' time, less a step's rounding.
  const double t = stats.numbers("t").back();
  EXPECT_NEAR(particles.back() - particles.front(), 6000 * t, 2) << "the emitter added its rate's particles, none lost";
  for (double n : stats.numbers("nan_count")) EXPECT_EQ(n, 0);
}

TEST(LiquidCli08, BadLiquidScenesExitTwoWithTheReason) {
  const std::string outside = sf::test::scratchFile("outside.toml", "fluid = \"liquid\"\n[[liquid]]\nkind = \"box\"\nx1 = 1.5\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + outside, {outside + ":4:6:", "liquid x1 = 1.5 lies outside the unit cube"});
  const std::string kind = sf::test::scratchFile("kind.toml", "fluid = \"liquid\"\n[[liquid]]\nkind = \"cone\"\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + kind, {kind + ":3:8:", "\"box\" or \"ball\""});
  const std::string still = sf::test::scratchFile("still.toml", "fluid = \"liquid\"\n[[emitter]]\nx = 0.5\nu = 0.0\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + still, {"an emitter needs a velocity"});
  const std::string stone = sf::test::scratchFile("stone.toml", "fluid = \"liquid\"\n[stone]\nradius = -1\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + stone, {stone + ":3:10:"});
  const std::string method = sf::test::scratchFile("ok.toml", "fluid = \"liquid\"\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + method + " --set method=gather", {"gather"});
}

TEST(LiquidBench08, TheQuickRunHasTheLiquidsRowsColumnsAndTarget) {
  const sf::test::QuickBench bench = sf::test::runQuickBench("bench08_going_3d", "08.csv");
  ASSERT_EQ(bench.run.exitCode, 0) << bench.run.output;
  const std::map<std::string, size_t> rows = sf::test::rowOfEachConfig(bench);
  for (const char* config : {"liquid-48-16k", "liquid-96-125k"}) ASSERT_EQ(rows.count(config), 1u) << config;
  for (const char* column : {"config", "grid", "particles", "step_ms", "render_ms", "steps_per_s", "limits_ms", "splat_ms", "forces_ms",
                             "obstacles_ms", "blend_ms", "move_ms"})
    EXPECT_TRUE(bench.csv.has(column)) << column << "\n" << bench.text;
  sf::test::expectTimedRows(bench);
  EXPECT_EQ(bench.csv.numbers("grid").at(rows.at("liquid-48-16k")), 48);
  EXPECT_EQ(bench.csv.numbers("grid").at(rows.at("liquid-96-125k")), 96);
  // The lattice's count, within 5 % of the row's name.
  EXPECT_NEAR(bench.csv.numbers("particles").at(rows.at("liquid-48-16k")), 16384, 820);
  EXPECT_NEAR(bench.csv.numbers("particles").at(rows.at("liquid-96-125k")), 125000, 6250);
  sf::test::expectTargetWithItsVerdict(bench, "target liquid-48-16k >= 5 steps/s");
}
