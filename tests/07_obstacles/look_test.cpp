// Chapter 07's obstacles as the pictures draw them (outline.frag, over either fluid): each
// obstacle shaded by its normal, the signed distance's gradient (the side facing the light,
// from the upper left, brighter than the side away from it), in the smoke's picture and the
// liquid's look; and the liquid's contact line: the outline light where the liquid touches the
// obstacle, dark where it meets air. Read from the program's PNGs, against the circle's centre
// and radius as the scene gives them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch07_obstacles");
// The circle every scene below has: centre (0.5, 0.5), radius 0.15, still.
constexpr double kCx = 0.5, kCy = 0.5, kR = 0.15;

sf::test::Png picture(const std::string& scene, const std::string& name, int steps, const std::string& sets = "") {
  const fs::path png = fs::path(scene).parent_path() / (name + ".png");  // beside the scene (a new scratchDir would remove it)
  const auto r = runCommand(kProgram + " --headless --scene " + scene + " --steps " + std::to_string(steps) + sets + " --png " +
                            png.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return sf::test::loadPng(png);
}

const unsigned char* pixelAt(const sf::test::Png& png, double x, double y) {
  return png.at(int(x * png.width), int((1 - y) * png.height));
}

double luminance(const unsigned char* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

// The circle's fill at 0.8 of its radius toward the upper left against the lower right.
void expectLitFromTheUpperLeft(const sf::test::Png& png) {
  ASSERT_FALSE(png.rgba.empty()) << png.failure;
  const double d = 0.8 * kR / std::sqrt(2.0);
  const double lit = luminance(pixelAt(png, kCx - d, kCy + d)), away = luminance(pixelAt(png, kCx + d, kCy - d));
  EXPECT_GT(lit, away + 15) << "the side facing the light " << lit << ", the side away from it " << away;
  const double centre = luminance(pixelAt(png, kCx, kCy));
  EXPECT_GT(lit, centre) << "the rim facing the light is brighter than the flat middle";
  EXPECT_GT(centre, away) << "the flat middle is brighter than the rim facing away";
}

const char* const kCircle = "[[obstacle]]\nkind = \"circle\"\nx = 0.5\ny = 0.5\nradius = 0.15\n";
}  // namespace

TEST(ObstacleLook, ShadedByItsNormalInTheSmoke) {
  const std::string scene = sf::test::scratchFile("smoke.toml", std::string("[params]\nresolution = 32\nsmoke_resolution = 32\n\n") + kCircle);
  expectLitFromTheUpperLeft(picture(scene, "smoke", 2));
}

// A pool 0.5 deep round the circle: its lower half in the liquid, its upper half in air. The
// outline below the surface (the circle's bottom and its sides low down) is the contact line,
// light; above it (the circle's top) dark. Looked at over a few pixels of the line at each place.
TEST(ObstacleLook, ShadedInTheLiquidWithItsContactLine) {
  const std::string scene = sf::test::scratchFile(
      "liquid.toml", std::string("fluid = \"liquid\"\n[params]\nresolution = 32\nparticles_per_cell = 4\nradius = 3\n\n"
                                 "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.25\nwidth = 1.0\nheight = 0.5\n\n") + kCircle);
  const sf::test::Png png = picture(scene, "liquid", 2, " --set look_foam=0");
  expectLitFromTheUpperLeft(png);
  // The brightest pixel across the outline (within two pixels of the radius) below and above.
  const auto brightestOnTheLine = [&](double angle) {
    double best = 0;
    for (int k = -3; k <= 3; ++k) {
      const double r = kR + k / double(png.width);
      best = std::max(best, luminance(pixelAt(png, kCx + r * std::cos(angle), kCy + r * std::sin(angle))));
    }
    return best;
  };
  const double wet = brightestOnTheLine(-M_PI / 2), dry = brightestOnTheLine(M_PI / 2);
  EXPECT_GT(wet, 180) << "the contact line under the liquid is drawn light";
  EXPECT_GT(wet, dry + 60) << "wet " << wet << ", dry " << dry;
}
