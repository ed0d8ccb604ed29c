// The exercise system's API: what a check is, where checks are registered, and the manifest
// (exercises.toml) that names every exercise.
//
// Adding an exercise to chapter NN: put the stub at exercises/NN_name/<same path as in shaders/>,
// write its check in exercises/NN_name/checks.cpp (CMake finds that file and links it with the
// chapter's library chNN; exercises/00_hello_grid/checks.cpp is the pattern) with the harness at
// the end of this file, so that the check is its inputs, the CPU reference, a tolerance and the
// mistakes it names, nothing else; explain the task in exercises/NN_name/README.md (the idea,
// not the answer: the book links it), and add an [[exercise]] to exercises.toml with hints in
// tiers (idea, formula, code). Mark the part the learner writes with the reference's
// `// [listing NAME]` markers in the stub, so that the book shows the stub there and the
// reference behind a solution (book/filters/book.lua), and list in `covers` any other region
// that prints the answer (a CPU twin). tests/exercises then checks that the reference passes and
// the stub fails; add the wrong answers it must reject, and for each common mistake a Mistake
// (below) that the check passes to judge(), so that its report names it. An exercise that is a
// derivation (NN.3 of chapters 02-07) has the learner write its result as a GLSL function of
// one number, which a pass in exercises/NN_name/check/ evaluates at several inputs for
// judgeFormula(), with the wrong derivations as FormulaMistakes and the consequence measured.
#pragma once

#include <filesystem>
#include <functional>
#include <list>
#include <string>
#include <utility>
#include <vector>

#include "app/text.h"
#include "cpu/grid.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace sf::exercises {

// What a check found. `report` is for the learner: plain words, one line per case, saying what
// was expected and what their shader gave.
struct CheckResult {
  bool passed = false;
  std::string report;
};

// A check builds the chapter's programs from `shaders` (the learner's roots, or the reference
// ones) and compares what they compute with the chapter's CPU twin. It needs a current GL
// context. It may throw gl::ShaderError; runCheck() turns that into a failed result.
using Check = std::function<CheckResult(const gl::ShaderLibrary& shaders)>;

// Adds a check under `name` (the manifest's `check` key). Returns true so that a checks.cpp can
// register at static-initialisation time:
//   static const bool registered = sf::exercises::registerCheck("diffusion-stencil", checkStencil);
bool registerCheck(const std::string& name, Check check);
bool isRegistered(const std::string& name);
std::vector<std::string> registeredChecks();

// Runs the named check; a shader that does not compile or link fails with the compiler's
// messages (file:line of the learner's file) as the report.
CheckResult runCheck(const std::string& name, const gl::ShaderLibrary& shaders);

// One case of a check: `got` (read back from the GPU) against `expected` (the CPU twin), every
// cell within `tolerance`. `input` is the field the step started from; when given, the report
// guesses what went wrong when the guess holds for the whole grid ("unchanged input?" when every
// cell kept its value, "zero?", "wrong sign?" when every changing cell changed the other way).
// The report is one line starting with "ok" or "FAIL" and naming `what`.
CheckResult compareGrids(const std::string& what, const cpu::Grid& got, const cpu::Grid& expected, float tolerance,
                         const cpu::Grid* input = nullptr);

// A tolerance for `expected`: `relative` of its scale (its largest magnitude, at least 1).
float scaledTolerance(const cpu::Grid& expected, float relative);

// Adds one case's result to a check's: it passes only if every case did, one report line each.
void append(CheckResult& all, const CheckResult& one);

// A common mistake a check can recognise: what one step from `before` gives when it is made, and
// the words that name it for the learner ("a single Euler step, ...": what the code probably
// does, and the way out).
struct Mistake {
  std::string looksLike;
  std::function<cpu::Grid(const cpu::Grid& before)> step;
};

// For a failed case: the first of `mistakes` whose step from `before` gives `got` within
// `tolerance` in at least `share` of the cells, as a line to add to the report
// ("\n      it looks like ..."); "" when none does.
std::string nameMistake(const cpu::Grid& got, const cpu::Grid& before, const std::vector<Mistake>& mistakes,
                        float tolerance, double share = 1.0);
// The share the chapters' checks pass: a mistake is recognised when it gives the learner's
// result in 99 % of the cells (a few cells may differ by rounding, where nearest-cell reads jump
// from one cell to the next).
constexpr double kMistakeShare = 0.99;

// Values uniform in [0, 1) on an nx x ny grid, the same for a seed: every cell differs from its
// neighbours, so every wrong weight in a stencil shows.
cpu::Grid noiseGrid(int nx, int ny, unsigned seed);

// A library like `shaders`, except that the files `names` (such as "01_advection/advect.glsl")
// are the course's own: for a check whose pass also #includes another exercise's file, so that
// this exercise does not fail because that one is not solved yet. A scratch folder holding only
// those files, searched first; removed when this goes.
class WithReferenceFiles {
 public:
  WithReferenceFiles(const gl::ShaderLibrary& shaders, const std::vector<std::string>& names);
  ~WithReferenceFiles();
  WithReferenceFiles(const WithReferenceFiles&) = delete;
  WithReferenceFiles& operator=(const WithReferenceFiles&) = delete;
  const gl::ShaderLibrary& library() const { return library_; }

 private:
  std::filesystem::path root_;
  gl::ShaderLibrary library_;
};

// One [[exercise]] of exercises/exercises.toml.
struct Exercise {
  std::string id;         // "00.1": chapter, then its number within the chapter
  std::string chapter;    // "00"
  std::string title;
  std::string file;       // what the learner edits, relative to the repository root
  std::string reference;  // the real file it stands in for (shaders/...), same path below the root
  std::string check;      // the registered check's name
  std::vector<std::string> covers;  // other listing regions, "path#region", that hold the answer (the book hides them)
  std::vector<std::string> hints;  // tiers, each giving away more: the idea, the formula, the code
  std::string expected;   // one line: what a solution does
};

// Reads the manifest; throws app::UsageError "file:line:column: reason" when it is malformed.
std::vector<Exercise> loadManifest(const std::filesystem::path& file);
// exercises/exercises.toml of the source tree (sf::sourceRoot()).
std::filesystem::path manifestPath();

// The library ./course check runs exercise `x`'s check with: the learner's (`learner`), except
// that the file of every other exercise of `all` is the course's own. So an exercise is judged
// by its own file alone: a later chapter's pass that #includes an earlier exercise's file (the
// 3D splat weighs by chapter 04's kernel) does not fail because that one is not solved yet.
WithReferenceFiles judgedAlone(const Exercise& x, const std::vector<Exercise>& all, const gl::ShaderLibrary& learner);

// ---- The harness: what a chapter's checks are written with ---------------------------------
//
// A case of a check reads top to bottom: the inputs go up, the chapter's pass runs, the result
// comes back and is judged against the CPU reference, naming the mistake when one fits:
//   const Components got = Draw(pass).input("u_surface", {&s}).set("u_dx", dx).read(nx, ny, 2);
//   append(all, judge("the force, x component", got[0], expected.u, tolerance, mistakes));

using app::format;  // report lines: format("phi %dx%d", nx, ny)

// `mistakes`, or none when `got` is `before` within `tolerance`: a result that is its input is
// named by compareGrids already ("unchanged input?"), and a mistake close to no change must not
// claim it.
std::vector<Mistake> unlessUnchanged(const std::vector<Mistake>& mistakes, const cpu::Grid& got, const cpu::Grid& before,
                                     float tolerance);

// A result with several components a cell (a vector: the force's x and y, phi and its
// gradient), one grid each.
using Components = std::vector<cpu::Grid>;

// A float texture holding `channels` (grids of one size, one a channel; three make a
// four-channel field, as float RGB is not always renderable), for a pass to read.
gl::Field upload(const std::vector<const cpu::Grid*>& channels, const std::string& name = "");

// One draw of a full-screen fragment pass: its inputs bound to texture units 0, 1, ... in the
// order given, its uniforms, then its target. The pass is `use`d by every call.
class Draw {
 public:
  explicit Draw(const gl::Program& pass) : pass_(pass) {}
  // The sampler named `sampler` reads `field` (which must outlive the draw), or `channels`
  // uploaded for this draw.
  Draw& input(const char* sampler, const gl::Field& field);
  Draw& input(const char* sampler, const std::vector<const cpu::Grid*>& channels);
  template <class... Values>
  Draw& set(const char* uniform, Values... values) {
    pass_.use();
    pass_.set(uniform, values...);
    return *this;
  }
  // Draws into `target` (a field of the caller's: a ping-pong's write side).
  void into(gl::Field& target);
  // Draws into a fresh float target of nx x ny texels and reads all its `channels` back.
  Components read(int nx, int ny, int channels);

 private:
  const gl::Program& pass_;
  std::vector<std::pair<const char*, const gl::Field*>> inputs_;
  std::list<gl::Field> uploaded_;  // a list: the inputs point into it
};

// `got` with NaN and both infinities as one large number (1e30), so that a mistake that divides
// by zero, made finite the same way, can be recognised.
cpu::Grid finite(const cpu::Grid& got);

// One case: compareGrids, and for a failure the first of `mistakes` that gives `got` (made
// finite) in `share` of the cells. `before`, when given, is the field the step started from:
// compareGrids guesses from it, and each mistake's step starts from it.
CheckResult judge(const std::string& what, const cpu::Grid& got, const cpu::Grid& expected, float tolerance,
                  const std::vector<Mistake>& mistakes = {}, const cpu::Grid* before = nullptr,
                  double share = kMistakeShare);

// A mistake made in a result of several components: what it gives, computed only when needed,
// in the components it is about (`which`; empty: all of them), so that a mistake in phi is
// recognised whatever the gradient does.
struct ComponentMistake {
  std::string looksLike;
  std::function<Components()> gives;
  std::vector<int> which = {};
};

// Each component of `got` against `expected`, one report line each ("what, names[c]"); for a
// failure, the first mistake that gives the learner's answer (made finite) in every component
// it is about, in 99 % of the cells, named under the last line.
CheckResult judgeComponents(const std::string& what, const std::vector<std::string>& names, const Components& got,
                            const Components& expected, float tolerance, const std::vector<ComponentMistake>& mistakes);

// A check's cases as one result: it passes only if every case did; `note`, when given, is the
// report's first line.
CheckResult combine(const std::vector<CheckResult>& cases, const std::string& note = "");

// ---- Answers that are a derivation's result ----------------------------------------------
//
// Some exercises ask for a number the learner derives (the largest stable step, the share that
// halves a noise), written as a GLSL function of one input so that no single constant passes.
// A check pass (check/, a fragment an input) writes the function's value at each input; the
// check compares it with the right formula and names the wrong derivations that give it.

// The pass `pass` run once per input: the inputs uploaded as a row texture `u_inputs`, one
// input a texel, and the pass's one output channel read back.
std::vector<float> evaluateAt(const gl::Program& pass, const std::vector<float>& inputs);

// A wrong derivation: the formula it gives, as a function of the input.
struct FormulaMistake {
  std::string looksLike;
  std::function<double(double)> gives;
};

// One report line per input ("what(input) = yours, expected right"), each within `relative` of
// the right value; for a failure, the first mistake that gives every answer within the same
// tolerance, or a note that the answer does not change with the input when it does not.
CheckResult judgeFormula(const std::string& what, const std::vector<float>& inputs, const std::vector<float>& got,
                         const std::function<double(double)>& right, double relative,
                         const std::vector<FormulaMistake>& mistakes);

// What the learner's answers do, measured: for each input whose answer `applies` to it, the item
// `measure(input, answer)`, all of them after `intro` (which may hold "\n      " to wrap) as
// report lines to add under the answers; "" when none applies.
std::string measuredItems(const std::string& intro, const std::vector<float>& inputs, const std::vector<float>& got,
                          const std::function<bool(float answer)>& applies,
                          const std::function<std::string(float input, float answer)>& measure);

// A library like `shaders` with the check's own passes (exercises/<folder>/check/, such as
// "06_shallow_water") in front: passes that run one of the learner's functions at every texel,
// #including the learner's file through `shaders`.
gl::ShaderLibrary withCheckPasses(const gl::ShaderLibrary& shaders, const std::string& folder);

}  // namespace sf::exercises
