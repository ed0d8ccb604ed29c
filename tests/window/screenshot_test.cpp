// `--screenshot FILE` as a user runs it: the chapter program opens its window on the virtual
// display this binary runs under (xvfb-run, see CMakeLists.txt), takes --steps N, writes the
// whole window and exits 0. The PNG must be the window's size, and show both the field and the
// ImGui panel; a screenshot asked of a headless run, or of a place that cannot be written, is
// bad input (exit 2) and leaves no file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "app/window.h"
#include "gl/paths.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::app::Window;
using sf::test::runCommand;

namespace {

// The mean colour and the number of distinct colours of the rectangle [x0, x1) x [y0, y1) of a
// picture (pixels from the top-left, like window coordinates).
void region(const sf::test::Png& image, int x0, int y0, int x1, int y1, double mean[3], size_t* distinct) {
  std::set<unsigned> colours;
  double sum[3] = {0, 0, 0};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      colours.insert(unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]);
    }
  const double n = double(x1 - x0) * (y1 - y0);
  for (int c = 0; c < 3; ++c) mean[c] = sum[c] / n;
  *distinct = colours.size();
}

// A chapter program and what it runs: its own default, or a scene whose liquid lies in the
// middle of the box (chapter 05's default dam break leans on the left wall, out of the region
// the test looks at).
struct ChapterRun {
  const char* program;
  const char* scene;  // relative to the course folder; "" for the chapter's default
};
class Screenshot : public ::testing::TestWithParam<ChapterRun> {};

}  // namespace

TEST_P(Screenshot, WritesTheWholeWindowWithFieldAndPanel) {
  const fs::path dir = sf::test::scratchDir();
  const fs::path png = dir / "out.png";
  const std::string scene = *GetParam().scene ? " --scene " + (sf::sourceRoot() / GetParam().scene).string() : "";
  const auto r =
      runCommand(sf::test::program(GetParam().program) + scene + " --set resolution=64 --steps 5 --screenshot " + png.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("5 steps, wrote " + png.string()), std::string::npos) << r.output;

  const sf::test::Png image = sf::test::loadPng(png);
  ASSERT_FALSE(image.rgba.empty()) << "could not decode " << png << ": " << image.failure;
  EXPECT_EQ(image.width, Window::kWidth);
  EXPECT_EQ(image.height, Window::kHeight);

  // The field is letterboxed, square, in the space left of the panel: its middle half lies
  // inside it whatever the grid. The panel is the right kPanelWidth pixels; its edges are left
  // out (a border line).
  const int fieldSide = std::min(Window::kWidth - int(Window::kPanelWidth), Window::kHeight);
  const int fx = (Window::kWidth - int(Window::kPanelWidth)) / 2, fy = Window::kHeight / 2;
  double fieldMean[3], panelMean[3];
  size_t fieldColours = 0, panelColours = 0;
  region(image, fx - fieldSide / 4, fy - fieldSide / 4, fx + fieldSide / 4, fy + fieldSide / 4, fieldMean, &fieldColours);
  region(image, Window::kWidth - int(Window::kPanelWidth) + 8, 8, Window::kWidth - 8, Window::kHeight - 8, panelMean,
               &panelColours);
  // The panel is text on ImGui's dark grey: many pixels of a few colours, with antialiased
  // letters adding more; a panel that was not drawn would be the one clear colour.
  EXPECT_GT(panelColours, 10u) << "the panel region looks empty";
  // The two regions are different pictures: the colormapped field (chapter 00's and 01's
  // default scenes fill the middle with mid-range viridis: green, blue, yellow; chapter 05's drop
  // is particles coloured by speed on a dark ground; chapter 06's waves are its look, the water's
  // surface reflecting the sky, the sand seen through it; chapter 07's carved capsule is grey and outlined in the middle of the smoke) against the
  // near-black panel. 20 of 255 per channel on average is far above what antialiasing moves.
  const double difference = std::abs(fieldMean[0] - panelMean[0]) + std::abs(fieldMean[1] - panelMean[1]) +
                            std::abs(fieldMean[2] - panelMean[2]);
  EXPECT_GT(difference, 20.0) << "field mean (" << fieldMean[0] << ", " << fieldMean[1] << ", " << fieldMean[2]
                              << ") vs panel mean (" << panelMean[0] << ", " << panelMean[1] << ", " << panelMean[2] << ")";
  EXPECT_GT(fieldColours, 1u) << "the field region is one flat colour: was the field drawn?";
}

INSTANTIATE_TEST_SUITE_P(EveryChapter, Screenshot,
                         ::testing::Values(ChapterRun{"ch00_hello_grid", ""}, ChapterRun{"ch01_advection", ""},
                                           ChapterRun{"ch02_density_pressure", ""}, ChapterRun{"ch04_splatting", ""},
                                           ChapterRun{"ch05_pic_flip_liquid",
                                                      "chapters/05_pic_flip_liquid/scenes/drop.toml"},
                                           ChapterRun{"ch06_shallow_water", ""}, ChapterRun{"ch07_obstacles", "chapters/07_obstacles/scenes/carved.toml"}));

TEST(ScreenshotInput, HeadlessIsBadInputAndWritesNothing) {
  const fs::path png = fs::path(sf::test::scratchDir()) / "out.png";
  const auto r = runCommand(sf::test::program("ch00_hello_grid") + " --headless --steps 1 --screenshot " + png.string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--screenshot writes the window"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--png"), std::string::npos) << "it should point to --png: " << r.output;
  EXPECT_FALSE(fs::exists(png));
}

TEST(ScreenshotInput, AFolderIsBadInputBeforeTheWindowOpens) {
  const std::string dir = sf::test::scratchDir();
  const auto r = runCommand(sf::test::program("ch00_hello_grid") + " --steps 1 --screenshot " + dir);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--screenshot " + dir + ": is a folder"), std::string::npos) << r.output;
}

TEST(ScreenshotInput, WithoutStepsItIsTheStart) {
  const fs::path png = fs::path(sf::test::scratchDir()) / "start.png";
  const auto r = runCommand(sf::test::program("ch00_hello_grid") + " --set resolution=64 --screenshot " + png.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("0 steps, wrote " + png.string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(png));
}
