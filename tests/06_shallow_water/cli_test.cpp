// Chapter 06's program as a user runs it: bad input exits 2 with the reason (a ground image that
// is missing or is not an image, a negative initial height, g <= 0), --describe's passes and
// fields for each variant, the dumps with their shapes, --list-params, and the main scene from
// another working directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "gl/paths.h"
#include "support/npy.h"
#include "support/default_scene.h"
#include "support/gl_environment.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch06_shallow_water");
const std::string kScenes = (sf::sourceRoot() / "chapters/06_shallow_water/scenes").string() + "/";

void expectUsageError(const std::string& args, const std::string& reason) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 " + args, {reason});
}
}  // namespace

TEST(Cli, AGroundImageThatIsMissingFails) {
  const std::string scene = sf::test::scratchFile("missing.toml",
                                                  "[params]\nresolution = 32\nparticles_across = 32\n\n"
                                                  "[ground]\nkind = \"image\"\nfile = \"no_such_terrain.png\"\n\n[water]\nlevel = 0.1\n");
  expectUsageError("--scene " + scene, "missing.toml:");
  expectUsageError("--scene " + scene, "no_such_terrain.png");
}

TEST(Cli, AGroundImageThatIsNotAnImageFails) {
  const std::string text = sf::test::scratchFile("not_an_image.png", "this is a text file, not a PNG\n");
  const std::string scene = sf::test::scratchFile("bad_image.toml",
                                                  "[params]\nresolution = 32\nparticles_across = 32\n\n"
                                                  "[ground]\nkind = \"image\"\nfile = \"" + fs::path(text).filename().string() +
                                                      "\"\n\n[water]\nlevel = 0.1\n");
  expectUsageError("--scene " + scene, "bad_image.toml:");
  expectUsageError("--scene " + scene, "ground image cannot be read");
}

TEST(Cli, ANegativeInitialHeightFails) {
  const std::string shape = sf::test::scratchFile("negative.toml",
                                                  "[params]\nresolution = 32\nparticles_across = 32\n\n"
                                                  "[[shape]]\nkind = \"box\"\nx = 0.25\ny = 0.5\nwidth = 0.5\nheight = 1.0\nvalue = -0.1\n");
  expectUsageError("--scene " + shape, "negative initial height");
  expectUsageError("--scene " + shape, "negative.toml:5");
  const std::string level = sf::test::scratchFile("negative_level.toml", "[params]\nresolution = 32\n\n[water]\nlevel = -0.1\n");
  expectUsageError("--scene " + level, "negative_level.toml:5");
}

TEST(Cli, GravityZeroOrBelowFails) {
  const std::string small = "--scene " + kScenes + "dam_break_dry_small.toml ";
  expectUsageError(small + "--set gravity=0", "g must be > 0");
  expectUsageError(small + "--set gravity=-9.81", "gravity = -9.81 is out of range");
  expectUsageError(small + "--set solver=eulerian --set gravity=0", "g must be > 0");
}

TEST(Cli, DescribeListsEachVariantsPassesAndFieldsOnly) {
  const auto p = runCommand(kProgram + " --headless --describe --scene " + kScenes + "waves_small.toml");
  ASSERT_EQ(p.exitCode, 0) << p.output;
  size_t at = 0;
  for (const char* pass : {"dt limits", "splat gather", "normalise", "surface", "forces", "walls", "blend", "move"}) {
    const size_t next = p.output.find(std::string(". ") + pass, at);
    EXPECT_NE(next, std::string::npos) << pass << " (in order) in:\n" << p.output;
    if (next != std::string::npos) at = next;
  }
  EXPECT_NE(p.output.find("effects running: wall_correction"), std::string::npos) << p.output;
  for (const char* field : {"wall correction", "ground", "surface", "velocity new", "splat", "grid"})
    EXPECT_NE(p.output.find(std::string("  ") + field + " "), std::string::npos) << field << " in:\n" << p.output;
  for (const char* absent : {"advect velocity", "continuity", "  height "})
    EXPECT_EQ(p.output.find(absent), std::string::npos) << absent << " in the particles' run:\n" << p.output;

  const auto e = runCommand(kProgram + " --headless --describe --scene " + kScenes + "waves_small.toml --set solver=eulerian");
  ASSERT_EQ(e.exitCode, 0) << e.output;
  at = 0;
  for (const char* pass : {"dt limits", "advect velocity", "continuity", "dry cells", "surface", "forces", "walls"}) {
    const size_t next = e.output.find(std::string(". ") + pass, at);
    EXPECT_NE(next, std::string::npos) << pass << " (in order) in:\n" << e.output;
    if (next != std::string::npos) at = next;
  }
  for (const char* absent : {"splat", "blend", "move", "wall correction", "velocity new"})
    EXPECT_EQ(e.output.find(absent), std::string::npos) << absent << " in the eulerian run:\n" << e.output;

  const auto off = runCommand(kProgram + " --headless --describe --scene " + kScenes + "waves_small.toml --set wall_correction=false");
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("wall correction"), std::string::npos) << off.output;
  EXPECT_NE(off.output.find("effects off: wall_correction"), std::string::npos) << off.output;
}

TEST(Cli, DumpWritesEveryNamedArrayWithItsShape) {
  const fs::path out = fs::path(sf::test::scratchDir()) / "dump";
  const auto r = runCommand(kProgram + " --headless --steps 5 --scene " + kScenes + "dam_break_dry_small.toml --set resolution=32 --dump " +
                            out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* grid : {"height", "ground", "surface", "u", "v"}) {
    const auto a = sf::test::loadNpy(out / (std::string(grid) + ".npy"));
    EXPECT_EQ(a.shape, (std::vector<size_t>{32, 32})) << grid;
  }
  // The column x < 0.5 of the 64-across lattice: 32 x 64 particles.
  const auto x = sf::test::loadNpy(out / "particles_x.npy"), u = sf::test::loadNpy(out / "particles_u.npy"),
             h = sf::test::loadNpy(out / "particles_h.npy");
  EXPECT_EQ(x.shape, (std::vector<size_t>{2048, 2}));
  EXPECT_EQ(u.shape, x.shape);
  EXPECT_EQ(h.shape, (std::vector<size_t>{2048, 1}));
  for (size_t p = 0; p < h.shape[0]; ++p) ASSERT_FLOAT_EQ(h.at(p, 0), 0.1f) << "a particle keeps the height it was seeded with: " << p;
  const std::string json = sf::test::readText(out / "fields.json");
  for (const char* name : {"height", "ground", "surface", "particles_x", "particles_u", "particles_h"})
    EXPECT_NE(json.find(std::string("\"") + name + "\""), std::string::npos) << name << " in " << json;

  const fs::path eulerian = fs::path(sf::test::scratchDir()) / "eulerian";
  const auto e = runCommand(kProgram + " --headless --steps 5 --scene " + kScenes + "dam_break_dry_small.toml --set resolution=32 " +
                            "--set solver=eulerian --dump " + eulerian.string());
  ASSERT_EQ(e.exitCode, 0) << e.output;
  EXPECT_EQ(sf::test::loadNpy(eulerian / "height.npy").shape, (std::vector<size_t>{32, 32}));
  EXPECT_FALSE(fs::exists(eulerian / "particles_x.npy")) << "the eulerian variant has no particles";
}

TEST(Cli, StatsHaveTheChaptersColumns) {
  const fs::path stats = fs::path(sf::test::scratchDir()) / "stats.csv";
  const auto r = runCommand(kProgram + " --headless --steps 3 --scene " + kScenes + "lake_at_rest_small.toml --stats " + stats.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string text = sf::test::readText(stats);
  for (const char* column : {",particles,", ",volume,", ",particle_volume,", ",h_max,", ",wave_speed,", ",dt_cfl,", ",potential_energy,",
                             ",surface_deviation,", ",front_x"})
    EXPECT_NE(text.find(column), std::string::npos) << column << " in:\n" << text;
}

TEST(Cli, ListParamsNamesTheChaptersKnobs) {
  const auto r = runCommand(kProgram + " --list-params");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"method", "radius", "resolution", "solver", "particles_across", "gravity", "timestep", "safety", "integrator",
                           "velocity_scheme", "continuity", "force_x", "force_y", "force_max", "force_period", "display", "height_scale",
                           "camera_yaw", "camera_pitch", "camera_distance", "wall_correction"})
    EXPECT_NE(r.output.find(std::string(name) + " "), std::string::npos) << name << " in:\n" << r.output;
}

// Without --scene the program runs the chapter's main scene, waves.toml with its [params] (256^2,
// 203 particles across: 41,209 in the full box), from any working directory; on a software
// renderer (llvmpipe: no GPU) waves_small.toml (64^2, 4,096), said in one line; --full runs the
// main scene there too.
TEST(Cli, WithoutASceneItRunsTheWavesFromAnyFolderOrTheSmallOnesWithoutAGpu) {
  sf::test::expectTheDefaultSceneFitsTheRenderer(kProgram, "06_shallow_water",
                                                 "): running waves_small.toml (64x64 cells); --full (or --scene "
                                                 "chapters/06_shallow_water/scenes/waves.toml) for the full-size default\n",
                                                 "4096 particles on 64^2", "41209 particles on 256^2");
}

// The split view as --png --colorbar writes it: two squares side by side (the mesh, the depth's
// colormap), no band of the picture left black, and the bar under the right half only, the half
// it colours.
TEST(Cli, TheSplitViewFillsItsPictureAndItsBarCoversTheDepthHalf) {
  const std::string png = sf::test::scratchDir() + "/split.png";
  const auto r = runCommand(kProgram + " --headless --scene " + kScenes + "waves_small.toml --set resolution=32 --steps 2 --scale 8 " +
                            "--set display=split --colorbar --png " + png);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Png p = sf::test::loadPng(png);
  const int side = 32 * 8;
  ASSERT_EQ(p.width, 2 * side) << "the mesh and the depth, each a square";
  ASSERT_GT(p.height, side) << "the bar adds rows under the picture";
  auto dark = [&](int x, int y) { return p.at(x, y)[0] + p.at(x, y)[1] + p.at(x, y)[2] < 3 * 12; };
  // No band of rows of either half is black (the old split view's quarter-high bands above and
  // below the depth's square), and the depth's half has no black pixel at all.
  for (int half = 0; half < 2; ++half)
    for (int y = 0; y < side; ++y) {
      int black = 0;
      for (int x = half * side; x < (half + 1) * side; ++x) black += dark(x, y);
      ASSERT_LT(black, side) << "row " << y << " of the " << (half ? "right" : "left") << " half is black";
      if (half == 1) {
        ASSERT_EQ(black, 0) << "row " << y << " of the depth's square";
      }
    }
  // The bar: under the right half, the colormap's colours; under the left half, white.
  int row = -1;
  for (int y = side; y < p.height && row < 0; ++y)
    if (std::abs(p.at(side, y)[0] - p.at(2 * side - 1, y)[0]) + std::abs(p.at(side, y)[2] - p.at(2 * side - 1, y)[2]) > 60) row = y;
  ASSERT_GE(row, 0) << "no colour bar under the depth's half";
  for (int x = 0; x < side; x += 16) EXPECT_EQ(p.at(x, row)[0] + p.at(x, row)[1] + p.at(x, row)[2], 3 * 255) << "column " << x;
}

// The mesh colours by no one value: --colorbar is refused before the first step, naming it.
TEST(Cli, TheMeshHasNoColourBarAndSaysSoBeforeTheRun) {
  const std::string png = sf::test::scratchDir() + "/mesh.png";
  // A step count it could never finish: only a refusal before the first step ends it in time.
  const auto r = runCommand("timeout 60 " + kProgram + " --headless --scene " + kScenes + "waves_small.toml --steps 100000000 " +
                            "--set display=mesh --colorbar --png " + png);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--colorbar: display = mesh"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(png));
}

// The user's force is an effect: --describe marks its pass with its name, a scene's list without
// it builds no such pass, and a scene naming an effect the chapter does not offer fails at its
// line with the list of those it does.
TEST(Cli, TheForceIsAnEffectAndAnUnknownOneFailsAtItsLine) {
  const auto on = runCommand(kProgram + " --headless --describe --scene " + kScenes + "waves_small.toml");
  ASSERT_EQ(on.exitCode, 0) << on.output;
  EXPECT_NE(on.output.find(". force  (force)"), std::string::npos) << on.output;
  const std::string still = sf::test::scratchFile("still.toml", "effects = [\"wall_correction\"]\n[params]\nresolution = 32\n"
                                                                "particles_across = 32\n[water]\nlevel = 0.1\n");
  const auto off = runCommand(kProgram + " --headless --describe --scene " + still);
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("(force)"), std::string::npos) << off.output;
  EXPECT_NE(off.output.find("effects off: force"), std::string::npos) << off.output;

  const std::string unknown = sf::test::scratchFile("unknown.toml", "effects = [\"forse\"]\n");
  expectUsageError("--scene " + unknown, unknown + ":1:12: unknown effect 'forse' (did you mean 'force'?)");
  expectUsageError("--scene " + unknown, "this chapter's effects: wall_correction, force");
}
