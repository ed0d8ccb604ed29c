// Chapter 05's look (display = look, the window's default picture) as the program draws it into
// its PNG: a picture of its own, not the particles; display-only (the dumped state the same with
// the look, with a far larger blur, and with a diagnostic view); and checked from outside the
// shader: a pool at rest drawn by the look shows its surface line at the pool's height, the line
// moves down as the threshold rises, a threshold above every density draws no water at all, and
// the surface lit from above is brighter than lit from below (its normal points out of the liquid).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "gl/paths.h"
#include "support/npy.h"
#include "support/picture_checks.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch05_pic_flip_liquid");
const std::string kScenes = (sf::sourceRoot() / "chapters/05_pic_flip_liquid/scenes").string() + "/";
// pool_small.toml: a layer 0.3 deep across the box, at rest, on 32^2.
constexpr double kPoolHeight = 0.3;
constexpr int kPoolCells = 32;

// The program's PNG of `scene` after `steps` steps with the --set lines `sets` (" --set a=b ...").
sf::test::Png picture(const std::string& scene, int steps, const std::string& sets, const std::string& name,
                      const std::string& more = "") {
  const fs::path png = fs::path(sf::test::scratchDir()) / (name + ".png");
  const auto r = runCommand(kProgram + " --headless --scene " + kScenes + scene + " --steps " + std::to_string(steps) + sets +
                            " --png " + png.string() + more);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return sf::test::loadPng(png);
}

// A pixel as water: the look's blues, whose blue channel is far above the red one (the background
// is a grey slate, the foam and spray near white).
bool isWater(const unsigned char* p) { return int(p[2]) - int(p[0]) > 60; }

// The surface line in column x: the first row from the top (in pixels) that is water.
int surfaceRow(const sf::test::Png& png, int x) {
  for (int y = 0; y < png.height; ++y)
    if (isWater(png.at(x, y))) return y;
  return png.height;
}

double meanLuminance(const sf::test::Png& png, int y0, int y1) {
  return sf::test::summarise(png, {png.width / 8, y0, png.width - png.width / 8, y1}).meanLuminance;
}
}  // namespace

// --list-params prints the default beside each name: the look is the window's picture.
TEST(Look, IsTheDefaultDisplayAndItsParametersAreListed) {
  const auto r = runCommand(kProgram + " --list-params");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const size_t at = r.output.find("\ndisplay ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const std::string line = r.output.substr(at + 1, r.output.find('\n', at + 1) - at - 1);
  EXPECT_NE(line.find("= look"), std::string::npos) << line;
  for (const char* name : {"look_blur", "look_light", "look_tint", "look_depth", "look_foam", "foam_speed", "surface_threshold"})
    EXPECT_NE(r.output.find(std::string("\n") + name + " "), std::string::npos) << name;
}

// The drop after 20 steps: the look is not blank, is blown to white or crushed to black nowhere
// (foam and spray stop short of white, the slate above black: 1 % allows a few stray pixels), and
// is another picture than the particles coloured by speed.
TEST(Look, IsAPictureOfItsOwnAndNotTheParticles) {
  const sf::test::Png look = picture("drop_small.toml", 20, "", "look");
  const sf::test::Png particles = picture("drop_small.toml", 20, " --set display=particles", "particles");
  ASSERT_FALSE(look.rgba.empty()) << look.failure;
  ASSERT_FALSE(particles.rgba.empty()) << particles.failure;
  EXPECT_GE(look.width, 512) << "the PNG is drawn at 512 pixels across or more, per pixel";
  const sf::test::PictureSummary s = sf::test::summarise(look);
  EXPECT_FALSE(sf::test::looksBlank(s)) << "spread " << s.luminanceSpread << ", " << s.distinctColours << " colours";
  EXPECT_LE(s.blownShare, 0.01);
  EXPECT_LE(s.crushedShare, 0.01);
  EXPECT_GT(sf::test::meanDifference(look, particles), 8.0) << "the look is (nearly) the particles view";
}

// The smoothing is the picture's alone: every dumped field (the splat's grid, u^{n+1}, the
// particles) is bit for bit the same with the look at its default blur, with the largest blur
// and with the particles drawn, each run writing its PNG every few steps as the window would.
TEST(Look, TheDisplayOnlySmoothingChangesNoSimulatedValue) {
  const fs::path dir = sf::test::scratchDir();
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"look", ""}, {"blur8", " --set look_blur=8 --set look_depth=64"}, {"particles", " --set display=particles"}};
  for (const auto& [name, sets] : runs) {
    const auto r = runCommand(kProgram + " --headless --scene " + kScenes + "drop_small.toml --steps 12" + sets + " --frames " +
                              (dir / (name + "_frames")).string() + " --png " + (dir / (name + ".png")).string() + " --dump " +
                              (dir / name).string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
  }
  size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "look")) {
    if (entry.path().extension() != ".npy") continue;
    const auto base = sf::test::loadNpy(entry.path());
    for (const char* other : {"blur8", "particles"}) {
      const auto same = sf::test::loadNpy(dir / other / entry.path().filename());
      ASSERT_EQ(base.shape, same.shape) << entry.path().filename();
      EXPECT_TRUE(base.data == same.data) << entry.path().filename() << " differs with " << other;
    }
    ++compared;
  }
  EXPECT_GE(compared, 8u) << "density, u, v, weight, u_new, v_new, particles_x, particles_u";
}

// The pool at rest after one step, drawn by the look at 512 pixels across (16 a cell): the
// surface line, the first water pixel from the top in each of five columns, is at the pool's
// height 0.3 within one cell (the half-level of the splat over a flat layer is its top; the
// jittered seeding and the splat's rounding move it by a fraction of a cell). Foam off, so that
// only the surface is read.
TEST(Look, APoolAtRestShowsItsSurfaceAtItsHeight) {
  const sf::test::Png png = picture("pool_small.toml", 1, " --set look_foam=0", "pool");
  ASSERT_FALSE(png.rgba.empty()) << png.failure;
  const double pixelsPerCell = double(png.height) / kPoolCells;
  const double expected = (1 - kPoolHeight) * png.height;
  for (int k = 1; k <= 5; ++k) {
    const int x = png.width * k / 6;
    EXPECT_NEAR(surfaceRow(png, x), expected, pixelsPerCell) << "column " << x;
  }
}

// The threshold is what makes the surface: raised from a third to nine tenths of a uniform
// fill's density the line moves down (the liquid is where the smoothed density reaches it, and
// the density falls through the surface); above every density no pixel is water.
TEST(Look, TheThresholdMakesTheSurface) {
  const sf::test::Png low = picture("pool_small.toml", 1, " --set look_foam=0 --set surface_threshold=0.3", "low");
  const sf::test::Png high = picture("pool_small.toml", 1, " --set look_foam=0 --set surface_threshold=0.9", "high");
  const sf::test::Png none = picture("pool_small.toml", 1, " --set look_foam=0 --set surface_threshold=10", "none");
  ASSERT_FALSE(low.rgba.empty() || high.rgba.empty() || none.rgba.empty());
  const int x = low.width / 2;
  EXPECT_GT(surfaceRow(high, x), surfaceRow(low, x) + 2) << "the line moves down as the threshold rises";
  size_t water = 0;
  for (int y = 0; y < none.height; ++y)
    for (int i = 0; i < none.width; ++i) water += isWater(none.at(i, y));
  EXPECT_EQ(water, 0u) << "surface_threshold = 10: no cell is that dense, so nothing is liquid";
}

// The shading reads the density's gradient as the surface's normal, pointing out of the liquid:
// the pool's surface (a band of two cells below its line) lit from above (look_light = 90) is
// brighter than lit from below (270), where its normal faces away.
TEST(Look, TheSurfaceLitFromItsSideIsBrighterThanFromTheOther) {
  const sf::test::Png above = picture("pool_small.toml", 1, " --set look_foam=0 --set look_light=90", "above");
  const sf::test::Png below = picture("pool_small.toml", 1, " --set look_foam=0 --set look_light=270", "below");
  ASSERT_FALSE(above.rgba.empty() || below.rgba.empty());
  const int line = int((1 - kPoolHeight) * above.height), cell = above.height / kPoolCells;
  const double top = meanLuminance(above, line, line + 2 * cell), bottom = meanLuminance(below, line, line + 2 * cell);
  EXPECT_GT(top, bottom + 10) << "the surface band: lit from above " << top << ", from below " << bottom;
}
