// The chapter program as a user runs it: the outputs of DESIGN §4 and exit code 2 with a
// message that names the problem for each kind of bad input.
#include <array>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "app/files.h"
#include "app/scene.h"
#include "diffusion_cpu.h"
#include "gl/paths.h"
#include "support/csv.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::readText;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch00_hello_grid");

// A private copy of the shaders/ tree, to break on purpose; the program finds it via SF_ROOT.
fs::path copyOfShaders(const fs::path& dir) {
  fs::copy(sf::sourceRoot() / "shaders", dir / "shaders", fs::copy_options::recursive);
  return dir;
}
}  // namespace

TEST(Cli, HeadlessRunWritesPngStatsAndDumpThatTheCpuTwinReproduces) {
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand("cd " + dir.string() + " && " + kProgram +
                            " --headless --steps 100 --png out.png --stats stats.csv --dump out/");
  ASSERT_EQ(r.exitCode, 0) << r.output;

  const sf::test::Png png = sf::test::loadPng(dir / "out.png");
  ASSERT_FALSE(png.rgba.empty()) << png.failure;
  EXPECT_EQ(png.width, 512);
  std::set<unsigned> colours;
  const unsigned char* px = png.rgba.data();
  for (int k = 0; k < png.width * png.height; ++k) colours.insert(unsigned(px[4 * k]) << 16 | unsigned(px[4 * k + 1]) << 8 | px[4 * k + 2]);
  EXPECT_GT(colours.size(), 50u) << "a non-blank picture has many colours";

  const sf::test::Csv stats = sf::test::readCsv(dir / "stats.csv");
  const std::vector<std::string> contract = {"step", "t", "dt", "mass", "mass_drift", "max_speed", "cfl", "kinetic_energy",
                                             "divergence_l2", "nan_count", "gpu_ms", "realtime_factor"};
  ASSERT_GE(stats.columns.size(), contract.size());
  EXPECT_EQ(std::vector<std::string>(stats.columns.begin(), stats.columns.begin() + long(contract.size())), contract)
      << "every chapter's columns first, in the documented order";
  for (const char* own : {"min", "max", "substeps"}) EXPECT_TRUE(stats.has(own)) << own;
  EXPECT_EQ(stats.rows.size(), 101u) << "the initial state and one row per step";
  // Nothing moves in chapter 00, and the walls keep the mass (fp32: a few parts in 1e8 after
  // 100 steps, see the book's table; 1e-6 leaves room and still catches a leak at a wall).
  const auto mass = stats.numbers("mass"), drift = stats.numbers("mass_drift"), speed = stats.numbers("max_speed"),
             cfl = stats.numbers("cfl"), max = stats.numbers("max"), steps = stats.numbers("step");
  for (size_t n = 0; n < mass.size(); ++n) {
    EXPECT_EQ(steps[n], double(n));
    EXPECT_EQ(speed[n], 0);
    EXPECT_EQ(cfl[n], 0);
    EXPECT_NEAR(drift[n], (mass[n] - mass[0]) / mass[0], 1e-8);
    EXPECT_LT(std::abs(drift[n]), 1e-6);
  }
  EXPECT_LT(max.back(), max.front()) << "the peak flattens";

  const auto value = sf::app::readNpy(dir / "out/value.npy");
  ASSERT_EQ(value.shape, (std::vector<size_t>{128, 128}));
  hello::Grid u = hello::initialField(sf::app::Scene(), 128, 1);
  const auto sub = hello::substeps(1e-3, 0.01, 1.0 / 128);
  for (int s = 0; s < 100; ++s)
    for (int k = 0; k < sub.count; ++k) u = hello::diffuseStep(u, sub.alpha);
  float worst = 0;
  for (size_t k = 0; k < value.data.size(); ++k) worst = std::max(worst, std::abs(value.data[k] - u.data()[k]));
  EXPECT_LT(worst, 1e-5f) << "the dumped field is what the CPU twin computes";
  EXPECT_NE(readText(dir / "out/fields.json").find("\"axes\": \"y,x\""), std::string::npos);
}

TEST(Cli, PngShowsTheBottomLeftCellAtTheBottomLeftInTheColormapsEnds) {
  // A 16-cell grid, hot (1 = display_max, viridis' top) in its 4 x 4 bottom-left cells and 0
  // elsewhere. The ends of viridis are matplotlib's #440154 and #fde725; the shader's stops
  // are rounded to 3 decimals, so the 8-bit colours may be 1 off.
  const fs::path scene = sf::test::scratchFile("corner.toml", "[params]\nresolution = 16\n\n[[shape]]\nkind = \"box\"\n"
                                                              "x = 0.125\ny = 0.125\nwidth = 0.25\nheight = 0.25\nvalue = 1.0\n");
  const fs::path png = scene.parent_path() / "corner.png";
  const auto r = runCommand(kProgram + " --headless --steps 0 --scale 2 --scene " + scene.string() + " --png " + png.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Png picture = sf::test::loadPng(png);
  ASSERT_FALSE(picture.rgba.empty()) << picture.failure;
  const int w = picture.width, h = picture.height;
  ASSERT_EQ(w, 32);
  ASSERT_EQ(h, 32);
  auto near = [&](int x, int row, std::array<int, 3> rgb) {  // row 0 is the PNG's top
    const unsigned char* p = picture.at(x, row);
    return std::abs(p[0] - rgb[0]) <= 1 && std::abs(p[1] - rgb[1]) <= 1 && std::abs(p[2] - rgb[2]) <= 1;
  };
  const std::array<int, 3> hot{0xfd, 0xe7, 0x25}, cold{0x44, 0x01, 0x54};
  EXPECT_TRUE(near(0, h - 1, hot)) << "bottom left is the hot corner";
  EXPECT_TRUE(near(7, h - 8, hot)) << "so is the whole 4 x 4-cell box";
  EXPECT_TRUE(near(8, h - 1, cold)) << "and no further";
  EXPECT_TRUE(near(w - 1, 0, cold)) << "top right";
  EXPECT_TRUE(near(0, 0, cold)) << "top left: a picture upside down would be hot here";
  EXPECT_TRUE(near(w - 1, h - 1, cold)) << "bottom right: a mirrored picture would be hot here";
}

TEST(Cli, FramesAreWrittenEveryKSteps) {
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --steps 20 --every 5 --frames " + (dir / "f").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir / "f")) count += e.path().extension() == ".png";
  EXPECT_EQ(count, 5) << "frames 0, 5, 10, 15, 20";
}

TEST(Cli, ListParamsShowsRangesAndUnits) {
  const auto r = runCommand(kProgram + " --list-params");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("diffusivity (float)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("domain^2/s"), std::string::npos) << r.output;
}

TEST(Cli, UnknownParameterSuggestsTheNearest) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set difusivity=0.1", {"did you mean 'diffusivity'"});
}

TEST(Cli, OutOfRangeValueSaysTheRange) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set resolution=5", {"out of range [16, 1024] cells"});
}

TEST(Cli, MalformedSceneGivesFileLineColumn) {
  const fs::path scene = sf::test::scratchFile("bad.toml", "[params]\ndt = 0.01\n[[shape]]\nkind = \"disk\"\nradius = \n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene.string(), {scene.string() + ":5:"});
}

TEST(Cli, UnknownShapeKindIsReportedAtItsLine) {
  const fs::path scene = sf::test::scratchFile("shape.toml", "[[shape]]\nkind = \"triangle\"\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene.string(), {scene.string() + ":1:", "\"triangle\""});
}

TEST(Cli, MissingSceneFileIsNamed) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene /nonexistent/scene.toml", {"/nonexistent/scene.toml"});
}

TEST(Cli, MissingShaderListsThePathsSearched) {
  const fs::path root = copyOfShaders(sf::test::scratchDir());
  fs::remove(root / "shaders/00_hello_grid/paint.frag");
  const auto r = runCommand("SF_ROOT=" + root.string() + " " + kProgram + " --headless --steps 1");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("00_hello_grid/paint.frag' not found; searched:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find((root / "shaders/00_hello_grid/paint.frag").string()), std::string::npos) << r.output;
}

TEST(Cli, ShaderCompileErrorPointsIntoTheIncludedFile) {
  const fs::path root = copyOfShaders(sf::test::scratchDir());
  const fs::path stencil = root / "shaders/00_hello_grid/diffusion_stencil.glsl";
  std::string text = readText(stencil);
  const std::string good = "    return u + alpha";
  const auto at = text.find(good);
  ASSERT_NE(at, std::string::npos);
  const int line = 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
  text.replace(at, good.size(), "    return u + alpah");
  std::ofstream(stencil) << text;
  sf::test::expectRefused("SF_ROOT=" + root.string() + " " + kProgram + " --headless --steps 1", {stencil.string() + ":" + std::to_string(line) + ":"});
}

TEST(Cli, UnknownFlagIsUsageErrorWithTheNearestFlag) {
  sf::test::expectRefused(kProgram + " --headles", {"--headles: did you mean --headless?"});
  sf::test::expectRefused(kProgram + " --headless --stpes=3", {"--stpes=3: did you mean --steps?"});
}

TEST(Cli, UnwritableOutputPlaceIsBadInputFoundBeforeTheRun) {
  const fs::path dir = sf::test::scratchDir();
  // /proc exists and is a folder, but no file can be made in it, not even by root.
  sf::test::expectRefused(kProgram + " --headless --steps 1 --stats " + (dir / "s.csv").string() + " --png /proc/x.png", {"--png /proc/x.png: cannot write into the folder /proc"});
  EXPECT_FALSE(fs::exists(dir / "s.csv")) << "nothing is written when an output cannot be";
  sf::test::expectRefused(kProgram + " --headless --steps 1 --frames /proc", {"--frames /proc: cannot write into"});
}

TEST(Cli, MissingSceneNamesEachPlaceSearchedOnce) {
  const std::string root = sf::sourceRoot().string();
  auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  // From the source tree the working folder and the source tree are one place.
  const auto here = runCommand("cd " + root + " && " + kProgram + " --headless --steps 1 --scene no_such_scene.toml");
  EXPECT_EQ(here.exitCode, 2) << here.output;
  EXPECT_NE(here.output.find("(looked in " + root + ")"), std::string::npos) << here.output;
  EXPECT_EQ(count(here.output, root), 1u) << here.output;
  // From elsewhere, both.
  const std::string dir = sf::test::scratchDir();
  sf::test::expectRefused("cd " + dir + " && " + kProgram + " --headless --steps 1 --scene no_such_scene.toml", {"(looked in " + dir + " and " + root + ")"});
}

TEST(Cli, HeadlessRunWithoutOutputsSaysWhatItCouldWrite) {
  const auto none = runCommand(kProgram + " --headless --steps 1");
  EXPECT_EQ(none.exitCode, 0) << none.output;
  EXPECT_NE(none.output.find("nothing written; ask for --png FILE, --stats FILE, --dump DIR or --frames DIR"), std::string::npos)
      << none.output;
  const auto some = runCommand(kProgram + " --headless --steps 1 --stats " + sf::test::scratchDir() + "/s.csv");
  EXPECT_EQ(some.exitCode, 0) << some.output;
  EXPECT_EQ(some.output.find("nothing written"), std::string::npos) << "said only when nothing was asked for: " << some.output;
}

TEST(Cli, OutputIntoAMissingPlaceFailsWithoutPartialFiles) {
  const fs::path dir = sf::test::scratchDir();
  fs::create_directories(dir / "blocker.png");  // the PNG path is a directory: cannot be written
  sf::test::expectRefused("cd " + dir.string() + " && " + kProgram + " --headless --steps 2 --png blocker.png", {"blocker.png"});
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "blocker.png");
}

TEST(Cli, UntilRunsToTheStepNearestThatTime) {
  const fs::path dir = sf::test::scratchDir();
  // dt = 0.01 s: t = 0.05 s is five steps, and the stats have the initial row plus five.
  const auto r = runCommand(kProgram + " --headless --until 0.05 --stats " + (dir / "s.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("5 steps, t = 0.05 s"), std::string::npos) << r.output;
  const auto both = runCommand(kProgram + " --headless --until 1 --steps 3");
  EXPECT_EQ(both.exitCode, 2) << both.output;
}

TEST(Cli, MisspeltShapeKeyIsReportedNotIgnored) {
  const fs::path scene = sf::test::scratchFile("typo.toml", "[[shape]]\nkind = \"disk\"\nradus = 0.3\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene.string(), {scene.string() + ":3:", "did you mean 'radius'"});
}

TEST(Cli, SceneRelativeToTheSourceTreeIsFoundFromAnyFolder) {
  const auto r = runCommand("cd " + sf::test::scratchDir() + " && " + kProgram +
                            " --headless --steps 1 --scene chapters/00_hello_grid/scenes/noise.toml");
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(Cli, DumpReplacesTheFieldsOfAnEarlierDump) {
  const fs::path dir = fs::path(sf::test::scratchDir()) / "dump";
  fs::create_directories(dir);
  std::ofstream(dir / "fields.json") << "{\"fields\": [{\"name\": \"old\", \"file\": \"old.npy\"}]}\n";
  std::ofstream(dir / "old.npy") << "stale";
  std::ofstream(dir / "notes.txt") << "mine";
  const auto r = runCommand(kProgram + " --headless --steps 1 --dump " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "old.npy")) << "a field the earlier dump listed and this one did not write";
  EXPECT_TRUE(fs::exists(dir / "value.npy"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt")) << "files no dump wrote are left alone";
}

TEST(Cli, OutputPlacesThatCannotBeMadeAreBadInputFoundBeforeTheRun) {
  const fs::path dir = sf::test::scratchDir();
  std::ofstream(dir / "afile") << "x";
  sf::test::expectRefused(kProgram + " --headless --steps 1 --dump " + (dir / "afile").string(), {"--dump"});
  fs::create_directories(dir / "adir");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --stats " + (dir / "s.csv").string() + " --png " + (dir / "adir").string(), {"is a folder"});
  EXPECT_FALSE(fs::exists(dir / "s.csv")) << "nothing is written when an output cannot be";
}

// Chapter 00 offers no effects (its solver is one pass, nothing to add or leave out): a scene
// that names one fails at its `effects` key with exit 2 and says so.
TEST(Cli, ASceneThatNamesAnEffectFailsAtItsLine) {
  const std::string scene = sf::test::scratchFile("effects.toml", "# a scene\neffects = [\"smoke\"]\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene,
                          {scene + ":2:11: 'effects': this chapter has no effects to choose from"});
}
