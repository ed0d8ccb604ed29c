// Chapter 08's liquid in the window, driven frame by frame with synthetic mouse input on a virtual
// display (`ctest -L window`): the small liquid's 3D view (liquid_small.toml, its draggable stone)
// as a learner meets it. A left-drag pressed on the stone carries the stone with the mouse and
// leaves the camera where it was; a left-drag pressed on empty space turns the camera, even where
// it then runs over the stone, and leaves the stone where it was. The window decides where a
// stroke starts (Window::handleMouse marks its first brush), the solver what the press hit; the
// headless test (tests/08_going_3d/render_pick_test.cpp) feeds the solver brushes directly, this
// one goes through the window's mouse, field rectangle and letterbox.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "app/session.h"
#include "app/window.h"
#include "camera.h"
#include "going_3d.h"
#include "gl/gl.h"
#include "liquid_3d.h"
#include "obstacles_3d_cpu.h"
#include "gl/paths.h"
#include "window_main.h"

using namespace going3d;

namespace {

std::unique_ptr<sf::gl::Context> g_window;  // one GLFW window for the whole binary

class Liquid3DWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    chapter.declareAll(params);
    const sf::app::Scene scene = sf::app::Scene::load(sf::sourceRoot() / "chapters/08_going_3d/scenes/liquid_small.toml");
    sf::app::applyScene(chapter, scene, params, {});
    ASSERT_EQ(params.choice("view"), "3d") << "the liquid opens in its 3D view";
    session = std::make_unique<sf::app::Session>(chapter, params, scene, sf::gl::ShaderLibrary::reference(), 1, *g_window);
    window = std::make_unique<sf::app::Window>(*session);
    window->beforeNewFrame = [this](ImGuiIO& io) {
      io.MousePos = ImVec2(x, y);
      io.MouseDown[0] = left;
    };
    window->setPaused(true);  // the liquid still, so that only the mouse moves the stone
    frame();                  // lays out the field's rectangle
  }
  void TearDown() override {
    window.reset();
    session.reset();
  }
  void frame() {
    window->frame();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  Liquid3D& liquid() { return dynamic_cast<Liquid3D&>(session->sim()); }
  Eigen::Vector3f stone() {
    ObstacleField3d& field = *liquid().obstacleField();
    const Vec3 c = stoneCentre(field.obstacles().ball, field.time());
    return Eigen::Vector3f(c.x, c.y, c.z);
  }
  // The window pixel (y down) that the camera, as it is now, projects the point p to: through
  // the camera's matrices into the picture, then the picture's place in the window's field.
  ImVec2 pixelOf(const Eigen::Vector3f& p) {
    const sf::app::ScreenRect r = window->fieldRect();
    const float aspect = float(session->sim().pictureWidth()) / float(session->sim().pictureHeight());
    const OrbitCamera camera = cameraFrom(params);
    const Eigen::Vector4f clip = camera.projection(aspect) * camera.view() * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    return ImVec2(r.x0 + (clip.x() / clip.w() + 1) / 2 * r.width(), r.y1 - (clip.y() / clip.w() + 1) / 2 * r.height());
  }
  // A press at `from`, then `moves` frames with the button held, the mouse kStep pixels further
  // right each, then the release.
  void drag(ImVec2 from, int moves) {
    x = from.x, y = from.y;
    frame();  // hover
    left = true;
    frame();  // the press: the stroke's first brush
    for (int m = 1; m <= moves; ++m) {
      x = from.x + float(m) * kStep;
      frame();
    }
    left = false;
    frame();
  }
  static constexpr float kStep = 6;  // pixels a frame
  // Whether the ray through the window pixel p meets the stone (the solver's own test of a press).
  bool stoneUnder(ImVec2 p) {
    const sf::app::ScreenRect r = window->fieldRect();
    sf::app::Brush b;
    b.x = (p.x - r.x0) / r.width(), b.y = (r.y1 - p.y) / r.width();
    return stoneUnderBrush(*liquid().obstacleField(), cameraFrom(params), session->sim().pictureWidth(), session->sim().pictureHeight(), b);
  }

  const sf::app::Chapter chapter = going3d::chapter(Fluid::Liquid);  // the session keeps a reference
  sf::app::Registry params;
  std::unique_ptr<sf::app::Session> session;
  std::unique_ptr<sf::app::Window> window;
  float x = -FLT_MAX, y = -FLT_MAX;
  bool left = false;
};

}  // namespace

// After a stroke that turned the camera (pressed in the field's top left corner, far from the
// stone), one pressed on the stone's centre and dragged 8 x 6 pixels to the right: the stone
// follows the mouse (its centre projects near the release point, well right of where it was) and
// the camera has not turned. Each stroke is its own press's: the first does not decide the second.
TEST_F(Liquid3DWindow, ADragPressedOnTheStoneMovesTheStone) {
  const Eigen::Vector3f before = stone();
  const double yawAtStart = params.number("camera_yaw");
  const ImVec2 corner(window->fieldRect().x0 + 10, window->fieldRect().y0 + 10);
  ASSERT_FALSE(stoneUnder(corner));
  drag(corner, 3);
  ASSERT_NE(params.number("camera_yaw"), yawAtStart) << "the first stroke turned the camera";
  ASSERT_EQ(stone(), before);
  const double yaw = params.number("camera_yaw"), pitch = params.number("camera_pitch");
  const ImVec2 press = pixelOf(before);
  ASSERT_TRUE(window->fieldRect().contains(press.x, press.y)) << "the stone is in view";
  ASSERT_TRUE(stoneUnder(press));
  drag(press, 8);
  EXPECT_EQ(params.number("camera_yaw"), yaw) << "a drag from the stone turns no camera";
  EXPECT_EQ(params.number("camera_pitch"), pitch);
  const Eigen::Vector3f after = stone();
  EXPECT_GT((after - before).norm(), 0.01) << "the stone moved";
  EXPECT_EQ(after.y(), before.y()) << "in the horizontal plane";
  const ImVec2 now = pixelOf(after);
  EXPECT_NEAR(now.x, press.x + 8 * kStep, 0.25 * 8 * kStep) << "it followed the mouse to the right";
}

// Pressed on empty space left of the stone and dragged to the right across it (its centre on the
// drag's path): the camera turns and the stone stays put.
TEST_F(Liquid3DWindow, ADragPressedOnEmptySpaceTurnsTheCameraEvenOverTheStone) {
  const Eigen::Vector3f before = stone();
  const double yaw = params.number("camera_yaw");
  const ImVec2 centre = pixelOf(before);
  // The first pixel left of the centre, a step at a time, whose ray misses the stone, and a step more.
  ImVec2 press = centre;
  int across = 0;
  while (stoneUnder(press) && across < 100) press.x -= kStep, ++across;
  ASSERT_LT(across, 100) << "the stone fills the view";
  press.x -= kStep, ++across;
  ASSERT_TRUE(window->fieldRect().contains(press.x, press.y));
  drag(press, across + 4);
  EXPECT_NE(params.number("camera_yaw"), yaw) << "the drag turned the camera";
  EXPECT_EQ(stone(), before) << "and moved no stone, though it passed over it";
}

int main(int argc, char** argv) { return sf::test::runInWindow(argc, argv, "test_window_going_3d", g_window); }
