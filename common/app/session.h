// One run of a chapter program: its parameters, scene, shaders, context and the solver built
// from them. The headless loop, the window loop and the tests all drive a Session.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/picture.h"
#include "app/realtime.h"
#include "app/simulation.h"
#include "app/stiffness.h"

namespace sf::app {

// The parameters a scene sets, in the order a run applies them: into `params` (the declared
// defaults) the scene's `effects` list, then a check of its sections, its [params], then each of
// `sets` (--set name=value). Throws UsageError for bad input, at the scene's line.
void applyScene(const Chapter& chapter, const Scene& scene, Registry& params, const std::vector<std::string>& sets);

struct PngOptions {
  bool colorbar = false;
  bool cropped = false;
  DomainRect crop;  // when cropped; checked against the domain by checkPngOptions
};

class Session {
 public:
  Session(const Chapter& chapter, Registry& params, Scene scene, gl::ShaderLibrary shaders,
          std::uint64_t seed, gl::Context& context);

  const Chapter& chapter() const { return chapter_; }
  Registry& params() { return params_; }
  const Scene& scene() const { return scene_; }
  const gl::ShaderLibrary& shaders() const { return shaders_; }
  gl::Context& context() { return context_; }
  Simulation& sim() { return *sim_; }

  // A new solver from the current parameters and the scene: back to step 0.
  void rebuild();

  // Hot reload of the scene file (the window asks twice a second, as for shaders): whether its
  // time stamp changed since it was read; and reading it again as the run did at its start
  // (applyScene from the declared defaults, with the command line's --set values given by
  // setSceneSets) to rebuild the solver from it, back to step 0. On an error the running scene
  // and parameters stay, and the error is returned ("" when the new scene runs): a file that does
  // not read leaves the solver running as it was; a solver that does not build from it is built
  // again from the last good scene.
  bool sceneFileChanged() const;
  std::string reloadScene();
  // The last reload's error, "scene file: ..." (kept until a reload succeeds; "" when none failed).
  const std::string& sceneError() const { return sceneError_; }
  void setSceneSets(std::vector<std::string> sets) { sceneSets_ = std::move(sets); }
  void step();  // one step; the pass timings are collected without stalling
  long steps() const { return steps_; }
  double time() const { return time_; }
  // Simulated seconds per wall second of stepping (the stats' realtime_factor: overall(); the
  // window's: recent()). Only the steps count, not the pictures or the read-backs between them.
  const RealtimeMeter& realtime() const { return realtime_; }

  // stiffness = realtime (app/stiffness.h): after a step, when its StiffnessClock says a choice
  // is due, the session asks the solver's StiffnessModel (its speed scale raised to the last
  // look's max|u|), chooses k from the mean step cost and the budget 1/fps, and sets the
  // parameter k, which the solver reads at its next step. The last choice (none while stiffness
  // is manual, before the first, or while refused); and why it is refused ("" when it is not).
  const StiffnessChoice* stiffnessChoice() const { return chosen_ ? &*chosen_ : nullptr; }
  std::string stiffnessRefusal() const;
  // Why the solver, as built, cannot go on with `params` as they are now ("" when it can): the
  // solver's own refuseLive, then the stiffness's refusal. The window asks after a live change.
  std::string refuseLive(const Registry& params) const;
  // The last diagnostics the watch or a stats row read back (the panel's density error and Mach).
  const cpu::Diagnostics& lastLook() const { return lastLook_; }

  // The current frame as 8-bit RGBA (rows bottom-up), `scale` screen pixels per cell; `used`, when
  // given, gets what the picture was coloured by (Simulation::draw).
  std::vector<std::uint8_t> renderPixels(int scale, int* width, int* height, gl::ColormapUse* used = nullptr);
  // The current frame as a PNG; `options` can crop it to part of the domain and add a colour
  // bar (the colormap and range the chapter drew with, drawn by lib/display.frag itself).
  void writePng(const std::string& path, int scale, const PngOptions& options = {});
  // Throws UsageError when the options do not fit this solver (a crop outside the domain, a
  // colour bar for a display that colours by no value: it draws the picture once to know).
  void checkPngOptions(const PngOptions& options, int scale);
  // The colour bar of a picture coloured as `used` says: lib/display.frag's output for a ramp of
  // `columns` values from min to max, drawn into the bound framebuffer (the PNG's bar, the
  // window's); what its text says, for a picture `pictureWidth` pixels across; and why a picture
  // coloured by no value has none.
  void drawColorbarRamp(const gl::ColormapUse& used, int columns);
  static ColorbarLegend legendOf(const gl::ColormapUse& used, int pictureWidth);
  static std::string noColorbar(const gl::ColormapUse& used);
  // A PNG scale that makes small grids at least 512 pixels across.
  int defaultScale() const;

  // One stats row (and the header, from the same names, so they cannot disagree). A row also
  // watches the state (below): it has just read it back.
  std::string statsHeader();
  std::string statsRow();

  // Watching for a blow-up. watch() looks at the state (the solver's diagnostics, a read-back)
  // after a step, and says once, at the first step it finds a non-finite value, which fields hold
  // how many: nonFinite() is that message from then on ("" while the run is finite). A look
  // costs a read-back, so watch() looks every step while that costs less than a twentieth of a
  // step, and every K-th step otherwise (K at most kLookAtLeastEvery); the message then says the
  // last step found finite.
  // watch(true) looks whatever the spacing (a run's last step: it must not end non-finite
  // unsaid). Returns true at the step it first finds one.
  bool watch(bool now = false);
  const std::string& nonFinite() const { return nonFinite_; }

  // The fields the solver made while it was built and still holds (gl::liveFields() made
  // between the start and the end of its construction), in the order it made them. Display
  // textures made later (the colour bar's ramp) are not among them.
  std::vector<gl::LiveField> solverFields() const;
  // What --describe prints: the pass list in order (each with the effect that added it and its
  // read budget, gl::Reads, where it declares one), the solver's fields (name, size, format,
  // bytes) and their total.
  std::string describe() const;

 private:
  const Chapter& chapter_;
  Registry& params_;
  Scene scene_;
  gl::ShaderLibrary shaders_;
  std::uint64_t seed_;
  gl::Context& context_;
  std::unique_ptr<Simulation> sim_;
  bool note(const cpu::Diagnostics& d);  // the watch, on diagnostics just computed
  long steps_ = 0;
  double time_ = 0;
  double mass0_ = 0;
  std::string nonFinite_;
  long finiteAt_ = 0;       // the last step the watch found finite
  long lookEvery_ = 1;      // steps between the watch's looks
  static constexpr long kLookAtLeastEvery = 32;
  double stepSeconds_ = 0;  // the wall time of the last step
  RealtimeMeter realtime_;
  void chooseStiffnessIfDue();
  StiffnessClock stiffnessClock_;
  std::optional<StiffnessChoice> chosen_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  cpu::Diagnostics lastLook_;
  std::uint64_t firstSolverField_ = 0, lastSolverField_ = 0;  // serials of the fields the build made
  std::unique_ptr<gl::Program> colorbarDisplay_;  // lib/display.frag for colour bars, made when first needed
  std::unique_ptr<gl::Field> colorbarRamp_;       // the bar's values, one texel a column
  std::vector<std::string> sceneSets_;             // the --set values, applied again on a reload
  std::string sceneError_;
  std::filesystem::file_time_type sceneTime_{};    // the scene file's time stamp when it was read
  std::filesystem::file_time_type sceneTimeNow() const;
};

// The whole chapter program: parses the command line (DESIGN §4), then runs headless or in a
// window. Returns the process exit code (2 for bad input).
int run(int argc, char** argv, const Chapter& chapter);

// The window loop (window.cpp): the ImGui panel over the running solver. With maxSteps >= 0
// the solver pauses once it has taken that many steps. With a screenshot path, the frame after
// that (panel and field both showing step maxSteps; step 0 when maxSteps < 0) is written as a
// PNG of the whole window, and the loop ends.
int runWindow(Session& session, long maxSteps = -1, const std::string& screenshot = "");

}  // namespace sf::app
