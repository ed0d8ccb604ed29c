// Effects: the small units a solver is assembled from (buoyancy, vorticity, fire, obstacles...).
// A chapter lists the effects it offers; a scene names the ones it calls for; the solver builds
// the passes and allocates the fields of those alone. How it works, from the learner's side:
//
//   - Each effect is switched on or off by a Bool parameter of its own name (`vorticity`), which
//     rebuilds the solver, so the panel's checkbox, --set vorticity=true and [params] all work.
//   - A scene's top-level `effects = ["smoke", "buoyancy"]` switches on exactly the effects it
//     lists and every other one off; without the key the chapter's defaults stand. [params] and
//     --set come after it, so they can still change one.
//   - An effect may need others (fire needs smoke and temperature): the effects that run are the
//     ones switched on and everything they need, in the chapter's order (activeEffects).
//   - An effect's own parameters are declared whether it is on or not (so a scene or --set that
//     names one never fails because of the effect list); Param::group names their effect, and
//     the panel shows them under its checkbox.
//
// What a built effect does is the chapter's: an Effect below makes its fields and programs when
// it is constructed, frees them when destroyed, and adds its passes at the stages of a step the
// chapter defines. The solver asks every running effect for every stage in order, so "no fire"
// means no fuel field and no combustion pass, with no `if` in the solver.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/params.h"
#include "app/scene.h"
#include "gl/pass.h"

namespace sf::app {

struct Brush;

struct EffectSpec {
  std::string name;                // as scenes, --set and the panel name it: "vorticity"
  std::string help;                // one line: what it adds and what it costs
  std::vector<std::string> needs;  // effects it cannot run without; they run with it
  bool onByDefault = false;        // without a scene's `effects` list
  // Its own parameters (declared whether it is on or off); may be empty.
  std::function<void(Registry&)> declareParameters;
  // Effects it cannot run beside (either side may say so): a scene naming both fails at the
  // second, and a --set that switches both on is refused when the solver is built.
  std::vector<std::string> conflicts = {};
};

// Declares, for each effect in order, its switch (a Bool named after it, that rebuilds, with
// Param::group "effects") and then its parameters (Param::group = its name). Throws
// std::logic_error when an effect needs one that is not in the list or comes after it.
void declareEffects(Registry& params, const std::vector<EffectSpec>& effects);

// The scene's `effects` array: its effects on, every other off. An entry that is not a string,
// or names no effect, fails at its line (file:line:column) with the list of known effects, and
// so does an entry naming an effect that conflicts with one listed before it. With
// `namesEveryNeed` (chapter 10's scenes: exactly what they name), an entry whose needs the list
// does not also name fails at its line too, rather than pulling them in. Without the key,
// nothing changes.
void applySceneEffects(const Scene& scene, const std::vector<EffectSpec>& effects, Registry& params, bool namesEveryNeed = false);

// Why the effects these parameters switch on cannot run together ("fire conflicts with ..."),
// or "" when they can: checked when a solver is built (app::Session).
std::string conflictAmong(const std::vector<EffectSpec>& effects, const Registry& params);

// The effects that run: those switched on and those they need (transitively), in list order.
std::vector<std::string> activeEffects(const std::vector<EffectSpec>& effects, const Registry& params);

// For the panel and --describe: the running effects that pulled `name` in although its switch
// is off ("buoyancy, fire"), or "" when it runs because it is switched on (or does not run).
std::string neededBy(const std::vector<EffectSpec>& effects, const Registry& params, const std::string& name);

// One effect as built into a solver. It owns what it made (fields, programs): destroying it frees
// them. `stage` is the chapter's enum of the parts of a step, as an int.
//
// Which fields are whose: the base constructor notes how many fields the process had made
// (gl::fieldsMadeSoFar) before the effect's own constructor runs, and the first Step over the
// solver's effects names each effect's fields, those made from its start to the next effect's
// start (the last's: to the Step), after it (effectThatMade). So a solver builds each effect's
// fields in its constructor, one effect after another, and its own fields before or after the
// effects, never between two of them.
class Effect {
 public:
  Effect();
  virtual ~Effect() = default;
  // Adds this effect's passes that run at `stage`, in order (most effects add at one stage only).
  virtual void addPasses(int stage, gl::PassList& passes) = 0;
  // The mouse: an effect that holds something paintable paints it (smoke, heat), and says
  // whether it took the stroke: a solver stops at the first effect that does (a dragged obstacle
  // is not also painted with smoke). Painting a field does not take it: the others paint too.
  virtual bool paint(const Brush&) { return false; }
  // Its programs, for hot reload.
  virtual std::vector<gl::Program*> programs() { return {}; }

 private:
  friend class Step;
  std::uint64_t fieldsBefore_ = 0;  // gl::fieldsMadeSoFar() when its construction began
  bool named_ = false;              // its fields named by a Step already
};

// The running effect whose construction made the field of this serial (gl::LiveField::serial),
// or "" for a field no effect made (the solver's own): --describe prints it beside each field.
std::string effectThatMade(std::uint64_t serial);

// A solver's step as its .cpp writes it, top to bottom in one function: its own passes, one line
// each, and the places where the running effects add theirs. The pass list is rebuilt from it, so
// --describe, the panel and the bench list the passes in the order the function names them, each
// with the effect that added it (Pass::by).
//
//   sf::app::Step step(passes_, effectNames_, effects_);
//   step.pass("dt limits", [this] { limitDt(); });
//   step.effects(Boundaries);   // obstacles: obstacle velocity
class Step {
 public:
  // Clears `passes`. `names[k]` is the name of `effects[k]`, the running effects in the chapter's order.
  template <class E>
  Step(gl::PassList& passes, const std::vector<std::string>& names, const std::vector<std::unique_ptr<E>>& effects)
      : passes_(passes) {
    passes_.clear();
    for (size_t k = 0; k < effects.size(); ++k) effects_.push_back({names.at(k), effects[k].get()});
    nameFields();
  }
  // A solver without effects.
  explicit Step(gl::PassList& passes) : passes_(passes) { passes_.clear(); }

  // One of the solver's own passes, here in the step, with its read budget (gl::Reads).
  Step& pass(std::string name, std::function<void()> run, gl::Reads reads = {});
  // Here each running effect adds its passes of `stage`, in the chapter's order of effects.
  Step& effects(int stage);

 private:
  struct Named {
    std::string name;
    Effect* effect;
  };
  gl::PassList& passes_;
  std::vector<Named> effects_;
  void nameFields();  // the first Step over these effects: effectThatMade for their fields
};

}  // namespace sf::app
