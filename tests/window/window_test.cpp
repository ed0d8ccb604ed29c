// The window mode, driven frame by frame with synthetic ImGui input on a virtual display
// (run it as `xvfb-run -a test_window`; `ctest -L window` does). Each test looks at what a
// learner would see change: the registry, the solver's next step, the field under the mouse.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "app/files.h"
#include "app/session.h"
#include "app/window.h"
#include "diffusion_cpu.h"
#include "gl/gl.h"
#include "gl/paths.h"
#include "advection.h"
#include "hello_grid.h"
#include "../common/effects_probe.h"
#include "window_main.h"

namespace fs = std::filesystem;
using sf::app::Registry;
using sf::app::ScreenRect;
using sf::app::Session;
using sf::app::Window;
using sf::cpu::Grid;

namespace {

std::unique_ptr<sf::gl::Context> g_window;  // one GLFW window for the whole binary

// What the synthetic user does during the next frame.
struct Input {
  float x = -FLT_MAX, y = -FLT_MAX;  // ImGui's "no mouse"
  bool left = false, right = false;
  int key = -1;  // a GLFW key held down during this frame
};

class WindowTest : public ::testing::Test {
 protected:
  void start(std::vector<std::string> sets = {}, sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference()) {
    chapter.declareAll(params);  // as run() does
    params.assign("resolution=64");  // small grids keep every frame cheap on llvmpipe
    for (const auto& s : sets) params.assign(s);
    session = std::make_unique<Session>(chapter, params, sf::app::Scene(), std::move(shaders), 1, *g_window);
    window = std::make_unique<Window>(*session);
    window->beforeNewFrame = [this](ImGuiIO& io) {
      io.MousePos = ImVec2(input.x, input.y);
      io.MouseDown[0] = input.left;
      io.MouseDown[1] = input.right;
      for (int k : {GLFW_KEY_SPACE, GLFW_KEY_N, GLFW_KEY_RIGHT, GLFW_KEY_R}) io.KeysDown[k] = k == input.key;
    };
  }
  void TearDown() override {
    window.reset();
    session.reset();
  }

  // One frame; it must leave no OpenGL error behind (the next GL check would blame someone else).
  void frame() {
    window->frame();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  void frames(int n) {
    for (int k = 0; k < n; ++k) frame();
  }
  // n frames, each read back just before its swap into pixels_ (fw_ x fh_ RGBA, rows bottom-up):
  // pixels_ holds the last.
  void readBackFrames(int n) {
    window->beforeSwap = [this] {
      glfwGetFramebufferSize(g_window->glfwWindow(), &fw_, &fh_);
      pixels_.assign(size_t(fw_) * fh_ * 4, 0);
      glReadPixels(0, 0, fw_, fh_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
    };
    frames(n);
  }
  std::vector<std::uint8_t> pixels_;
  int fw_ = 0, fh_ = 0;
  // A key pressed during one frame, released before the next.
  void tap(int key) {
    input.key = key;
    frame();
    input.key = -1;
  }
  // Press at `from`, move to `to` over a few frames, release: a drag as ImGui sees it.
  void drag(float fromX, float toX, float y, int moves = 3) {
    input.y = y;
    input.left = true;
    for (int k = 0; k <= moves; ++k) {
      input.x = fromX + (toX - fromX) * float(k) / float(moves);
      frame();
    }
    input.left = false;
    frame();
  }
  // A press and a release at (x, y), a frame each, after a frame of hovering there.
  void click(float x, float y) {
    input.x = x, input.y = y;
    frame();
    input.left = true;
    frame();
    input.left = false;
    frame();
  }
  // Opens the combo box of a choice parameter and clicks its k-th item. The popup opens just
  // below the box, with the window's vertical padding, one text line (with spacing) an item.
  void choose(const std::string& name, int k) {
    const ScreenRect r = widget(name);
    click(r.x0 + 10, r.centerY());
    frame();  // the popup appears
    const float line = ImGui::GetTextLineHeightWithSpacing();
    click(r.x0 + 10, r.y1 + ImGui::GetStyle().WindowPadding.y + line * (float(k) + 0.5f));
    frames(2);
  }
  Grid field() { return dynamic_cast<hello::HelloGrid&>(session->sim()).field().downloadChannel(0); }
  const ScreenRect& widget(const std::string& name) { return window->widgetRects().at(name); }

  sf::app::Chapter chapter = hello::chapter();
  Registry params;
  std::unique_ptr<Session> session;
  std::unique_ptr<Window> window;
  Input input;
};

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// Where ImGui 1.86 puts a linear slider's value for a mouse at x (SliderBehaviorT): the grab's
// centre travels between 2 px of padding plus half a grab from either end of the frame, and the
// value is rounded to the display format ("%.3g").
double linearSliderValue(const ScreenRect& r, float x, double min, double max) {
  const float grab = ImGui::GetStyle().GrabMinSize, pad = 2.0f;
  const float t = std::clamp((x - (r.x0 + pad + 0.5f * grab)) / (r.width() - 2 * pad - grab), 0.0f, 1.0f);
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", min + t * (max - min));
  return std::atof(text);
}

}  // namespace

TEST_F(WindowTest, DraggingALiveSliderChangesTheNextStep) {
  start();
  window->setPaused(true);
  frames(2);  // the panel exists and has recorded where its widgets are
  const ScreenRect r = widget("diffusivity");
  const double before = params.number("diffusivity");
  const float toX = r.x0 + 0.7f * r.width();
  drag(r.x0 + 0.2f * r.width(), toX, r.centerY());
  const double expected = linearSliderValue(r, toX, 0.0, 1e-2);
  // The registry holds what the slider shows: the format rounds to 3 significant digits.
  EXPECT_NEAR(params.number("diffusivity"), expected, 1e-5) << "before the drag " << before;
  EXPECT_GT(std::abs(params.number("diffusivity") - before), 1e-3);
  EXPECT_EQ(session->steps(), 0) << "paused: the drag took no step";

  // The next step diffuses with the new value: it matches the CPU twin run with it (same fp32
  // five-point sums, rounding differences only) and not the twin run with the old value.
  const Grid u0 = field();
  tap(GLFW_KEY_N);
  ASSERT_EQ(session->steps(), 1);
  const double dt = params.number("dt"), dx = 1.0 / 64;
  auto twin = [&](double diffusivity) {
    const hello::Substeps sub = hello::substeps(diffusivity, dt, dx);
    Grid u = u0;
    for (int k = 0; k < sub.count; ++k) u = hello::diffuseStep(u, sub.alpha);
    return u;
  };
  const Grid u1 = field();
  EXPECT_LT(maxAbsDiff(u1, twin(params.number("diffusivity"))), 1e-5f);
  EXPECT_GT(maxAbsDiff(u1, twin(before)), 1e-2f) << "the old diffusivity would give the same step";
}

TEST_F(WindowTest, ARebuildParameterRebuildsWhenTheSliderIsLetGo) {
  start();
  window->setPaused(true);
  frames(2);
  tap(GLFW_KEY_N);
  ASSERT_EQ(session->steps(), 1);
  const ScreenRect r = widget("resolution");
  // Press on the slider and drag past its left end: the value clamps to the minimum, 16.
  input.y = r.centerY();
  input.left = true;
  for (float x : {r.centerX(), r.x0 + 10, r.x0 - 40}) {
    input.x = x;
    frame();
  }
  EXPECT_EQ(params.i("resolution"), 16);
  EXPECT_EQ(session->sim().width(), 64) << "the solver is rebuilt on release, not at every pixel";
  input.left = false;
  frame();
  EXPECT_EQ(session->sim().width(), 16);
  EXPECT_EQ(session->sim().height(), 16);
  EXPECT_EQ(session->steps(), 0) << "a rebuild starts again from step 0";
  // ... from the scene's initial field, drawn at the new size.
  EXPECT_LT(maxAbsDiff(field(), hello::initialField(sf::app::Scene(), 16, 1)), 1e-6f);
}

TEST_F(WindowTest, SpacePausesNStepsRResets) {
  start();
  frames(3);
  EXPECT_EQ(session->steps(), 3) << "running: one step a frame";
  tap(GLFW_KEY_SPACE);
  EXPECT_TRUE(window->paused());
  frames(3);
  EXPECT_EQ(session->steps(), 3) << "paused: no steps";
  tap(GLFW_KEY_N);
  EXPECT_EQ(session->steps(), 4);
  tap(GLFW_KEY_RIGHT);
  EXPECT_EQ(session->steps(), 5);
  frames(2);
  EXPECT_EQ(session->steps(), 5);

  // Keys go to ImGui while it holds the keyboard (here: a slider held with the mouse).
  const ScreenRect r = widget("brush_amount");
  input.x = r.centerX();
  input.y = r.centerY();
  input.left = true;
  frame();
  tap(GLFW_KEY_SPACE);
  EXPECT_TRUE(window->paused()) << "Space reached the program while a widget was active";
  input.left = false;
  input.x = input.y = -FLT_MAX;
  frame();

  tap(GLFW_KEY_R);
  EXPECT_EQ(session->steps(), 0);
  EXPECT_LT(maxAbsDiff(field(), hello::initialField(sf::app::Scene(), 64, 1)), 1e-6f) << "R resets the state";
  tap(GLFW_KEY_SPACE);
  EXPECT_FALSE(window->paused());
  frames(2);
  EXPECT_EQ(session->steps(), 3) << "the Space frame and two more";
}

TEST_F(WindowTest, ABlowUpPausesTheWindowAndSaysSoInThePanel) {
  // Chapter 00 with its substeps off at alpha = D dt / dx^2 = 0.41: the checkerboard grows
  // |1 - 8 alpha| = 2.3 times a step and overflows fp32 within a hundred steps.
  start({"substeps=off", "dt=0.1", "diffusivity=0.001"});
  for (int k = 0; k < 300 && !window->paused(); ++k) frame();
  ASSERT_TRUE(window->paused()) << "the window ran on past the blow-up";
  EXPECT_NE(session->nonFinite().find("the run went non-finite"), std::string::npos) << session->nonFinite();
  const long at = session->steps();
  frames(3);
  EXPECT_EQ(session->steps(), at) << "paused at the step it went non-finite";
  tap(GLFW_KEY_SPACE);
  EXPECT_FALSE(window->paused()) << "Space goes on";
}

TEST_F(WindowTest, AShaderBrokenOnHotReloadKeepsTheLastGoodProgram) {
  // A private copy of the shaders, so the test can break one without touching the sources.
  const fs::path tmp = fs::temp_directory_path() / ("sf_window_test_" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  fs::copy(sf::sourceRoot() / "shaders", tmp / "shaders", fs::copy_options::recursive);
  const fs::path file = tmp / "shaders" / "00_hello_grid" / "diffuse.frag";
  std::ifstream in(file);
  std::stringstream original;
  original << in.rdbuf();
  in.close();

  start({}, sf::gl::ShaderLibrary({tmp / "shaders"}));
  window->setPaused(true);
  window->reloadInterval = 0;  // check the files every frame
  frames(1);
  EXPECT_EQ(window->errors(), "");

  // Line 2 of the file becomes a syntax error; the file's time moves on so the change is seen.
  std::string text = original.str();
  text.insert(text.find('\n') + 1, "this is not GLSL;\n");
  sf::app::writeFileAtomically(file, text);
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(2));
  frame();
  EXPECT_NE(window->errors().find("00_hello_grid/diffuse.frag:2"), std::string::npos)
      << "the panel's error text: " << window->errors();

  // The solver still steps with the last good program: the CPU twin agrees.
  const Grid u0 = field();
  tap(GLFW_KEY_N);
  const hello::Substeps sub = hello::substeps(params.number("diffusivity"), params.number("dt"), 1.0 / 64);
  Grid cpu = u0;
  for (int k = 0; k < sub.count; ++k) cpu = hello::diffuseStep(cpu, sub.alpha);
  EXPECT_LT(maxAbsDiff(field(), cpu), 1e-5f);

  // A reset now cannot build the solver (its shader does not compile): the window says so and
  // keeps running without one ...
  tap(GLFW_KEY_R);
  EXPECT_EQ(window->errors().rfind("rebuild failed", 0), 0u) << window->errors();
  EXPECT_NE(window->errors().find("diffuse.frag:2"), std::string::npos) << window->errors();
  frames(2);

  // ... until the file is fixed: the next check rebuilds it, and the error goes away.
  sf::app::writeFileAtomically(file, original.str());
  fs::last_write_time(file, fs::last_write_time(file) + std::chrono::seconds(4));
  frame();
  EXPECT_EQ(window->errors(), "");
  EXPECT_EQ(session->sim().width(), 64);
  tap(GLFW_KEY_N);
  EXPECT_EQ(session->steps(), 1);
  window.reset();
  session.reset();
  fs::remove_all(tmp);
}

TEST_F(WindowTest, TheMousePaintsTheFieldWhereItIs) {
  start();
  window->setPaused(true);
  frames(2);
  const ScreenRect f = window->fieldRect();
  // Letterboxed: square cells for a square grid, left of the panel, as large as fits.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  EXPECT_FLOAT_EQ(f.width(), f.height());
  EXPECT_LE(f.x1, display.x - Window::kPanelWidth);
  EXPECT_FLOAT_EQ(f.width(), std::min(display.x - Window::kPanelWidth, display.y));

  // Left button at 30 % across and 60 % down the drawn field: domain (0.3, 0.4), y up.
  const int n = 64;
  const Grid u0 = field();
  input.x = f.x0 + 0.3f * f.width();
  input.y = f.y0 + 0.6f * f.height();
  input.left = true;
  frame();
  input.left = false;
  frame();
  EXPECT_EQ(session->steps(), 0);
  Grid cpu = u0;
  hello::paint(cpu, 0.3f * n, 0.4f * n, params.f("brush_radius") * n, params.f("brush_amount"), 1);
  EXPECT_GT(maxAbsDiff(cpu, u0), 0.1f) << "the brush should add something";
  // The same fp32 bump on both sides; the mouse position is exact in window pixels.
  EXPECT_LT(maxAbsDiff(field(), cpu), 1e-5f);

  // The right button erases there.
  const Grid u1 = field();
  input.right = true;
  frame();
  input.right = false;
  frame();
  const Grid u2 = field();
  const int i = int(0.3f * n), j = int(0.4f * n);
  EXPECT_LT(u2(j, i), u1(j, i));
  EXPECT_LE((u2 - u1).maxCoeff(), 0.0f) << "erasing never adds";

  // On the panel the mouse belongs to ImGui: no paint.
  input.x = display.x - 20;
  input.y = display.y - 20;
  input.left = true;
  frame();
  input.left = false;
  frame();
  EXPECT_EQ(maxAbsDiff(field(), u2), 0.0f);
}

// A solver that only records the brushes it is given, on a grid twice as wide as tall: what the
// window hands to chapters that push the flow with the mouse (they read dx, dy).
class BrushRecorder final : public sf::app::Simulation {
 public:
  void step() override {}
  double dt() const override { return 0.01; }
  double dx() const override { return 1.0 / 32; }
  int width() const override { return 32; }
  int height() const override { return 16; }
  sf::gl::ColormapUse draw() override { return {}; }
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override { return {}; }
  sf::cpu::Diagnostics diagnose() override { return {}; }
  void paint(const sf::app::Brush& b) override { brushes.push_back(b); }
  std::vector<sf::app::Brush> brushes;

 private:
  sf::gl::PassList passes_;
};

TEST_F(WindowTest, AStrokeGivesDomainPositionsAndMotion) {
  BrushRecorder* recorder = nullptr;
  chapter = {"recorder", "records brushes", [](Registry&) {},
             [&recorder](const sf::app::Setup&) {
               auto sim = std::make_unique<BrushRecorder>();
               recorder = sim.get();
               return sim;
             },
             {}};
  session = std::make_unique<Session>(chapter, params, sf::app::Scene(), sf::gl::ShaderLibrary::reference(), 1, *g_window);
  window = std::make_unique<Window>(*session);
  window->beforeNewFrame = [this](ImGuiIO& io) {
    io.MousePos = ImVec2(input.x, input.y);
    io.MouseDown[0] = input.left;
    io.MouseDown[1] = input.right;
  };
  frames(2);
  // Letterboxed 2:1: the full width left of the panel, centred vertically.
  const ScreenRect f = window->fieldRect();
  const float areaW = ImGui::GetIO().DisplaySize.x - Window::kPanelWidth;
  EXPECT_FLOAT_EQ(f.width(), areaW);
  EXPECT_FLOAT_EQ(f.height(), std::floor(areaW / 2));

  // Right button from 25 % to 75 % across, from 80 % down to 20 % down: x in [0, 1] across the
  // width, y up from the bottom in the same unit, so the field's top is at y = 0.5. (Whole
  // pixels: ImGui floors io.MousePos.)
  input.right = true;
  const float xs[] = {0.25f, 0.5f, 0.75f}, ys[] = {0.8f, 0.5f, 0.2f};
  for (int k = 0; k < 3; ++k) {
    input.x = f.x0 + xs[k] * f.width();
    input.y = f.y0 + ys[k] * f.height();
    frame();
  }
  input.right = false;
  frame();
  ASSERT_EQ(recorder->brushes.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const sf::app::Brush& b = recorder->brushes[size_t(k)];
    EXPECT_NEAR(b.x, xs[k], 1e-5f);
    EXPECT_NEAR(b.y, 0.5f * (1 - ys[k]), 1e-5f);
    EXPECT_NEAR(b.dx, k ? 0.25f : 0.0f, 1e-5f) << "motion since the last frame, none at the start";
    EXPECT_NEAR(b.dy, k ? 0.15f : 0.0f, 1e-5f);
    EXPECT_TRUE(b.erase);
  }
}

TEST_F(WindowTest, TheFrameShowsTheFieldAndThePanel) {
  start();
  readBackFrames(3);
  const std::vector<std::uint8_t>& pixels = pixels_;
  const int fw = fw_, fh = fh_;
  ASSERT_GT(fw, 0);
  auto pixel = [&](float x, float y) {  // window coordinates, y down
    const size_t k = 4 * (size_t(fh - 1 - int(y)) * fw + size_t(x));
    return std::array<int, 3>{pixels[k], pixels[k + 1], pixels[k + 2]};
  };
  const ScreenRect f = window->fieldRect();
  const auto bar = pixel(f.x0 - 5, f.centerY());
  EXPECT_EQ(bar, pixel(2, 2)) << "the letterbox bars are the clear colour";
  EXPECT_NE(pixel(f.x0 + 2, f.y1 - 2), bar) << "the field is drawn (viridis at 0 is not the clear colour)";
  EXPECT_NE(pixel(fw - Window::kPanelWidth / 2, 5), bar) << "the panel is drawn";
  if (const char* out = std::getenv("SF_WINDOW_SCREENSHOT")) sf::app::writePng(out, fw, fh, pixels);

  // Closing the window ends the loop of runWindow().
  glfwSetWindowShouldClose(g_window->glfwWindow(), GLFW_TRUE);
  EXPECT_FALSE(window->frame());
  glfwSetWindowShouldClose(g_window->glfwWindow(), GLFW_FALSE);  // the window serves the next tests
}

// The panel's small colour bar for the field on screen: a row of the panel (right of the field)
// with the colormap's many colours, lib/display.frag's own (viridis from 0 to display_max).
TEST_F(WindowTest, ThePanelShowsTheDisplayedFieldsColourBar) {
  start();
  readBackFrames(3);
  const std::vector<std::uint8_t>& pixels = pixels_;
  const int fw = fw_, fh = fh_;
  ASSERT_GT(fw, 0);
  size_t most = 0;
  for (int y = 0; y < fh; ++y) {
    std::set<unsigned> colours;
    for (int x = fw - int(Window::kPanelWidth); x < fw; ++x) {
      const std::uint8_t* p = &pixels[4 * (size_t(y) * fw + size_t(x))];
      colours.insert(unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]);
    }
    most = std::max(most, colours.size());
  }
  EXPECT_GE(most, 100u) << "no row of the panel holds a colour bar's ramp";
}

int main(int argc, char** argv) { return sf::test::runInWindow(argc, argv, "test_window", g_window); }

TEST_F(WindowTest, ChoosingFromAComboSetsTheChoice) {
  start();
  window->setPaused(true);
  frames(2);
  ASSERT_EQ(params.choice("colormap"), "viridis");
  choose("colormap", 2);
  EXPECT_EQ(params.choice("colormap"), "diverging");
}

// Chapter 01 in the window: choosing another scheme rebuilds the solver with that scheme's
// passes, and the panel lists them with their GPU times (the cost of the choice, live).
TEST_F(WindowTest, SwitchingTheAdvectionSchemeChangesThePassList) {
  chapter = advection::chapter();
  start();
  frames(3);
  EXPECT_EQ(session->sim().passes().names(), (std::vector<std::string>{"velocity", "advect"}));
  choose("scheme", 2);  // semi-lagrangian, maccormack, bfecc
  ASSERT_EQ(params.choice("scheme"), "bfecc");
  frames(3);
  const auto names = session->sim().passes().names();
  EXPECT_GT(names.size(), 2u);
  EXPECT_NE(std::find(names.begin(), names.end(), "compensate"), names.end()) << "BFECC's passes";
  for (const auto& p : session->sim().passes().passes()) EXPECT_GT(p.ms, 0.0) << p.name << " has a GPU time to show";
}

// The Effects section, on the framework's fake chapter (tests/common/effects_probe.h): ticking an
// effect rebuilds the solver with its passes and those of the effects it needs; an effect that
// another pulls in is greyed and cannot be unticked; an effect's parameters show while it runs.
TEST_F(WindowTest, TickingAnEffectChangesThePassListAfterTheRebuild) {
  chapter = effects_probe::chapter();
  start();
  frames(3);
  using Names = std::vector<std::string>;
  EXPECT_EQ(session->sim().passes().names(), (Names{"flow", "alpha"})) << "the defaults: alpha on";
  EXPECT_EQ(window->widgetRects().count("alpha_gain"), 1u) << "alpha runs: its parameter shows under it";
  EXPECT_EQ(window->widgetRects().count("delta_rate"), 0u) << "delta is off: its parameter is hidden";

  const ScreenRect gamma = widget("gamma");
  click(gamma.centerX(), gamma.centerY());
  EXPECT_TRUE(params.b("gamma"));
  frames(2);
  EXPECT_EQ(session->sim().passes().names(), (Names{"flow", "gamma", "alpha", "beta"})) << "gamma and beta, which it needs";
  for (const auto& p : session->sim().passes().passes()) EXPECT_GT(p.ms, 0.0) << p.name << " has a GPU time to show";

  // beta runs only because gamma needs it: its box is greyed, a click there changes nothing.
  const ScreenRect beta = widget("beta");
  click(beta.centerX(), beta.centerY());
  frames(1);
  EXPECT_FALSE(params.b("beta"));
  EXPECT_EQ(session->sim().passes().names(), (Names{"flow", "gamma", "alpha", "beta"}));

  const ScreenRect delta = widget("delta");
  click(delta.centerX(), delta.centerY());
  frames(2);
  EXPECT_TRUE(params.b("delta"));
  EXPECT_EQ(window->widgetRects().count("delta_rate"), 1u);
  EXPECT_EQ(session->sim().passes().names(), (Names{"flow", "gamma", "delta", "alpha", "beta"}));

  const ScreenRect gammaNow = widget("gamma");  // lower now: the pass table above has a row more
  click(gammaNow.centerX(), gammaNow.centerY());
  frames(2);
  EXPECT_FALSE(params.b("gamma"));
  EXPECT_EQ(session->sim().passes().names(), (Names{"flow", "delta", "alpha"})) << "unticked: gamma's and beta's passes are gone";
  size_t effectFields = 0;
  for (const auto& f : session->solverFields()) effectFields += f.name.find("_field") != std::string::npos;
  EXPECT_EQ(effectFields, 2u) << "delta's and alpha's fields only";
}

// The panel's status, key help and --learner lines break only between fields, never inside a
// number as ImGui's word wrap does after a '.' ("0." / "00391"); a field too wide for a line
// breaks at its spaces, a path too wide after a '/'. Measured here one unit per character.
TEST_F(WindowTest, PanelLinesBreakOnlyBetweenFields) {
  const auto chars = [](const std::string& s) { return float(s.size()); };
  using Lines = std::vector<std::string>;
  EXPECT_EQ(sf::app::linesBetweenFields("rotation flow, dt = 0.00391 s, cfl 0.5", 20, chars),
            (Lines{"rotation flow,", "dt = 0.00391 s,", "cfl 0.5"}));
  EXPECT_EQ(sf::app::linesBetweenFields("one period = 1133 steps of dt = 0.00391 s, cfl 0.5, max |u| 1.2", 30, chars),
            (Lines{"one period = 1133 steps of dt", "= 0.00391 s, cfl 0.5,", "max |u| 1.2"}));
  EXPECT_EQ(sf::app::linesBetweenFields(
                "--learner: yours: exercises/06_shallow_water/height_force.glsl (06.1); reference: 04.2 normalise.glsl (unchanged stub)",
                40, chars),
            (Lines{"--learner: yours:", "exercises/06_shallow_water/", "height_force.glsl (06.1);",
                   "reference: 04.2 normalise.glsl", "(unchanged stub)"}));
  EXPECT_EQ(sf::app::linesBetweenFields("short; enough", 80, chars), (Lines{"short; enough"}));
}
