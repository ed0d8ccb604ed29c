// Chapter 07's program as a user runs it: every bad input exits 2 with the reason (an unknown
// kind listing the known ones, a negative radius, a mask that is missing or not a PNG, obstacles
// covering the whole domain, solver = split with obstacles, a key that is not for the kind, a
// fluid that is neither), --describe lists the obstacle passes, --list-params has the effect's
// parameters, the run without --scene loads the default scene from any folder, and fluid =
// "liquid" runs chapter 05's solver with chapter 05's parameters.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gl/paths.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {

const std::string kProgram = sf::test::program("ch07_obstacles");
const std::string kScenes = (sf::sourceRoot() / "chapters/07_obstacles/scenes").string() + "/";

// A smoke scene on 32^2 with one [[obstacle]] table of these lines.
std::string smokeWith(const std::string& name, const std::string& obstacle, const std::string& top = "") {
  return sf::test::scratchFile(name, top + "[params]\nresolution = 32\nsmoke_resolution = 32\n\n[[obstacle]]\n" + obstacle);
}

void expectRefused(const std::string& args, const std::vector<std::string>& reasons) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 " + args, reasons);
}

}  // namespace

TEST(Cli07, BadObstaclesExitTwoWithTheReason) {
  // An unknown kind, at its line, with the kinds there are.
  expectRefused("--scene " + smokeWith("kind.toml", "kind = \"star\"\n"),
                {"kind.toml:6", "star", "circle", "box", "capsule", "metaballs", "terrain", "mask"});
  // A negative radius, at its line.
  expectRefused("--scene " + smokeWith("radius.toml", "kind = \"circle\"\nradius = -0.1\n"), {"radius.toml:7", "radius"});
  // A key that is not for the kind.
  expectRefused("--scene " + smokeWith("key.toml", "kind = \"circle\"\nhalf_width = 0.1\n"), {"key.toml:7", "half_width"});
  // Obstacles that cover the whole domain.
  expectRefused("--scene " + smokeWith("cover.toml", "kind = \"box\"\nhalf_width = 0.6\nhalf_height = 0.6\n"),
                {"cover the whole domain"});
  // solver = split with obstacles.
  expectRefused("--scene " + smokeWith("split.toml", "kind = \"circle\"\n") + " --set solver=split",
                {"obstacles run with solver = one-pass"});
  // A fluid that is neither smoke nor liquid, at its line.
  expectRefused("--scene " + smokeWith("fluid.toml", "kind = \"circle\"\n", "fluid = \"honey\"\n"), {"fluid.toml:1", "honey", "liquid"});
}

TEST(Cli07, AMaskThatIsMissingOrNotAPngExitsTwo) {
  const std::string missing = smokeWith("missing.toml", "kind = \"mask\"\nimage = \"nowhere.png\"\n");
  expectRefused("--scene " + missing, {"nowhere.png"});
  const std::string scene = smokeWith("text.toml", "kind = \"mask\"\nimage = \"not_a_png.png\"\n");
  sf::test::writeText(fs::path(scene).parent_path() / "not_a_png.png", "this is text, not a picture\n");
  expectRefused("--scene " + scene, {"not_a_png.png", "PNG"});
}

TEST(Cli07, DescribeListsTheObstaclePasses) {
  const auto smoke = runCommand(kProgram + " --describe --scene " + kScenes + "carved_small.toml");
  ASSERT_EQ(smoke.exitCode, 0) << smoke.output;
  for (const char* pass : {"obstacle field", "obstacle gradient", "obstacle boundary", "one pass"})
    EXPECT_NE(smoke.output.find(pass), std::string::npos) << pass << " in: " << smoke.output;
  EXPECT_EQ(smoke.output.find("push out"), std::string::npos) << "the smoke has no push out";
  const auto liquid = runCommand(kProgram + " --describe --scene " + kScenes + "paddle_small.toml --set obstacle_gradient=analytic");
  ASSERT_EQ(liquid.exitCode, 0) << liquid.output;
  for (const char* pass : {"obstacle field", "obstacle boundary", "push out", "splat gather"})
    EXPECT_NE(liquid.output.find(pass), std::string::npos) << pass << " in: " << liquid.output;
  EXPECT_EQ(liquid.output.find("obstacle gradient"), std::string::npos) << "analytic: no gradient pass";
}

TEST(Cli07, ListParamsHasTheObstacleParameters) {
  const auto r = runCommand(kProgram + " --list-params --scene " + kScenes + "carved_small.toml");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"obstacle_gradient", "drag_speed_max", "show_obstacle", "obstacles", "solver"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
}

TEST(Cli07, FluidLiquidRunsChapter05sSolver) {
  const auto r = runCommand(kProgram + " --list-params --scene " + kScenes + "paddle_small.toml");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"particles_per_cell", "integrator", "wall_density", "obstacle_gradient"})
    EXPECT_NE(r.output.find(name), std::string::npos) << name;
  EXPECT_EQ(r.output.find("smoke_resolution"), std::string::npos) << "chapter 03's parameters are not the liquid's";
  const fs::path out = fs::path(sf::test::scratchDir()) / "dump";
  const auto run = runCommand(kProgram + " --headless --steps 3 --scene " + kScenes + "paddle_small.toml --dump " + out.string() +
                              " --stats " + (out / "stats.csv").string());
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("particles on 48^2"), std::string::npos) << run.output;
  for (const char* file : {"obstacle_sdf.npy", "obstacle_grad_x.npy", "obstacle_grad_y.npy", "particles_x.npy", "particles_u.npy"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  const std::string stats = sf::test::readText(out / "stats.csv");
  for (const char* column : {"obstacle_speed", "particles_pushed", "particles_inside"})
    EXPECT_NE(stats.find(column), std::string::npos) << column;
}

TEST(Cli07, WithoutASceneItRunsTheDefaultSceneFromAnyFolder) {
  const auto r = runCommand("cd '" + sf::test::scratchDir() + "' && " + kProgram + " --headless --steps 1 --set resolution=32 --set smoke_resolution=32");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("one-pass"), std::string::npos) << "the default scene is smoke: " << r.output;
  const auto d = runCommand("cd '" + sf::test::scratchDir() + "' && " + kProgram + " --describe --set resolution=32 --set smoke_resolution=32");
  ASSERT_EQ(d.exitCode, 0) << d.output;
  EXPECT_NE(d.output.find("obstacle boundary"), std::string::npos) << "the default scene has its cylinder: " << d.output;
  // Its smoke, which the cylinder sweeps into its wake: the smoke effect's passes run.
  EXPECT_NE(d.output.find("(smoke)"), std::string::npos) << "the default scene draws smoke: " << d.output;
  // On a software renderer (llvmpipe: no GPU) the small cylinder, said in one line; --full: the
  // full-size one there too, without the line.
  const bool software = sf::test::context().info().softwareRenderer();
  EXPECT_EQ(r.output.find("): running smoke_past_cylinder_small.toml (32x32 cells); --full (or --scene "
                          "chapters/07_obstacles/scenes/smoke_past_cylinder.toml) for the full-size default\n") != std::string::npos,
            software)
      << r.output;
  const auto full = runCommand(kProgram + " --describe --full --set resolution=32 --set smoke_resolution=32");
  ASSERT_EQ(full.exitCode, 0) << full.output;
  EXPECT_EQ(full.output.find("no GPU"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("obstacle boundary"), std::string::npos) << full.output;
}
