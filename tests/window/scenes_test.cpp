// Chapter 10's program in the window, driven frame by frame with synthetic ImGui input on a
// virtual display (`ctest -L window`): the panel's memory line shows the solver's fields and
// their total and drops when an effect's checkbox is unticked; the scene file rewritten on disk
// while the window runs is read again (a changed parameter takes effect), and a broken rewrite
// keeps the last good scene running with the error shown in the panel.
//
// The memory line is read through Window::memoryShown(), the text the last frame's panel drew.
#include <gtest/gtest.h>
#include <imgui.h>

#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "app/files.h"
#include "app/session.h"
#include "app/text.h"
#include "app/window.h"
#include "gl/gl.h"
#include "scenes.h"
#include "support/live_scene.h"
#include "window_main.h"

namespace fs = std::filesystem;

namespace {

std::unique_ptr<sf::gl::Context> g_window;  // one GLFW window for the whole binary


class ScenesWindow : public ::testing::Test {
 protected:
  void start(const fs::path& file) {
    configured = std::make_unique<scenes::Configured>(scenes::configure(file));
    session = std::make_unique<sf::app::Session>(configured->chapter, configured->params, configured->scene,
                                                 sf::gl::ShaderLibrary::reference(), 1, *g_window);
    window = std::make_unique<sf::app::Window>(*session);
    window->beforeNewFrame = [this](ImGuiIO& io) {
      io.MousePos = ImVec2(x, y);
      io.MouseDown[0] = left;
      io.MouseWheel = wheel;
    };
  }
  void TearDown() override {
    window.reset();
    session.reset();
    configured.reset();
  }
  void frame() {
    window->frame();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  void frames(int n) {
    for (int k = 0; k < n; ++k) frame();
  }
  // A press and a release at (px, py), after a frame of hovering there.
  void click(float px, float py) {
    x = px, y = py;
    frame();
    left = true;
    frame();
    left = false;
    frame();
  }
  // The memory line the panel should show for the solver's fields now (window.cpp's format).
  std::string expectedMemory() const {
    size_t bytes = 0, count = 0;
    for (const auto& f : session->solverFields()) bytes += f.bytes, ++count;
    return sf::app::format("memory: %zu fields, %.2f MiB", count, double(bytes) / (1024.0 * 1024.0));
  }
  size_t totalBytes() const {
    size_t bytes = 0;
    for (const auto& f : session->solverFields()) bytes += f.bytes;
    return bytes;
  }
  static fs::path scratchScene() {
    const fs::path dir = fs::temp_directory_path() / ("sf_scenes_window_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "live.toml";
    sf::app::writeFileAtomically(file, sf::test::kLiveSmokeScene);
    return file;
  }

  std::unique_ptr<scenes::Configured> configured;
  std::unique_ptr<sf::app::Session> session;
  std::unique_ptr<sf::app::Window> window;
  float x = -FLT_MAX, y = -FLT_MAX;
  bool left = false;
  float wheel = 0;  // the mouse wheel's turn during the next frame (ImGui: + scrolls up)
  // Turns the mouse wheel over the panel until the widget of `name` lies on the screen (the
  // chapter's many parameters make the panel taller than the window).
  void scrollTo(const std::string& name) {
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(g_window->glfwWindow(), &fw, &fh);
    for (int k = 0; k < 100; ++k) {
      const sf::app::ScreenRect r = window->widgetRects().at(name);
      if (r.y0 > 20 && r.y1 < float(fh) - 20) return;
      x = r.x0, y = 0.5f * float(fh), wheel = r.y0 <= 20 ? 1.0f : -1.0f;
      frame();
      wheel = 0;
    }
    ADD_FAILURE() << "the widget " << name << " stays off the screen";
  }
};

}  // namespace

// The gallery's small smoke: the memory line names the fields and their total; unticking
// vorticity in the panel rebuilds without its curl (the small scene's 64^2 R32F),
// and the line drops by that field.
TEST_F(ScenesWindow, TheMemoryLineDropsWhenAnEffectIsUnticked) {
  start(scenes::galleryScene("smoke_dye", true));
  window->setPaused(true);
  frames(2);
  const size_t with = totalBytes();
  ASSERT_GT(with, 0u);
  EXPECT_EQ(window->memoryShown().rfind(expectedMemory(), 0), 0u) << "shown: " << window->memoryShown();
  const std::string before = window->memoryShown();

  ASSERT_EQ(window->widgetRects().count("vorticity"), 1u) << "the effect's checkbox";
  scrollTo("vorticity");
  const sf::app::ScreenRect box = window->widgetRects().at("vorticity");
  click(box.centerX(), box.centerY());
  frames(2);
  EXPECT_FALSE(session->params().b("vorticity"));
  EXPECT_EQ(with - totalBytes(), size_t(64 * 64 * 4)) << "the curl, 64^2 R32F, and nothing else";
  EXPECT_EQ(window->memoryShown().rfind(expectedMemory(), 0), 0u) << "shown: " << window->memoryShown();
  EXPECT_NE(window->memoryShown(), before) << "the line changed with the fields";
}

// The scene file rewritten while the window runs: a changed parameter takes effect (a new
// solver at the new resolution and viscosity); a rewrite that does not read keeps that scene
// running and shows the error, with the file's line; mending it clears the error.
TEST_F(ScenesWindow, ARewrittenSceneIsReloadedAndABrokenOneKeepsTheLastGood) {
  const fs::path file = scratchScene();
  start(file);
  window->reloadInterval = 0;  // check the file every frame
  frames(3);
  ASSERT_EQ(session->sim().width(), 32);
  EXPECT_EQ(window->errors(), "");

  std::string text = sf::test::kLiveSmokeScene;
  text.replace(text.find("resolution = 32"), 15, "resolution = 48");
  text.replace(text.find("nu = 5e-3"), 9, "nu = 1e-2");
  sf::test::saveAsAnEditorDoes(file, text);
  frame();
  EXPECT_EQ(window->errors(), "");
  EXPECT_EQ(session->sim().width(), 48) << "the new resolution";
  EXPECT_DOUBLE_EQ(session->params().number("nu"), 1e-2);
  frames(3);
  const long steps = session->steps();
  EXPECT_GT(steps, 0);

  sf::test::saveAsAnEditorDoes(file, "solver = \"smoke\"\neffects = [\"smoke\", \"vortex\"]\n");
  frame();
  EXPECT_NE(window->errors().find("live.toml:2:"), std::string::npos) << window->errors();
  EXPECT_NE(window->errors().find("unknown effect 'vortex'"), std::string::npos) << window->errors();
  EXPECT_EQ(session->sim().width(), 48) << "the last good scene runs on";
  EXPECT_DOUBLE_EQ(session->params().number("nu"), 1e-2);
  frames(2);
  EXPECT_GT(session->steps(), steps) << "and keeps stepping";

  sf::test::saveAsAnEditorDoes(file, text);  // mended
  frame();
  EXPECT_EQ(window->errors(), "");
  window.reset();
  session.reset();
  fs::remove_all(file.parent_path());
}

int main(int argc, char** argv) { return sf::test::runInWindow(argc, argv, "test_window_scenes", g_window); }
