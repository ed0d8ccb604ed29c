// Chapter 09's program as a learner meets it: --describe names the solver that runs (the
// WCSPH's passes and storage buffers at solver = wcsph, none of chapter 05's passes, fields or
// effects; chapter 05's at solver = flip, none of the WCSPH's), and each `display` choice of the
// SPH draws a picture of its own, not blank, so that FLIP's and WCSPH's pictures of one scene compare.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "gl/paths.h"
#include "support/picture_checks.h"
#include "support/png.h"
#include "support/run_command.h"

namespace {

std::string smallDamBreak() {
  return " --headless --scene " + (sf::sourceRoot() / "chapters/09_measuring/scenes/dam_break_small.toml").string();
}

std::string describe(const std::string& solver) {
  const sf::test::CommandResult r =
      sf::test::runCommand(sf::test::program("ch09_measuring") + smallDamBreak() +
                           " --set solver=" + solver + " --describe 2>&1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return r.output;
}

bool names(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }
// A line "  N. NAME" of the pass list (followed by its reads, its effect or the line's end).
bool listsPass(const std::string& text, const std::string& name) {
  for (const char* after : {"\n", "  "})
    if (names(text, ". " + name + after)) return true;
  return false;
}

}  // namespace

TEST(Describe, WcsphListsItsOwnPassesAndBuffersNotFlips) {
  const std::string d = describe("wcsph");
  for (const char* pass : {"2. count", "3. scan", "4. scatter", "5. density", "6. forces", "7. integrate"})
    EXPECT_TRUE(names(d, pass)) << "the WCSPH's pass " << pass << ":\n" << d;
  // Its buffers, each with its bytes: 4095 particles, x and v on both sides, and 4 bytes a particle for the density.
  EXPECT_TRUE(names(d, "storage buffers the solver allocated")) << d;
  EXPECT_TRUE(names(d, "particles (x, v; both sides)         32760      131040")) << d;
  EXPECT_TRUE(names(d, "density (a particle)                  4095       16380")) << d;
  EXPECT_TRUE(names(d, "total: 8 buffers")) << d;
  for (const char* flip : {"splat gather", "normalise", "walls", "blend", "move"})
    EXPECT_FALSE(listsPass(d, flip)) << "solver = wcsph lists chapter 05's pass " << flip << ":\n" << d;
  for (const char* flip : {"wall_density", "wall density", "emitter", "projection", "splat"})
    EXPECT_FALSE(names(d, flip)) << "solver = wcsph names chapter 05's " << flip << ":\n" << d;
  EXPECT_TRUE(names(d, "effects: none")) << d;
}

TEST(Describe, FlipListsChapter05sNotTheWcsphs) {
  const std::string d = describe("flip");
  for (const char* pass : {"splat gather", "normalise", "blend", "move", "wall density", "effects running: wall_density"})
    EXPECT_TRUE(names(d, pass)) << "chapter 05's " << pass << ":\n" << d;
  for (const char* sph : {"count", "scan", "scatter", "density", "integrate"})
    EXPECT_FALSE(listsPass(d, sph)) << "solver = flip lists the WCSPH's pass " << sph << ":\n" << d;
  for (const char* buffer : {"storage buffers", "cell of (a particle)", "sorted (a particle)"})
    EXPECT_FALSE(names(d, buffer)) << "solver = flip names the WCSPH's " << buffer << ":\n" << d;
}

// The four displays of the SPH after the column has begun to fall: each draws something (not
// blank) and no two draw the same picture.
TEST(Display, EachChoiceOfTheSphDrawsItsOwnPicture) {
  const std::string dir = sf::test::scratchDir();
  std::map<std::string, sf::test::Png> pictures;
  for (const char* display : {"particles", "density", "speed", "surface"}) {
    const std::string png = dir + "/wcsph_" + display + ".png";
    const sf::test::CommandResult r =
        sf::test::runCommand(sf::test::program("ch09_measuring") + smallDamBreak() +
                             " --set solver=wcsph --set display=" + display + " --steps 200 --png " + png + " 2>&1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    pictures[display] = sf::test::loadPng(png);
    ASSERT_TRUE(pictures[display].failure.empty()) << pictures[display].failure;
    const sf::test::PictureSummary s = sf::test::summarise(pictures[display]);
    EXPECT_FALSE(sf::test::looksBlank(s)) << "display = " << display << " is blank: luminance spread " << s.luminanceSpread
                                          << ", " << s.distinctColours << " colours";
  }
  for (auto a = pictures.begin(); a != pictures.end(); ++a)
    for (auto b = std::next(a); b != pictures.end(); ++b)
      EXPECT_GT(sf::test::meanDifference(a->second, b->second), 1.0)
          << "display = " << a->first << " and display = " << b->first << " draw the same picture";
}

// display = density colours each particle by its density error, not by its speed: after one step
// from rest every particle's speed is about g dt, so display = particles draws them all in one
// colour (the control: the picture is of a column at rest), while the summation density is short
// of rho0 at the free surface and the walls, where a particle lacks neighbours, so display =
// density draws the edges' particles apart from the interior's, in several colours.
TEST(Display, TheSphsDensityIsColouredByTheDensityErrorNotTheSpeed) {
  const std::string dir = sf::test::scratchDir();
  std::map<std::string, size_t> colours;
  for (const char* display : {"particles", "density"}) {
    const std::string png = dir + "/wcsph_rest_" + display + ".png";
    const sf::test::CommandResult r =
        sf::test::runCommand(sf::test::program("ch09_measuring") + smallDamBreak() +
                             " --set solver=wcsph --set display=" + display + " --steps 1 --png " + png + " 2>&1");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const sf::test::Png picture = sf::test::loadPng(png);
    ASSERT_TRUE(picture.failure.empty()) << picture.failure;
    colours[display] = sf::test::summarise(picture).distinctColours;
  }
  EXPECT_EQ(colours["particles"], 2u) << "the background and one colour for particles all at rest";
  EXPECT_GE(colours["density"], 4u) << "the background, the interior and the under-dense edges in more than one shade";
}
