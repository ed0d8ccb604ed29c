// The real-time pace in the window (app/pace.h), for real: GLFW under Xvfb, chapter 02's gas.
// pace = realtime on a grid small enough for llvmpipe reaches the simulated time asked within a
// stated tolerance of the wall time it took; on one too big for it, the panel's realtime factor
// is below 1 and drawn in red. (Run as `xvfb-run -a test_window_pace`; `ctest -L window` does.)
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "app/session.h"
#include "app/window.h"
#include "density_pressure.h"
#include "gl/gl.h"
#include "window_main.h"

using sf::app::Registry;
using sf::app::Session;
using sf::app::Window;

namespace {

std::unique_ptr<sf::gl::Context> g_window;  // one GLFW window for the whole binary

class PaceTest : public ::testing::Test {
 protected:
  void start(std::vector<std::string> sets) {
    chapter.declareAll(params);  // as run() does
    for (const auto& s : sets) params.assign(s);
    session = std::make_unique<Session>(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, *g_window);
    window = std::make_unique<Window>(*session);
  }
  void TearDown() override {
    window.reset();
    session.reset();
  }
  // The panel's pixels of the red the panel writes warnings in (window.cpp's kRed, 1, 0.35, 0.3),
  // in the frame drawn last before its swap.
  long redPanelPixels() {
    long red = 0;
    window->beforeSwap = [&] {
      int w = 0, h = 0;
      const auto px = Window::readWindowPixels(&w, &h);
      for (int y = 0; y < h; ++y)
        for (int x = int(w - Window::kPanelWidth); x < w; ++x) {
          const unsigned char* p = &px[(size_t(y) * size_t(w) + size_t(x)) * 4];
          red += p[0] > 200 && p[1] > 60 && p[1] < 120 && p[2] > 50 && p[2] < 110;
        }
    };
    EXPECT_TRUE(window->frame());
    window->beforeSwap = nullptr;
    return red;
  }

  sf::app::Chapter chapter = density_pressure::chapter();
  Registry params;
  std::unique_ptr<Session> session;
  std::unique_ptr<Window> window;
};

}  // namespace

// 32^2 cells at k = 1: dt = auto is about 16 ms, a step far cheaper than a frame even on llvmpipe.
// The run reaches 1.5 simulated seconds in 1.5 wall seconds, within a quarter of it (frames on a
// loaded two-core machine stall now and then; a stall longer than a frame drops its debt, which
// only makes the wall time longer, and the test says by how much).
TEST_F(PaceTest, ASmallSceneKeepsLevelWithTheClock) {
  start({"resolution=32", "pace=realtime", "fps=30"});
  const double target = 1.5, tolerance = 0.25 * target;
  window->frame();  // the first frame compiles the shaders: the pace starts after it
  const double t0 = session->time(), wall0 = glfwGetTime();
  while (session->time() - t0 < target && glfwGetTime() - wall0 < 4 * target) window->frame();
  const double wall = glfwGetTime() - wall0, simulated = session->time() - t0;
  EXPECT_GE(simulated, target - 0.02);
  EXPECT_NEAR(wall, simulated, tolerance) << "simulated " << simulated << " s in " << wall << " s of wall time";
  EXPECT_GT(window->paceFactor(), 0.75) << "the panel's factor";
  EXPECT_FALSE(window->realtimeShownRed());
  EXPECT_EQ(redPanelPixels(), 0) << "no red in the panel while it keeps up";
}

// 512^2 cells: dt = auto is about 1 ms, and a step costs llvmpipe many times that.
TEST_F(PaceTest, ASceneTooBigToKeepUpShowsItsFactorInRed) {
  start({"resolution=512", "pace=realtime"});
  window->frame();
  const double wall0 = glfwGetTime();
  while (glfwGetTime() - wall0 < 1.5) window->frame();
  EXPECT_LT(window->paceFactor(), 1.0);
  EXPECT_GT(window->paceFactor(), 0.0);
  EXPECT_TRUE(window->realtimeShownRed());
  EXPECT_GT(redPanelPixels(), 20) << "the factor's line is drawn in red";
}

int main(int argc, char** argv) { return sf::test::runInWindow(argc, argv, "test_window_pace", g_window); }
