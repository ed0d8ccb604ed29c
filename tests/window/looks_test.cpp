// Each chapter's look as a learner first sees it: the program's window (no `show` or `display`
// named, so the window's default picture) written by --screenshot, against a screenshot of the
// same run with a diagnostic view named. The look must not be blank, must not be blown to white
// or crushed to black over more than the row's stated share of the field, and must differ from
// the diagnostic view. Rows name the program, the scene, the diagnostic view's --set line and the
// blown-out share the look may reach (a fire's core is white on purpose; a sky is not).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/window.h"
#include "gl/paths.h"
#include "support/picture_checks.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::app::Window;

namespace {

struct LookRun {
  const char* name;         // the test's name: chapter and look
  const char* program;
  const char* scene;        // relative to the course folder; "" for the chapter's default
  const char* diagnostic;   // the --set line of a diagnostic view of the same state
  const char* settings;     // more --set lines for both runs (a small grid, say); "" for none
  int steps;
  double maxBlownShare;     // of the field's pixels, every channel >= 250
  double maxCrushedShare;   // of the field's pixels, every channel <= 5
};
void PrintTo(const LookRun& r, std::ostream* os) { *os << r.name; }

class Look : public ::testing::TestWithParam<LookRun> {};

// The field's square, left of the panel (the screenshot test's layout), less a border.
sf::test::PixelRect fieldRegion() {
  const int side = std::min(Window::kWidth - int(Window::kPanelWidth), Window::kHeight);
  const int cx = (Window::kWidth - int(Window::kPanelWidth)) / 2, cy = Window::kHeight / 2;
  return {cx - side / 2 + 4, cy - side / 2 + 4, cx + side / 2 - 4, cy + side / 2 - 4};
}

sf::test::Png screenshot(const LookRun& run, const std::string& extra, const fs::path& png) {
  const std::string scene = *run.scene ? " --scene " + (sf::sourceRoot() / run.scene).string() : "";
  const std::string settings = *run.settings ? std::string(" --set ") + run.settings : "";
  const auto r = sf::test::runCommand(sf::test::program(run.program) + scene + settings + extra + " --steps " +
                                      std::to_string(run.steps) + " --screenshot " + png.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return sf::test::loadPng(png);
}

}  // namespace

TEST_P(Look, IsAPictureOfItsOwnAndTheWindowsDefault) {
  const LookRun& run = GetParam();
  const fs::path dir = sf::test::scratchDir();
  const sf::test::Png look = screenshot(run, "", dir / "look.png");
  const sf::test::Png diagnostic = screenshot(run, std::string(" --set ") + run.diagnostic, dir / "diagnostic.png");
  ASSERT_FALSE(look.rgba.empty()) << look.failure;
  ASSERT_FALSE(diagnostic.rgba.empty()) << diagnostic.failure;

  const sf::test::PixelRect field = fieldRegion();
  const sf::test::PictureSummary s = sf::test::summarise(look, field);
  const double difference = sf::test::meanDifference(look, diagnostic, field);
  std::printf("%s: blown %.4f (at most %.4f), crushed %.4f (at most %.4f), luminance spread %.1f, %d colours, %.1f from the diagnostic\n",
              run.name, s.blownShare, run.maxBlownShare, s.crushedShare, run.maxCrushedShare, s.luminanceSpread,
              int(s.distinctColours), difference);
  EXPECT_FALSE(sf::test::looksBlank(s)) << "luminance spread " << s.luminanceSpread << ", " << s.distinctColours << " colours";
  EXPECT_LE(s.blownShare, run.maxBlownShare) << "share of the field blown to white";
  EXPECT_LE(s.crushedShare, run.maxCrushedShare) << "share of the field crushed to black";
  // 8 of 255 per channel on average: far above what the panel's text or antialiasing moves, far
  // below what a different colouring of the same state changes.
  EXPECT_GT(difference, 8.0)
      << "the look is (nearly) the diagnostic view " << run.diagnostic;
}

INSTANTIATE_TEST_SUITE_P(
    EveryLook, Look,
    ::testing::Values(
        LookRun{"ch03_fire", "ch03_one_pass_smoke", "chapters/03_one_pass_smoke/scenes/fire.toml", "show=temperature",
                "resolution=64", 40, 0.10, 0.05},
        LookRun{"ch03_smoke", "ch03_one_pass_smoke", "", "show=smoke", "", 150, 0.01, 0.05},
        LookRun{"ch07_smoke", "ch07_obstacles", "", "show=smoke", "", 150, 0.01, 0.05},
        // The liquid's look (foam and spray stop short of white, the slate above black): 1 % each.
        LookRun{"ch05_liquid", "ch05_pic_flip_liquid", "chapters/05_pic_flip_liquid/scenes/drop_small.toml", "display=particles", "", 20, 0.01, 0.01},
        LookRun{"ch07_liquid", "ch07_obstacles", "chapters/07_obstacles/scenes/liquid_over_terrain_small.toml", "display=particles", "", 20, 0.01, 0.01},
        LookRun{"ch06_water", "ch06_shallow_water", "", "display=height", "", 20, 0.02, 0.02}),
    [](const ::testing::TestParamInfo<LookRun>& info) { return std::string(info.param.name); });
