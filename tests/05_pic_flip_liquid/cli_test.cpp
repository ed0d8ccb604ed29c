// Chapter 05's program as a user runs it: bad input exits 2 with the reason (a shape outside
// the box at its line, r and radius out of range, a manual dt of 0), an emitter that fills the
// buffer (the run goes on, says when once, and holds exactly max_particles), --describe's passes,
// the dumps and --list-params.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gl/paths.h"
#include "support/npy.h"
#include "support/default_scene.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch05_pic_flip_liquid");
const std::string kScenes = (sf::sourceRoot() / "chapters/05_pic_flip_liquid/scenes").string() + "/";

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST(Cli, AShapeOutsideTheBoxFailsAtItsLine) {
  const std::string scene = sf::test::scratchFile("outside.toml",
                                                  "# a column reaching past the right wall\n"
                                                  "[params]\nresolution = 32\n\n"
                                                  "[[shape]]\nkind = \"box\"\nx = 0.9\ny = 0.25\nwidth = 0.4\nheight = 0.5\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene, {"outside.toml:5", "outside the domain"});  // file:line of the [[shape]]
}

TEST(Cli, ValuesOutOfRangeAndAZeroStepExitTwo) {
  const std::string run = kProgram + " --headless --steps 1 --set resolution=32 ";
  sf::test::expectRefused(run + "--set r=1.5", {"r = 1.5 is out of range [0, 1]"});
  sf::test::expectRefused(run + "--set radius=0", {"radius = 0 is out of range [1, 6]"});
  sf::test::expectRefused(run + "--set timestep=manual --set dt=0", {"a manual time step must be > 0"});
  const std::string emitter = sf::test::scratchFile("emitter.toml",
                                                    "[params]\nresolution = 32\n\n"
                                                    "[[emitter]]\nx = 0.97\ny = 0.5\nradius = 0.05\nrate = 100\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + emitter, {"emitter.toml:", "reaches outside the box"});
}

TEST(Cli, AnEmitterThatFillsTheBufferStopsOnceAndTheRunGoesOn) {
  // pour_small: max_particles 2000, 30,000 a second, full after ~190 of the 300 steps.
  const fs::path out = fs::path(sf::test::scratchDir()) / "dump";
  const auto r = runCommand(kProgram + " --headless --steps 300 --scene " + kScenes + "pour_small.toml --dump " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(count(r.output, "emitter stopped at step"), 1u) << r.output;
  EXPECT_NE(r.output.find("the particle buffer (max_particles 2000) is full"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("300 steps"), std::string::npos) << "the run went on to its end: " << r.output;
  const auto x = sf::test::loadNpy(out / "particles_x.npy");
  ASSERT_EQ(x.shape.size(), 2u);
  EXPECT_EQ(x.shape[0], 2000u) << "exactly the buffer, never more";
}

TEST(Cli, DescribeListsThePasses) {
  const auto r = runCommand(kProgram + " --headless --describe --scene " + kScenes + "pour_small.toml --set projection=true");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  size_t at = 0;
  for (const char* pass : {"dt limits", "splat gather", "normalise", "forces", "walls", "divergence", "jacobi", "project", "blend",
                           "move", "emit"}) {
    const size_t next = r.output.find(std::string(". ") + pass, at);
    EXPECT_NE(next, std::string::npos) << pass << " (in order) in:\n" << r.output;
    if (next != std::string::npos) at = next;
  }
  EXPECT_NE(r.output.find("effects running: wall_density, projection, emitter"), std::string::npos) << r.output;
}

TEST(Cli, DumpWritesTheParticlesAndFieldsJson) {
  const fs::path out = fs::path(sf::test::scratchDir()) / "dump";
  const auto r = runCommand(kProgram + " --headless --steps 5 --scene " + kScenes + "dam_break_small.toml --set resolution=32 --dump " +
                            out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto x = sf::test::loadNpy(out / "particles_x.npy"), u = sf::test::loadNpy(out / "particles_u.npy");
  // The column a = 0.25 by 0.5 at 32^2 and 8 a cell: 8 x 16 cells x 8 = 1024 particles.
  EXPECT_EQ(x.shape, (std::vector<size_t>{1024, 2}));
  EXPECT_EQ(u.shape, x.shape);
  for (size_t p = 0; p < x.shape[0]; ++p)
    for (size_t k = 0; k < 2; ++k) ASSERT_TRUE(x.at(p, k) > 0 && x.at(p, k) < 1) << p;
  const std::string json = sf::test::readText(out / "fields.json");
  for (const char* name : {"particles_x", "particles_u", "density", "u_new", "v_new"})
    EXPECT_NE(json.find(std::string("\"") + name + "\""), std::string::npos) << name << " in " << json;
  EXPECT_NE(json.find("particle,component"), std::string::npos) << json;
}

TEST(Cli, ListParamsNamesTheChaptersKnobs) {
  const auto r = runCommand(kProgram + " --list-params");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"method", "radius", "particles_per_cell", "pressure", "k", "gamma", "rest_density", "gravity", "timestep",
                           "safety", "integrator", "max_particles", "display", "surface_threshold", "wall_density", "projection",
                           "jacobi", "emitter"})
    EXPECT_NE(r.output.find(std::string(name) + " "), std::string::npos) << name << " in:\n" << r.output;
  EXPECT_NE(r.output.find("r "), std::string::npos);
}

// Without --scene the program runs the chapter's main scene, the paper's dam break with its
// [params] (256^2, 8 a cell: 65,536 particles), from any working directory: the scene is found
// through the course folder, not the current one. On a software renderer (llvmpipe: a machine
// without a GPU, like the one the tests usually run on) it runs the small dam break instead
// (64^2: 4,096 particles) and says so in one line that names the way back; --full runs the
// paper's there too, and says nothing. --full with --scene is refused: it is about the default.
TEST(Cli, WithoutASceneItRunsTheDamBreakFromAnyFolderOrItsSmallOneWithoutAGpu) {
  sf::test::expectTheDefaultSceneFitsTheRenderer(kProgram, "05_pic_flip_liquid",
                                                 "): running dam_break_small.toml (64x64 cells); --full (or --scene "
                                                 "chapters/05_pic_flip_liquid/scenes/dam_break.toml) for the full-size default\n",
                                                 "4096 particles on 64^2", "65536 particles on 256^2");
  const auto both = runCommand(kProgram + " --headless --steps 1 --full --scene " +
                               (sf::sourceRoot() / "chapters/05_pic_flip_liquid/scenes/pool_small.toml").string());
  EXPECT_EQ(both.exitCode, 2) << both.output;
  EXPECT_TRUE(both.output.find("--scene excludes --full") != std::string::npos ||
              both.output.find("--full excludes --scene") != std::string::npos)
      << both.output;
}
