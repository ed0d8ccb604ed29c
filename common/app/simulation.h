// What a chapter gives the framework: a solver behind one small interface, and the way to make
// one from parameters. The framework does the rest (CLI, window, panel, stats, dumps, PNGs).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/pace.h"
#include "app/params.h"
#include "app/scene.h"
#include "app/stiffness.h"
#include "cpu/diagnostics.h"
#include "cpu/grid.h"
#include "gl/context.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace sf::app {

// A mouse stroke, in domain coordinates: the domain is [0, 1] across its width.
struct Brush {
  float x = 0, y = 0;    // position
  float dx = 0, dy = 0;  // motion since the last frame (for chapters that push the flow)
  bool erase = false;    // right button
  // The first brush of a stroke (the press): what it lands on may decide the whole stroke until
  // the release, as chapter 08's stone or camera does. The window sets it; false for a brush
  // made without a stroke around it.
  bool begins = false;
};

class Simulation {
 public:
  virtual ~Simulation() = default;

  virtual void step() = 0;           // advance one time step: passes().run() and bookkeeping
  virtual double dt() const = 0;     // the step just taken (or about to be), in seconds
  virtual double dx() const = 0;     // cell size, domain units
  virtual int width() const = 0;     // grid cells across
  virtual int height() const = 0;
  virtual int depth() const { return 1; }  // grid cells along z: 1 for a 2D solver

  // Draws the picture the display parameters ask for into the bound framebuffer, whose viewport
  // is set. Returns what it was coloured by (gl::drawColormap's answer, labelled with the field
  // and its unit; gl::noColormap naming the display when the picture colours by no value), so
  // that its colour bar says the same.
  virtual gl::ColormapUse draw() = 0;
  // The picture's size in cells: the grid's, unless the display shows two views side by side
  // (chapter 06's split view is twice as wide). PNGs and the window's letterbox follow it.
  virtual int pictureWidth() const { return width(); }
  virtual int pictureHeight() const { return height(); }
  virtual gl::PassList& passes() = 0;

  // Reads the state back: every field, for --dump and the tests (axes documented in each).
  virtual std::vector<cpu::NamedArray> fields() = 0;
  virtual cpu::Diagnostics diagnose() = 0;

  virtual void paint(const Brush&) {}
  // What the window does with a mouse stroke, given the parameters it may change (chapter 08's
  // orbit camera is parameters, which the stroke turns): paint(brush) unless a chapter says otherwise.
  virtual void mouse(Registry& /*params*/, const Brush& brush) { paint(brush); }
  // The passes that make the picture, where a chapter times them apart from the step's (chapter
  // 08's ray cast and FXAA): the panel lists them under "Picture", beside the step's. nullptr: none.
  virtual gl::PassList* picturePasses() { return nullptr; }
  // What the mouse does in this chapter, for the window's key help line.
  virtual std::string mouseHelp() const { return "left-drag paints, right-drag erases"; }
  // One line about the run the user should know (e.g. "one period = 1133 steps"): printed when
  // a headless run starts and shown in the window's panel. Empty when there is nothing to say.
  virtual std::string status() const { return ""; }
  // Recompiles shaders whose files changed; returns the errors ("" when all compile). The
  // programs that fail keep their last good version.
  virtual std::string reloadShaders() { return ""; }
  // Why this solver, as built, cannot go on with `params` as they now are ("" when it can): the
  // window asks after each live change (one that does not rebuild) and puts the value back when
  // there is a reason, shown in the panel; the constructor refuses the same at start-up.
  virtual std::string refuseLive(const Registry& /*params*/) const { return ""; }
  // A solver with a stiffness k says how its dt and sound speed follow k, for stiffness =
  // realtime (app/stiffness.h); the default, no dtAt, is a solver without one.
  virtual StiffnessModel stiffness() const { return {}; }
  // Storage buffers the solver holds beside its textures (a particle solver's per-particle and
  // per-cell arrays), which gl::liveFields() does not see: --describe lists them with their bytes.
  struct BufferUse {
    std::string name;
    size_t elements = 0;  // floats or ints, 4 bytes each
    size_t bytes = 0;
  };
  virtual std::vector<BufferUse> buffers() const { return {}; }
  // False for a solver that runs none of its chapter's effects (chapter 09's WCSPH, beside
  // chapter 05's liquid whose effects the chapter offers): --describe then names none of them.
  virtual bool runsChapterEffects() const { return true; }
};

// What a solver is built from.
struct Setup {
  const Registry& params;
  const gl::ShaderLibrary& shaders;
  const Scene& scene;
  std::uint64_t seed;
  const gl::ContextInfo& gl;
};

struct Chapter {
  std::string id;     // "00_hello_grid": folder name under chapters/ and shaders/
  std::string title;  // one line, for the window title and --help
  std::function<void(Registry&)> declare;
  std::function<std::unique_ptr<Simulation>(const Setup&)> create;
  std::vector<std::string> sceneSections;  // top-level scene tables the chapter reads
  // The effects it offers (app/effects.h), in the order their passes run; empty for the chapters
  // before 03. The framework declares their switches, reads a scene's `effects` list, shows them
  // in the panel and names the running ones in --describe.
  std::vector<EffectSpec> effects;
  // The scene a run without --scene loads, relative to the course folder (sourceRoot()), e.g.
  // "chapters/05_pic_flip_liquid/scenes/dam_break.toml"; empty: the solver's own initial state.
  std::string defaultScene;
  // Its small variant, run without --scene where the context is a software renderer
  // (gl::ContextInfo::softwareRenderer: llvmpipe on a machine without a GPU), so that the default
  // run shows its physics within seconds there; --full keeps the default. Same folder rule, e.g.
  // "chapters/05_pic_flip_liquid/scenes/dam_break_small.toml"; empty: the default everywhere.
  std::string smallScene;
  // A scene's `effects` list must name every effect that runs, needs included (chapter 10:
  // exactly what it names); otherwise a listed effect pulls in what it needs. Last, so that the
  // chapters' positional {id, title, ..., defaultScene, smallScene} leave it false.
  bool sceneNamesEveryNeed = false;

  // Every parameter the program has, as run() declares them: the chapter's own, then its effects'
  // switches and parameters (after, so the chapter's own come first in the panel), then the
  // window's pace (app/pace.h).
  void declareAll(Registry& params) const {
    declare(params);
    declareEffects(params, effects);
    declarePace(params);
  }
};

}  // namespace sf::app
