// The window loop: the field on the left, the ImGui panel on the right. See window.h.
#include "app/window.h"


#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "app/errors.h"
#include "app/files.h"
#include "app/manifest.h"
#include "app/session.h"
#include "app/text.h"
#include "gl/canvas.h"
#include "gl/gl.h"

namespace sf::app {

namespace {

// Splits `text` after each of `separators`, the separator kept with the piece before it.
std::vector<std::string> piecesAfter(const std::string& text, const std::vector<std::string>& separators) {
  std::vector<std::string> pieces;
  size_t start = 0;
  for (size_t at = 0; at < text.size(); ++at)
    for (const std::string& sep : separators)
      if (text.compare(at, sep.size(), sep) == 0) {
        pieces.push_back(text.substr(start, at + sep.size() - start));
        start = at + sep.size();
        at = start - 1;
        break;
      }
  if (start < text.size()) pieces.push_back(text.substr(start));
  return pieces;
}

std::string withoutTrailingSpace(std::string s) {
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Adds the pieces of `text` at break level `level` to `line`, pushing it to `lines` each time the
// next piece does not fit; a piece too wide for a line of its own is broken at the next level,
// and the line it ends on goes on taking pieces.
void fillLines(const std::string& text, size_t level, float width, const std::function<float(const std::string&)>& measure,
               std::vector<std::string>& lines, std::string& line) {
  static const std::vector<std::vector<std::string>> kLevels = {{"; ", ", "}, {" "}, {"/"}};
  const auto fits = [&](const std::string& s) { return measure(withoutTrailingSpace(s)) <= width; };
  for (const std::string& piece : piecesAfter(text, kLevels[level])) {
    if (fits(line + piece)) {
      line += piece;
      continue;
    }
    if (!line.empty()) lines.push_back(withoutTrailingSpace(line));
    line.clear();
    if (fits(piece) || level + 1 == kLevels.size())
      line = piece;  // at the last level a piece too wide stays whole: clipped, never cut inside
    else
      fillLines(piece, level + 1, width, measure, lines, line);
  }
}


// The memory line: the solver's fields (Session::solverFields, as --describe lists them) and
// their total; unticking an effect rebuilds the solver without its fields, and this line shows it.
std::string memoryLine(const Session& session) {
  size_t bytes = 0, count = 0;
  for (const gl::LiveField& f : session.solverFields()) bytes += f.bytes, ++count;
  return format("memory: %zu fields, %.2f MiB (the solver's textures, as --describe lists them)", count, double(bytes) / (1024.0 * 1024.0));
}

// One effect's share of it: the fields its construction made (app::effectThatMade).
std::string effectMemory(const Session& session, const std::string& effect) {
  size_t bytes = 0, count = 0;
  for (const gl::LiveField& f : session.solverFields())
    if (effectThatMade(f.serial) == effect) bytes += f.bytes, ++count;
  return format("%zu, %.2f MiB", count, double(bytes) / (1024.0 * 1024.0));
}
}  // namespace

std::vector<std::string> linesBetweenFields(const std::string& text, float width,
                                            const std::function<float(const std::string&)>& measure) {
  std::vector<std::string> lines;
  std::string line;
  fillLines(text, 0, width, measure, lines, line);
  if (!line.empty()) lines.push_back(withoutTrailingSpace(line));
  return lines;
}

namespace {

constexpr int kFrameHistory = 120;  // frames in the frame-time plot
constexpr int kBarColumns = 256;    // colours in the panel's colour bar
const ImVec4 kRed(1.0f, 0.35f, 0.3f, 1.0f);
const ImVec4 kAmber(1.0f, 0.75f, 0.3f, 1.0f);

// A slider whose range spans more than a decade moves by factors, not by steps: otherwise the
// small values (a dt of 1e-4 next to 0.1) would all sit in the first pixel. A range that starts
// at 0 stays linear, since a logarithm cannot reach 0.
bool logarithmic(const Param& p) { return p.min > 0 && p.max > 10 * p.min; }

// One line of text laid out in the panel's width, broken only between fields (linesBetweenFields).
void textBetweenFields(const std::string& text, bool disabled = false) {
  const float width = ImGui::GetContentRegionAvail().x;
  const auto measure = [](const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x; };
  if (disabled) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  for (const std::string& line : linesBetweenFields(text, width, measure)) ImGui::TextUnformatted(line.c_str());
  if (disabled) ImGui::PopStyleColor();
}

void tooltip(const Param& p) {
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
  ImGui::TextUnformatted(p.help.c_str());
  Param def = p;
  def.value = p.defaultValue;
  ImGui::TextDisabled("range %s%s%s, default %s", p.rangeText().c_str(), p.unit.empty() ? "" : " ", p.unit.c_str(),
                      def.text().c_str());
  ImGui::TextDisabled(p.rebuild ? "changing it rebuilds the solver: the state starts again"
                                : "read live by the solver at its next step");
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

}  // namespace

Window::Window(Session& session) : session_(session), frameMs_(kFrameHistory, 0.0f) {
  GLFWwindow* window = session_.context().glfwWindow();
  if (!window) throw std::logic_error("sf::app::Window needs a GLFW window context");
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini dropped into the working directory
  // The built-in font with the Greek letters the colour bars' labels use (app/picture.h).
  ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
  std::vector<int> extraGlyphs;
  addLabelGlyphs(fonts, fonts.AddFontDefault(), extraGlyphs);
  fonts.Build();
  paintLabelGlyphs(fonts, extraGlyphs);
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);  // true: chains GLFW's input callbacks
  ImGui_ImplOpenGL3_Init("#version 410");      // the course's floor, OpenGL 4.1 core
  lastReload_ = lastFrameStart_ = glfwGetTime();
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

// [listing window-frame]
bool Window::frame() {
  GLFWwindow* window = session_.context().glfwWindow();
  glfwPollEvents();
  const double now = glfwGetTime();
  frameMs_[frameMsNext_] = float(1e3 * (now - lastFrameStart_));
  frameMsNext_ = (frameMsNext_ + 1) % kFrameHistory;
  frameMsCount_ = std::min(frameMsCount_ + 1, kFrameHistory);
  lastFrameStart_ = now;

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // reads the real mouse into io.MousePos / io.MouseDown
  if (beforeNewFrame) beforeNewFrame(ImGui::GetIO());
  ImGui::NewFrame();

  // Hot reload: a few file-time checks twice a second cost nothing. A shader that fails keeps
  // its last good program running; the panel shows why. So does the scene file: a changed one
  // is read again and the solver rebuilt from it, and one that fails keeps the last good scene.
  if (now - lastReload_ >= reloadInterval) {
    lastReload_ = now;
    if (solverMissing_) rebuildRequested_ = true;  // perhaps the file that broke it is fixed
    else {
      if (session_.sceneFileChanged()) session_.reloadScene();
      const std::string shaders = session_.sim().reloadShaders(), scene = session_.sceneError();
      errors_ = scene + (!scene.empty() && !shaders.empty() ? "\n" : "") + shaders;
    }
  }
  handleKeys();
  drawPanel();  // the widgets write the registry; the solver reads it in the step below
  if (rebuildRequested_) rebuild();
  if (!solverMissing_) {
    handleMouse();
    stepFrame(now);
  }
  stepOnce_ = false;

  ImGui::Render();
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window, &fw, &fh);
  drawField(fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (beforeSwap) beforeSwap();
  glfwSwapBuffers(window);
  // pace = realtime: the frame lasts 1/fps, so that frames come at the rate asked.
  if (pacing_) glfwWaitEventsTimeout(std::max(0.0, now + 1.0 / session_.params().number("fps") - glfwGetTime()));
  return !glfwWindowShouldClose(window);
}
// [/listing]

// One step a frame; pace = realtime as many as keep simulated time level with the wall time
// (app/pace.h). The pace starts again when it is turned on, after a pause, and after a rebuild.
void Window::stepFrame(double frameStart) {
  const Registry& params = session_.params();
  const bool realtime = params.has("pace") && params.choice("pace") == "realtime";
  const double before = session_.time();
  if (!realtime || paused_ || session_.steps() < pacedSteps_) pacing_ = false;  // off, paused, rebuilt
  if (realtime && !paused_ && !pacing_) {
    pace_.restart(frameStart, session_.time());
    paceMeter_.reset();
    lastPacedFrame_ = 0;
    pacing_ = true;
  }
  const double budget = 1.0 / (params.has("fps") ? params.number("fps") : 60.0);
  if (pacing_) {
    pace_.beginFrame(frameStart, session_.time(), budget);
    for (int steps = 0; !paused_ && pace_.stepMore(frameStart, glfwGetTime(), session_.time(), session_.sim().dt(), budget, steps); ++steps) {
      session_.step();
      if (session_.watch()) paused_ = true;  // a blow-up: stop there and say so (Space goes on)
    }
    pace_.endFrame(frameStart, session_.time(), budget);
    const double wall = glfwGetTime();
    if (lastPacedFrame_ > 0) paceMeter_.add(session_.time() - before, wall - lastPacedFrame_);
    lastPacedFrame_ = wall;
    pacedSteps_ = session_.steps();
  } else if (!paused_ || stepOnce_) {
    session_.step();
    if (session_.watch()) paused_ = true;
  }
}

void Window::rebuild() {
  rebuildRequested_ = false;
  try {
    session_.rebuild();
    solverMissing_ = false;
    errors_.clear();
  } catch (const std::exception& e) {
    // Session::rebuild released the old solver first (to free its fields), so there is none
    // now; a later frame tries again.
    solverMissing_ = true;
    errors_ = std::string("rebuild failed: ") + e.what();
  }
}

void Window::handleKeys() {
  if (ImGui::GetIO().WantCaptureKeyboard) return;  // typing into a widget
  // ImGui 1.86 indexes io.KeysDown by GLFW key code.
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) paused_ = !paused_;
  if (paused_ && (ImGui::IsKeyPressed(GLFW_KEY_N) || ImGui::IsKeyPressed(GLFW_KEY_RIGHT))) stepOnce_ = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) rebuildRequested_ = true;
}

// [listing window-brush]
void Window::handleMouse() {
  const ImGuiIO& io = ImGui::GetIO();
  const bool down = io.MouseDown[0] || io.MouseDown[1];
  // A stroke starts on the field, away from the panel, and goes on until the button is released.
  if (!down || io.WantCaptureMouse || (!brushDown_ && !fieldRect_.contains(io.MousePos.x, io.MousePos.y))) {
    brushDown_ = false;
    return;
  }
  // Domain coordinates: [0, 1] across the field's width, y up from its bottom edge.
  const float x = (io.MousePos.x - fieldRect_.x0) / fieldRect_.width();
  const float y = (fieldRect_.y1 - io.MousePos.y) / fieldRect_.width();
  Brush brush;
  brush.x = x;
  brush.y = y;
  brush.dx = brushDown_ ? x - brushX_ : 0;
  brush.dy = brushDown_ ? y - brushY_ : 0;
  brush.erase = !io.MouseDown[0];  // right button alone
  brush.begins = !brushDown_;
  session_.sim().mouse(session_.params(), brush);
  brushDown_ = true;
  brushX_ = x;
  brushY_ = y;
}
// [/listing]

void Window::drawField(int fw, int fh) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fw, fh);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (solverMissing_) {
    glUseProgram(0);
    return;
  }

  // Letterbox: the largest rectangle with square cells that fits left of the panel, centred.
  const ImGuiIO& io = ImGui::GetIO();
  const float areaW = std::max(1.0f, io.DisplaySize.x - kPanelWidth), areaH = std::max(1.0f, io.DisplaySize.y);
  const int nx = session_.sim().pictureWidth(), ny = session_.sim().pictureHeight();
  const float cell = std::min(areaW / nx, areaH / ny);
  const float w = std::floor(cell * nx), h = std::floor(cell * ny);
  fieldRect_.x0 = std::floor(0.5f * (areaW - w));
  fieldRect_.y0 = std::floor(0.5f * (areaH - h));
  fieldRect_.x1 = fieldRect_.x0 + w;
  fieldRect_.y1 = fieldRect_.y0 + h;

  // Window coordinates are y-down points; GL viewports are y-up framebuffer pixels (they differ
  // on high-DPI screens).
  const ImVec2 s = io.DisplayFramebufferScale;
  glViewport(int(std::lround(fieldRect_.x0 * s.x)), int(std::lround((io.DisplaySize.y - fieldRect_.y1) * s.y)),
             int(std::lround(w * s.x)), int(std::lround(h * s.y)));
  shown_ = session_.sim().draw();
  // The panel's bar, drawn now so that ImGui's draw (after this) shows this frame's colours; only
  // when they change, so that a steady picture costs the GPU nothing more.
  const bool same = barRamp_ && shown_.min == barOf_.min && shown_.max == barOf_.max && shown_.colormap == barOf_.colormap &&
                    shown_.mapFrom == barOf_.mapFrom;
  if (shown_.drawn && !same) {
    if (!barRamp_) barRamp_ = std::make_unique<gl::Canvas>(kBarColumns, 1);
    barRamp_->bind();
    session_.drawColorbarRamp(shown_, kBarColumns);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    barOf_ = shown_;
  }
  // Leave no program in use: ImGui's backend puts back the program it finds, and a solver may
  // delete that one (rebuild, hot reload) while it is still current; naming it then is an error.
  glUseProgram(0);
}

// The field on screen, its unit and its range, as the PNGs' --colorbar says them: the label, the
// bar (this frame's colours, lib/display.frag's own) and its two ends and middle.
void Window::drawColorbar() {
  if (!shown_.drawn) {
    if (!shown_.look.empty()) ImGui::TextDisabled("%s: no colour bar", shown_.look.c_str());
    return;
  }
  const ColorbarLegend legend = Session::legendOf(shown_, 1);
  ImGui::TextUnformatted(legend.label.c_str());
  if (!legend.range.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("range: %s", legend.range.c_str());
  }
  const float width = ImGui::GetContentRegionAvail().x;
  if (barRamp_)
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(barRamp_->texture())), ImVec2(width, 10));
  const std::string low = colorbarLabel(legend.min), middle = colorbarLabel(0.5f * (legend.min + legend.max)),
                    high = colorbarLabel(legend.max);
  const float x0 = ImGui::GetCursorPosX();
  ImGui::TextUnformatted(low.c_str());
  ImGui::SameLine(x0 + 0.5f * (width - ImGui::CalcTextSize(middle.c_str()).x));
  ImGui::TextUnformatted(middle.c_str());
  ImGui::SameLine(x0 + width - ImGui::CalcTextSize(high.c_str()).x);
  ImGui::TextUnformatted(high.c_str());
}

void Window::drawPanel() {
  widgetRects_.clear();  // this frame's widgets only: a hidden one (an effect's, while it is off) has none
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kPanelWidth, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, io.DisplaySize.y));
  ImGui::Begin("panel", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  const Chapter& chapter = session_.chapter();
  const gl::ContextInfo& gl = session_.context().info();
  ImGui::Text("%s", chapter.id.c_str());
  ImGui::TextWrapped("%s", chapter.title.c_str());
  ImGui::TextDisabled("%s", gl.renderer.c_str());
  ImGui::TextDisabled("OpenGL %s", gl.version.c_str());
  // --learner: which exercise files the programs use, the learner's and the reference (grows
  // when a rebuild adds passes).
  if (const std::string learner = describeLearnerFiles(session_.shaders()); !learner.empty())
    textBetweenFields("--learner: " + learner);
  ImGui::Separator();

  ImGui::Text("step %ld   t = %.4g s   %s", session_.steps(), session_.time(), paused_ ? "PAUSED" : "running");
  memoryShown_ = solverMissing_ ? "" : memoryLine(session_);
  if (!solverMissing_) textBetweenFields(memoryShown_, /*disabled=*/true);  // what unticking an effect frees
  drawRealtime();  // the realtime factor and what it costs
  if (!solverMissing_)
    if (const std::string s = session_.sim().status(); !s.empty()) textBetweenFields(s);
  if (!session_.nonFinite().empty())
  {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.3f, 0.3f, 1.0f));
    ImGui::TextWrapped("%s", session_.nonFinite().c_str());
    ImGui::PopStyleColor();
  }
  if (!solverMissing_) drawColorbar();
  if (ImGui::Button(paused_ ? "Resume" : "Pause")) paused_ = !paused_;
  ImGui::SameLine();
  if (ImGui::Button("Step") && paused_) stepOnce_ = true;
  ImGui::SameLine();
  if (ImGui::Button("Reset")) rebuildRequested_ = true;
  textBetweenFields("keys: Space pause/resume, N or Right one step, R reset" +
                        (solverMissing_ ? std::string() : "; " + session_.sim().mouseHelp()),
                    /*disabled=*/true);

  if (!errors_.empty()) {
    ImGui::Separator();
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(errors_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }

  // Frame times, oldest first (the ring starts at the slot written next); slots not yet
  // written hold 0 and stay out of the mean.
  float sum = 0;
  for (float ms : frameMs_) sum += ms;
  const float mean = sum / float(std::max(1, frameMsCount_));
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "frame %.1f ms (%.0f fps)", mean, mean > 0 ? 1e3f / mean : 0.0f);
  // (PlotLines in 1.86 takes its size as given: no -FLT_MIN for "the full width".)
  ImGui::PlotLines("##frames", frameMs_.data(), kFrameHistory, frameMsNext_, overlay, 0.0f, FLT_MAX,
                   ImVec2(ImGui::GetContentRegionAvail().x, 48));

  if (!solverMissing_ && ImGui::CollapsingHeader("Passes (GPU ms)", ImGuiTreeNodeFlags_DefaultOpen))
    drawPassTable("passes", session_.sim().passes());
  if (gl::PassList* picture = solverMissing_ ? nullptr : session_.sim().picturePasses();
      picture && ImGui::CollapsingHeader("Picture (GPU ms)", ImGuiTreeNodeFlags_DefaultOpen))
    drawPassTable("picture", *picture);
  if (ImGui::CollapsingHeader("Parameters", ImGuiTreeNodeFlags_DefaultOpen)) drawParameters();
  if (!session_.chapter().effects.empty() && ImGui::CollapsingHeader("Effects", ImGuiTreeNodeFlags_DefaultOpen)) drawEffects();
  // pace, fps and stiffness (app/pace.h, app/stiffness.h): closed until opened, below the rest.
  if (ImGui::CollapsingHeader("Real time"))
    for (Param& p : session_.params().all())
      if (p.group == "realtime") drawParameter(p);
  ImGui::End();
}

// Simulated seconds per wall second of stepping over the last second: 1 is real time. With pace
// = realtime, the same over whole frames (drawing included), red while the pace cannot keep up.
// Then what the method trades for it, from the last look at the state: the density error and
// Mach (the gas, the liquid) or Froude (shallow water), and with stiffness = realtime the k it
// chose. The lines are there from step 0 (as "-") so that the panel's layout does not move when
// the first step is taken.
void Window::drawRealtime() {
  const Registry& params = session_.params();
  realtimeRed_ = false;
  if (pacing_) {
    realtimeRed_ = pace_.behind(glfwGetTime());
    if (realtimeRed_) ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::Text("realtime factor %.3g (pace realtime, %g fps%s)", paceMeter_.recent(), params.number("fps"),
                realtimeRed_ ? ": cannot keep up" : "");
    if (realtimeRed_) ImGui::PopStyleColor();
  } else if (session_.steps() > 0) {
    ImGui::Text("realtime factor %.3g", session_.realtime().recent());
  } else {
    ImGui::Text("realtime factor -");
  }
  if (solverMissing_) return;
  std::string trade;
  for (const auto& [name, label] : {std::pair{"density_error", "density error"}, std::pair{"mach", "Mach"}, std::pair{"froude", "Froude"}})
    for (const auto& [column, value] : session_.lastLook().extra)
      if (column == name) trade += (trade.empty() ? "" : ", ") + format("%s %.3g", label, value);
  if (!trade.empty()) textBetweenFields(trade);
  if (!params.has("stiffness") || params.choice("stiffness") != "realtime") return;
  if (const std::string why = session_.stiffnessRefusal(); !why.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::TextWrapped("%s", why.c_str());
    ImGui::PopStyleColor();
  } else if (const StiffnessChoice* c = session_.stiffnessChoice()) {
    textBetweenFields(format("stiffness realtime: k = %.3g (%s), c = %.3g domain/s, dt = %.3g s, %d steps a frame, expected factor %.3g",
                             c->k, boundName(c->bound), c->c, c->dt, c->stepsPerFrame, c->expectedFactor));
  } else {
    textBetweenFields("stiffness realtime: measuring the step cost");
  }
}

// [listing panel-parameters]
// The chapter's own parameters, one widget each; the registry is the only copy of the values.
// An effect's switch and parameters (Param::group) are drawn by drawEffects instead.
// A pass list's GPU times, one row a pass and their total (the step's, or the picture's).
void Window::drawPassTable(const char* id, const gl::PassList& passes) {
  if (!ImGui::BeginTable(id, 2, ImGuiTableFlags_RowBg)) return;
  for (const gl::Pass& p : passes.passes()) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(p.name.c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%8.3f", p.ms);
  }
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextDisabled("total");
  ImGui::TableNextColumn();
  ImGui::Text("%8.3f", passes.totalMs());
  ImGui::EndTable();
}

void Window::drawParameters() {
  Registry& params = session_.params();
  for (Param& p : params.all())
    if (p.group.empty()) drawParameter(p);
  if (ImGui::Button("Reset to defaults")) {
    params.resetToDefaults();
    rebuildRequested_ = true;  // a clean start from the declared defaults
  }
}

// One widget, chosen by the parameter's type, with its name and tooltip.
void Window::drawParameter(Param& p) {
  Registry& params = session_.params();
  const float width = kPanelWidth * 0.5f;
  ImGui::PushID(p.name.c_str());
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetFrameHeight();
  widgetRects_[p.name] = {at.x, at.y, at.x + (p.type == ParamType::Bool ? h : width), at.y + h};
  ImGui::SetNextItemWidth(width);
  double value = p.value;
  bool changed = false;
  switch (p.type) {
    case ParamType::Float: {
      const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (logarithmic(p) ? ImGuiSliderFlags_Logarithmic : 0);
      changed = ImGui::SliderScalar("##v", ImGuiDataType_Double, &value, &p.min, &p.max, "%.3g", flags);
      break;
    }
    case ParamType::Int: {
      int v = int(p.value);
      const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (logarithmic(p) ? ImGuiSliderFlags_Logarithmic : 0);
      changed = ImGui::SliderInt("##v", &v, int(p.min), int(p.max), "%d", flags);
      value = v;
      break;
    }
    case ParamType::Bool: {
      bool v = p.value != 0;
      changed = ImGui::Checkbox("##v", &v);
      value = v ? 1 : 0;
      break;
    }
    case ParamType::Choice: {
      int v = int(p.value);
      changed = ImGui::Combo(
          "##v", &v,
          [](void* data, int k, const char** text) {
            *text = (*static_cast<const std::vector<std::string>*>(data))[size_t(k)].c_str();
            return true;
          },
          &p.choices, int(p.choices.size()));
      value = v;
      break;
    }
  }
  // A parameter that rebuilds is applied when the slider is let go, not at every pixel of the drag.
  const bool apply = p.rebuild ? (changed && !ImGui::IsItemActive()) || ImGui::IsItemDeactivatedAfterEdit() : changed;
  bool hovered = ImGui::IsItemHovered();
  ImGui::SameLine();
  ImGui::TextUnformatted(p.name.c_str());
  hovered |= ImGui::IsItemHovered();
  if (p.rebuild) {
    ImGui::SameLine();
    ImGui::TextColored(kAmber, "resets");
    hovered |= ImGui::IsItemHovered();
  }
  if (hovered) tooltip(p);
  if (changed) {
    const double before = p.value;
    params.setNumber(p.name, value);
    refused_ = p.rebuild || solverMissing_ ? "" : session_.refuseLive(params);
    if (!refused_.empty()) p.value = before;  // the solver could not go on with it: not applied
    refusedName_ = refused_.empty() ? "" : p.name;
  }
  if (refusedName_ == p.name) {
    ImGui::PushStyleColor(ImGuiCol_Text, kRed);
    ImGui::PushTextWrapPos(0.0f);
    ImGui::Text("not applied: %s", refused_.c_str());
    ImGui::PopTextWrapPos();
    ImGui::PopStyleColor();
  }
  if (apply && p.rebuild) rebuildRequested_ = true;
  ImGui::PopID();
}
// [/listing]

// [listing panel-effects]
// A checkbox per effect (its switch); under each running effect, its own parameters. An effect
// that runs only because another needs it shows checked and greyed: unticking it would change
// nothing while the one that needs it runs.
void Window::drawEffects() {
  Registry& params = session_.params();
  const std::vector<EffectSpec>& effects = session_.chapter().effects;
  const std::vector<std::string> running = activeEffects(effects, params);
  ImGui::TextDisabled("ticking or unticking one rebuilds the solver:");
  ImGui::TextDisabled("its passes and fields come or go, the state restarts");
  for (const EffectSpec& e : effects) {
    Param& sw = const_cast<Param&>(params.param(e.name));  // the registry is ours to change here
    const std::string by = neededBy(effects, params, e.name);
    if (by.empty()) {
      drawParameter(sw);
    } else {
      ImGui::PushID(e.name.c_str());
      const ImVec2 at = ImGui::GetCursorScreenPos();
      const float h = ImGui::GetFrameHeight();
      widgetRects_[e.name] = {at.x, at.y, at.x + h, at.y + h};
      bool on = true;
      ImGui::BeginDisabled();
      ImGui::Checkbox("##v", &on);
      ImGui::SameLine();
      ImGui::TextUnformatted(e.name.c_str());
      ImGui::EndDisabled();
      ImGui::SameLine();
      ImGui::TextColored(kAmber, "needed by %s", by.c_str());
      if (ImGui::IsItemHovered()) tooltip(sw);
      ImGui::PopID();
    }
    if (std::find(running.begin(), running.end(), e.name) == running.end()) continue;
    ImGui::Indent();
    if (!solverMissing_) ImGui::TextDisabled("its fields: %s", effectMemory(session_, e.name).c_str());
    for (Param& p : params.all())
      if (p.group == e.name) drawParameter(p);
    ImGui::Unindent();
  }
}
// [/listing]

std::vector<unsigned char> Window::readWindowPixels(int* width, int* height) {
  glfwGetFramebufferSize(glfwGetCurrentContext(), width, height);
  std::vector<unsigned char> px(size_t(*width) * size_t(*height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);  // the frame just drawn, not yet swapped
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, *width, *height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  return px;
}

int runWindow(Session& session, long maxSteps, const std::string& screenshot) {
  Window window(session);
  if (!screenshot.empty() && maxSteps < 0) maxSteps = 0;  // a screenshot of the start
  // --steps N in a window: run N steps, then pause there (Space goes on).
  if (maxSteps == 0) window.setPaused(true);
  bool shoot = false, shot = false;
  if (!screenshot.empty()) {
    // The frame is read after ImGui has drawn the panel over it, so the PNG is what is on screen.
    window.beforeSwap = [&] {
      if (!shoot) return;
      int w = 0, h = 0;
      const auto px = Window::readWindowPixels(&w, &h);
      writePng(screenshot, w, h, px);
      shot = true;
    };
  }
  while (window.frame() && !shot) {
    // At step N, or where the run went non-finite before it (the window paused there itself).
    if (maxSteps >= 0 && (session.steps() == maxSteps || !session.nonFinite().empty())) {
      window.setPaused(true);
      // The frame that reached step N drew the panel before stepping; the next one shows N in both.
      shoot = !screenshot.empty();
    }
  }
  if (shot) std::fprintf(stderr, "%s: %ld steps, wrote %s\n", session.chapter().id.c_str(), session.steps(), screenshot.c_str());
  // A screenshot run that stopped at a blow-up ends as a headless one would.
  if (shot && !session.nonFinite().empty()) {
    std::fprintf(stderr, "%s: %s\n", session.chapter().id.c_str(), session.nonFinite().c_str());
    return kExitNonFinite;
  }
  return 0;
}

}  // namespace sf::app
