// The window mode of every chapter program: the field drawn letterboxed on the left, the ImGui
// panel on the right (parameters, pass timings, frame times, shader errors), keys, mouse
// painting and shader hot reload. It runs one frame at a time, so a test can drive it with
// synthetic input and look at the result after each frame.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/pace.h"
#include "app/realtime.h"
#include "gl/pass.h"

struct ImGuiIO;

namespace sf::gl {
class Canvas;
}

namespace sf::app {

class Session;
struct Param;

// A rectangle in window coordinates: pixels from the top-left corner, y down, as GLFW and
// ImGui report the mouse.
struct ScreenRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  float centerX() const { return 0.5f * (x0 + x1); }
  float centerY() const { return 0.5f * (y0 + y1); }
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The lines the panel shows `text` in, each no wider than `width` as `measure` gives it: broken
// only between fields (after "; " or ", "), a field too wide for a line of its own at its
// spaces, then after a '/'. ImGui's word wrap also breaks after a '.', inside a number.
std::vector<std::string> linesBetweenFields(const std::string& text, float width,
                                            const std::function<float(const std::string&)>& measure);

class Window {
 public:
  static constexpr float kPanelWidth = 380;  // pixels on the right; the field gets the rest
  static constexpr int kWidth = 1280, kHeight = 800;  // the chapter programs' window

  // The default framebuffer as it is now (call it after drawing, before the swap), RGBA rows
  // bottom-up as app::writePng takes them.
  static std::vector<unsigned char> readWindowPixels(int* width, int* height);

  explicit Window(Session& session);  // session.context() must be a GLFW window
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // One frame: events, keys, mouse, the panel, a step (unless paused), drawing, swap.
  // Returns false once the window has been asked to close.
  bool frame();

  // Runs after the GLFW backend has written io.MousePos / io.MouseDown from the real mouse and
  // before ImGui::NewFrame: the place for synthetic input (ImGui 1.86 has no AddMousePosEvent).
  std::function<void(ImGuiIO&)> beforeNewFrame;
  // Runs when the frame is drawn, before the buffers swap (screenshots with glReadPixels).
  std::function<void()> beforeSwap;

  // pace = realtime (app/pace.h): the realtime factor the panel shows then, simulated seconds per
  // wall second of whole frames over the last second (drawing included), and whether the last
  // frame showed it in red (the machine could not keep up).
  double paceFactor() const { return paceMeter_.recent(); }
  bool realtimeShownRed() const { return realtimeRed_; }

  bool paused() const { return paused_; }
  void setPaused(bool paused) { paused_ = paused; }

  // Seconds between two hot-reload checks of the shader files (0: every frame).
  double reloadInterval = 0.5;
  // What the panel shows in red: the last hot-reload errors, or why a rebuild failed; "" if none.
  const std::string& errors() const { return errors_; }
  // The panel's memory line as the last frame drew it ("" while no solver runs): for the tests.
  const std::string& memoryShown() const { return memoryShown_; }

  // Where each parameter's widget was drawn in the last frame, by parameter name.
  const std::map<std::string, ScreenRect>& widgetRects() const { return widgetRects_; }
  // Where the field was drawn in the last frame (square cells, centred in the space left of the panel).
  const ScreenRect& fieldRect() const { return fieldRect_; }

 private:
  void handleKeys();
  void handleMouse();
  void drawPanel();
  void drawPassTable(const char* id, const gl::PassList& passes);
  void drawParameters();
  void drawParameter(Param& p);
  void drawEffects();
  void drawField(int framebufferWidth, int framebufferHeight);
  void drawColorbar();  // the panel's small bar for the field on screen
  void drawRealtime();  // the realtime factor, density error and Mach, the chosen stiffness
  void stepFrame(double frameStart);  // the steps of one frame: one, or as the pace asks
  void rebuild();

  Session& session_;
  bool paused_ = false;
  bool stepOnce_ = false;
  bool rebuildRequested_ = false;
  bool solverMissing_ = false;  // a rebuild failed: nothing to step or draw until one succeeds
  std::string errors_;
  std::string memoryShown_;
  std::string refusedName_, refused_;  // the last live change refused (Simulation::refuseLive), and why
  Pace pace_;
  bool pacing_ = false;      // pace = realtime was on at the last frame (off, paused: it restarts)
  RealtimeMeter paceMeter_;  // (simulated, wall) of each frame
  bool realtimeRed_ = false;
  double lastPacedFrame_ = 0;  // when the last paced frame's stepping ended (0: none yet)
  long pacedSteps_ = 0;        // the session's steps then: fewer now means it was rebuilt
  double lastReload_ = 0;
  double lastFrameStart_ = 0;
  std::vector<float> frameMs_;  // the last frames' durations, a ring
  int frameMsNext_ = 0;
  int frameMsCount_ = 0;  // slots written so far
  bool brushDown_ = false;
  float brushX_ = 0, brushY_ = 0;  // last brush position, domain coordinates
  std::map<std::string, ScreenRect> widgetRects_;
  ScreenRect fieldRect_;
  gl::ColormapUse shown_;                // what the last frame's picture was coloured by
  std::unique_ptr<gl::Canvas> barRamp_;  // the panel bar's colours, drawn by lib/display.frag
  gl::ColormapUse barOf_;                // what barRamp_ holds the colours of
};

}  // namespace sf::app
