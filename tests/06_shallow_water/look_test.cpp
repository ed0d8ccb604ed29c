// Chapter 06's look (display = look, the window's default picture): the water's depth smoothed for
// display only, the mesh displaced by it, Fresnel's blend of the sky and the ground seen through
// the water by its depth. What is checked:
//   - the smoothing changes no simulated value: the same steps, drawn with the look or with a
//     diagnostic view, give the same height, velocity and particles, bit for bit;
//   - the smoothing is its CPU twin's (displaySmoothing), and still water of uniform depth stays
//     uniform up to the walls (an independent answer: a Gaussian of a constant is the constant);
//   - the picture, by support/picture_checks.h: not blank, not blown out, unlike the height's
//     colormap; still water looked at from above is one shade; a deeper pool is darker (more of
//     the light absorbed on the way to the ground and back); the same pool is brighter seen at a
//     grazing angle (Fresnel: more of the sky reflected) than from above;
//   - the look's passes are the picture's (picturePasses), apart from the step's;
//   - the look is the default (--list-params).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "gl/canvas.h"
#include "shallow_water.h"
#include "shallow_water_cpu.h"
#include "support/gl_environment.h"
#include "support/picture_checks.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace shallow_water;

namespace {

struct Fixture : sf::test::SceneFixture<ShallowWater, chapter> {
  explicit Fixture(std::vector<std::string> sets = {}, const std::string& sceneFile = "")
      : SceneFixture("chapters/06_shallow_water/scenes/", sets, sceneFile) {}
};

// The picture the solver draws now, into a canvas size x size, as a Png (rows top-down).
sf::test::Png render(ShallowWater& sim, int size) {
  sf::gl::Canvas canvas(size, size);
  canvas.bind();
  sim.draw();
  const std::vector<std::uint8_t> bottomUp = canvas.read();
  sf::test::Png png;
  png.width = png.height = size;
  png.rgba.resize(bottomUp.size());
  const size_t row = size_t(size) * 4;
  for (int y = 0; y < size; ++y) std::copy_n(&bottomUp[size_t(size - 1 - y) * row], row, &png.rgba[size_t(y) * row]);
  return png;
}

// The middle of the picture, a quarter of its side across: the water in every camera the tests use.
sf::test::PixelRect middle(int size) { return {3 * size / 8, 3 * size / 8, 5 * size / 8, 5 * size / 8}; }

// A pool of still water `level` deep on flat ground over the whole box, as a scene file.
std::string pool(const std::string& name, double level) {
  const std::string file = sf::test::scratchDir() + "/" + name + ".toml";
  std::ofstream(file) << "[ground]\nkind = \"flat\"\nheight = 0\n\n[water]\nlevel = " << level << "\n";
  return file;
}

// The eulerian variant holds a pool's depth exactly (no splat noise), at rest.
std::vector<std::string> stillPool(const std::string& pitch) {
  return {"solver=eulerian", "resolution=32", "wall_correction=false", "force=false", "camera_yaw=0", "camera_pitch=" + pitch};
}

}  // namespace

// The same 12 steps of the waves, drawn after every step with the look in one run and with the
// height's colormap in the other: the solver's every field, and the particles, the same bit for
// bit; and the step's passes the same list (the look's are the picture's).
TEST(Look, TheSmoothingChangesNoSimulatedValue) {
  Fixture withLook({"display=look"}, "waves_small.toml"), withHeight({"display=height"}, "waves_small.toml");
  auto a = withLook.make(), b = withHeight.make();
  for (int s = 0; s < 12; ++s) {
    a->step();
    b->step();
    render(*a, 64);
    render(*b, 64);
  }
  ASSERT_FALSE(a->readLookDepth().size() == 0) << "the look was drawn";
  EXPECT_EQ(a->passes().names(), b->passes().names());
  const auto fa = a->fields(), fb = b->fields();
  ASSERT_EQ(fa.size(), fb.size());
  for (size_t k = 0; k < fa.size(); ++k) {
    ASSERT_EQ(fa[k].name, fb[k].name);
    ASSERT_EQ(fa[k].data.size(), fb[k].data.size()) << fa[k].name;
    EXPECT_EQ(std::memcmp(fa[k].data.data(), fb[k].data.data(), fa[k].data.size() * sizeof(float)), 0)
        << fa[k].name << ": not the same bit for bit";
  }
}

// The GPU's smoothing against its twin, on the waves' rough splatted depth after 5 steps.
TEST(Look, TheSmoothingIsItsTwins) {
  for (int radius : {0, 2, 4}) {
    Fixture f({"look_smoothing=" + std::to_string(radius)}, "waves_small.toml");
    auto sim = f.make();
    for (int s = 0; s < 5; ++s) sim->step();
    render(*sim, 64);
    const Grid h = sim->readHeight(), smoothed = sim->readLookDepth();
    const Grid twin = displaySmoothing(h, radius);
    ASSERT_EQ(smoothed.rows(), twin.rows());
    // float sums of at most 2 x 65 terms in the same order: rounding, far below the depth's scale (0.1).
    EXPECT_LT((smoothed - twin).abs().maxCoeff(), 1e-6f) << "radius " << radius;
    if (radius > 0) {  // and it smooths: the cell-to-cell roughness of the depth falls
      auto roughness = [](const Grid& g) {
        return (g.rightCols(g.cols() - 1) - g.leftCols(g.cols() - 1)).abs().mean();
      };
      EXPECT_LT(roughness(smoothed), 0.5f * roughness(h)) << "radius " << radius;
    }
  }
}

// Still water of uniform depth smoothed is the same uniform depth, up to the walls (the edge
// cell repeated: a Gaussian of a constant is the constant), and looked at from above it is one
// shade: the same normal, depth and ground under every pixel, the view's angle turning by less
// than the camera's half field of view (20 degrees), where Fresnel's F stays within 0.001 of F0.
TEST(Look, StillWaterIsFlatAndOneShade) {
  Fixture f(stillPool("89"), pool("flat", 0.1));
  auto sim = f.make();
  const sf::test::Png png = render(*sim, 256);
  const Grid smoothed = sim->readLookDepth();
  EXPECT_LT(smoothed.maxCoeff() - smoothed.minCoeff(), 1e-6f) << "a flat pool smoothed is flat";
  EXPECT_NEAR(smoothed.mean(), 0.1f, 1e-6f);
  const sf::test::PictureSummary s = sf::test::summarise(png, middle(256));
  // 1 of 255: what the refracted path's few per cent of change across the view moves.
  EXPECT_LT(s.luminanceSpread, 1.0) << "mean " << s.meanLuminance;
}

// Seen from above, a pool 0.15 deep hides its sandy floor more than one 0.03 deep: Beer-Lambert's
// transmittance exp(-sigma d) for green falls from 0.79 to 0.30 at the default sigma, 8, and the
// deep water's own colour is dark.
TEST(Look, ADeeperPoolIsDarker) {
  double shallow = 0, deep = 0;
  for (const auto& [level, out] : {std::pair{0.03, &shallow}, std::pair{0.15, &deep}}) {
    Fixture f(stillPool("89"), pool("pool" + std::to_string(level), level));
    auto sim = f.make();
    *out = sf::test::summarise(render(*sim, 256), middle(256)).meanLuminance;
  }
  EXPECT_GT(shallow, deep + 30) << "shallow " << shallow << ", deep " << deep;
}

// The same pool, 0.1 deep, seen from above (pitch 89: F = F0 = 0.02, the water's own dark colour
// and the floor through it) and at a grazing angle (pitch 8, about 82 degrees from the normal at
// the middle: F = 0.02 + 0.98 (1 - cos 82)^5, about 0.47, the bright horizon's reflection): the
// grazing view is brighter.
TEST(Look, FresnelReflectsMoreAtGrazingAngles) {
  double above = 0, grazing = 0;
  for (const auto& [pitch, out] : {std::pair{"89", &above}, std::pair{"8", &grazing}}) {
    Fixture f(stillPool(pitch), pool("fresnel", 0.1));
    auto sim = f.make();
    *out = sf::test::summarise(render(*sim, 256), middle(256)).meanLuminance;
  }
  EXPECT_GT(grazing, above + 30) << "grazing " << grazing << ", from above " << above;
}

// The waves' look after 10 steps: a picture (not blank), hardly any of it blown to white (the
// sun's glint is a few pixels) or crushed to black, and unlike the height's colormap of the same state.
TEST(Look, IsAPictureUnlikeTheHeightsColormap) {
  Fixture f({}, "waves_small.toml");
  auto sim = f.make();
  for (int s = 0; s < 10; ++s) sim->step();
  const sf::test::Png look = render(*sim, 256);
  f.params.assign("display=height");
  const sf::test::Png height = render(*sim, 256);
  const sf::test::PictureSummary s = sf::test::summarise(look);
  EXPECT_FALSE(sf::test::looksBlank(s)) << "spread " << s.luminanceSpread << ", " << s.distinctColours << " colours";
  EXPECT_LE(s.blownShare, 0.01);
  EXPECT_LE(s.crushedShare, 0.01);
  EXPECT_GT(sf::test::meanDifference(look, height), 8.0);
}

// The look's passes are the picture's: listed by picturePasses while display = look (once it has
// drawn), timed there, and none of them in the step's list; the diagnostic views have none.
TEST(Look, ItsPassesAreThePictures) {
  Fixture f({}, "waves_small.toml");
  auto sim = f.make();
  EXPECT_EQ(sim->picturePasses(), nullptr) << "nothing drawn yet";
  sim->step();
  render(*sim, 64);
  sf::gl::PassList* picture = sim->picturePasses();
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->names(), (std::vector<std::string>{"look: smooth along x", "look: smooth along y", "look: surface"}));
  for (const std::string& name : sim->passes().names()) EXPECT_EQ(name.rfind("look", 0), std::string::npos) << name;
  f.params.assign("display=height");
  EXPECT_EQ(sim->picturePasses(), nullptr);
}

TEST(Look, IsTheDefaultDisplay) {
  const auto r = sf::test::runCommand(sf::test::program("ch06_shallow_water") + " --list-params");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("display (choice) = look  default look  range look|split|mesh|height|speed|particles"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("look_smoothing (int)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("height_scale (float) = 1  default 1  range [0, 20]"), std::string::npos) << r.output;
}
