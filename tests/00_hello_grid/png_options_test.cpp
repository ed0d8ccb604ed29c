// --colorbar and --crop as a user runs them: the bar is the display shader's colours for the
// range the field was drawn with, and the crop is the asked part of the domain.
#include <filesystem>
#include <gtest/gtest.h>

#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch00_hello_grid");

using sf::test::Png;
int distance(const unsigned char* a, const unsigned char* b) { return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]); }
}  // namespace

TEST(PngOptions, ColorbarShowsTheFieldsColoursFromMinToMax) {
  const fs::path dir = sf::test::scratchDir();
  // resolution 64 at scale 8: a 512 x 512 field. The default scene's corners are 0, the bottom
  // of the colormap; with display_max=0.5 its warm box (0.6, centred at (0.675, 0.325)) is
  // above the top and shows the colormap's last colour.
  const auto r = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --set display_max=0.5 --scale 8 --colorbar --png " +
                            (dir / "bar.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Png p = sf::test::loadPng(dir / "bar.png");
  ASSERT_EQ(p.width, 512);
  ASSERT_GT(p.height, 512) << "the bar adds rows under the field";
  // The bar's row: the first row under the field whose left and right ends differ.
  int row = -1;
  for (int y = 512; y < p.height && row < 0; ++y)
    if (distance(p.at(0, y), p.at(p.width - 1, y)) > 100) row = y;
  ASSERT_GE(row, 0) << "no colour bar under the field";
  // Its left end is the colour of 0 (a corner of the field), its right end the colour of the
  // saturated box. The bar samples the middle of its first and last columns (1/1024 of
  // the range from the ends): within 3 levels summed over the channels.
  EXPECT_LE(distance(p.at(0, row), p.at(0, 0)), 3) << "left end vs the field's 0";
  EXPECT_LE(distance(p.at(p.width - 1, row), p.at(int(0.675 * 512), 512 - int(0.325 * 512))), 3) << "right end vs the saturated box";
}

TEST(PngOptions, CropIsThatPartOfTheDomain) {
  const fs::path dir = sf::test::scratchDir();
  const auto full = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --scale 4 --png " + (dir / "full.png").string());
  const auto part = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --scale 4 --crop 0.25,0.5,0.75,1 --png " +
                               (dir / "part.png").string());
  ASSERT_EQ(full.exitCode, 0) << full.output;
  ASSERT_EQ(part.exitCode, 0) << part.output;
  const Png f = sf::test::loadPng(dir / "full.png"), c = sf::test::loadPng(dir / "part.png");
  ASSERT_EQ(c.width, 128);  // half of 256 pixels across
  ASSERT_EQ(c.height, 128);
  // The top half of the domain is the top rows of the full picture; x from 0.25 is column 64.
  for (int y = 0; y < c.height; y += 7)
    for (int x = 0; x < c.width; x += 7) ASSERT_EQ(distance(c.at(x, y), f.at(64 + x, y)), 0) << "at " << x << ", " << y;
}

TEST(PngOptions, ACropOutsideTheDomainIsBadInputBeforeTheRun) {
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --steps 100000 --crop 0.5,0.5,1.5,1 --png " + (dir / "x.png").string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--crop: the rectangle leaves the domain [0, 1] x [0, 1]"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(PngOptions, WithoutAPngToChangeTheyAreBadInput) {
  const auto r = runCommand(kProgram + " --headless --steps 1 --colorbar");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--colorbar changes the PNGs, and none was asked for"), std::string::npos) << r.output;
}

// The diverging map is for signed values: its white middle is zero, and the range is symmetric
// about it (-display_max to display_max), so that a sign reads as blue or red. It used to run
// from 0 to display_max like the others, which put zero at its blue end.
TEST(PngOptions, TheDivergingMapIsCentredOnZero) {
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --set colormap=diverging --scale 8 --colorbar --png " +
                            (dir / "diverging.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Png p = sf::test::loadPng(dir / "diverging.png");
  // A corner of the default scene is 0: lib/colormap.glsl's diverging(0.5), grey 0.865.
  const unsigned char white[3] = {221, 221, 221}, blue[3] = {59, 76, 192};
  EXPECT_LE(distance(p.at(0, 0), white), 3) << "the field's 0 is not the map's middle";
  // The bar's left end is -display_max: the map's blue end (the bar's first row under the field
  // whose ends differ).
  int row = -1;
  for (int y = 512; y < p.height && row < 0; ++y)
    if (distance(p.at(0, y), p.at(p.width - 1, y)) > 100) row = y;
  ASSERT_GE(row, 0) << "no colour bar under the field";
  EXPECT_LE(distance(p.at(0, row), blue), 6) << "the bar does not start at the map's blue end";
  EXPECT_LE(distance(p.at(p.width / 2, row), white), 6) << "the bar's middle (0) is not white";
}

// display_filter = smooth (00_hello_grid/display.frag) reads the field bilinearly between cell
// centres: at each cell's centre it is the cell's own value, the colour the flat view gives the
// whole cell; between centres it blends, so across the warm box's sharp edge it differs from the
// flat view.
TEST(PngOptions, TheSmoothDisplayIsTheCellsValueAtItsCentreAndBlendsBetween) {
  const fs::path dir = sf::test::scratchDir();
  const std::string run = kProgram + " --headless --steps 0 --set resolution=64 --scale 9 --png ";
  const auto cells = runCommand(run + (dir / "cells.png").string());
  const auto smooth = runCommand(run + (dir / "smooth.png").string() + " --set display_filter=smooth");
  ASSERT_EQ(cells.exitCode, 0) << cells.output;
  ASSERT_EQ(smooth.exitCode, 0) << smooth.output;
  const Png c = sf::test::loadPng(dir / "cells.png"), s = sf::test::loadPng(dir / "smooth.png");
  ASSERT_EQ(c.width, s.width);
  ASSERT_EQ(c.height, s.height);
  int differing = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      // The pixel whose centre is the cell's centre (9 pixels a cell, an odd number: its middle one).
      const int x = 9 * i + 4, y = 9 * j + 4;
      ASSERT_LE(distance(c.at(x, y), s.at(x, y)), 3) << "cell " << i << ", " << j << ": not the cell's value at its centre";
      if (distance(c.at(9 * i, y), s.at(9 * i, y)) > 30) ++differing;  // at the cell's left edge
    }
  EXPECT_GT(differing, 20) << "the smooth view is the flat one: it does not blend between centres";
}
