// Chapter 03's effects and what the solver lends them. The solver (one_pass_smoke.h) owns the
// flow: the velocity and the gas density, stepped by the one pass or by chapter 02's split passes.
// Everything else a scene may call for is an effect (common/app/effects.h): a unit that makes its
// own fields and programs when built and adds its own passes at the stages below.
//
// The effects, in the order they are listed and built (a need comes before what needs it):
//   smoke        soot density, a passive scalar on the finer smoke grid: advected, emitted
//   temperature  heat above ambient, a passive scalar on the smoke grid: advected, emitted, cooling
//   buoyancy     f = (beta (T - T_amb) - alpha s) up (Fedkiw, Stam & Jensen 2001); needs both
//   vorticity    vorticity confinement (FSJ01): a curl pass and a force pass
//   fire         fuel, a third scalar, burning into heat and soot; needs smoke and temperature
//   emitters     the [[emitter]]s' push: the velocity held at their (u, v) in their disks (the
//                smoke, heat and fuel they give are those effects' own emit passes)
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/params.h"
#include "cpu/diagnostics.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace one_pass_smoke {

// The parts of a step, in the order they run (the stage of sf::app::Effect::addPasses).
enum Stage : int {
  Sources,     // emitters put smoke, heat and fuel into the fields
  Inflow,      // emitters: the velocity held in their disks (after split's dt limits)
  Reactions,   // fire: fuel burns into heat and soot
  Forces,      // buoyancy, vorticity confinement: u += dt f
  Flow,        // the solver's own step (one pass, or chapter 02's split passes)
  Boundaries,  // what the new velocity must obey inside the domain (chapter 07's obstacles)
  Transport,   // the passive scalars advected by the new velocity
  kStages
};

// An emitter of the scene ([[emitter]]): a disk that adds, per second, these amounts to the
// fields that exist, and holds the velocity at (u, v) where u or v is not zero.
struct Emitter {
  double x = 0.5, y = 0.1, radius = 0.05;
  double smoke = 1, temperature = 1, fuel = 0;  // per second, >= 0
  double u = 0, v = 0;                          // domain/s
};
// The most emitters a scene may have: the uniform arrays of emit.frag and emit_velocity.frag
// (readSmokeScene refuses more).
constexpr int kMaxEmitters = 8;

// What the solver lends its effects, while they are built and while they run.
class Host {
 public:
  virtual ~Host() = default;
  virtual const sf::app::Registry& params() const = 0;
  virtual const sf::gl::ShaderLibrary& shaders() const = 0;
  virtual const std::vector<Emitter>& emitters() const = 0;
  // The velocity, .xy = (u, v) in domain/s on the velocity grid. One pass: the state texture
  // (u, v, rho, 0), so a force pass must write .zw back unchanged; split: chapter 02's velocity.
  virtual sf::gl::PingPong& velocity() = 0;
  virtual int cells() const = 0;        // velocity grid cells across (the domain is [0, 1]^2)
  virtual int scalarCells() const = 0;  // smoke grid cells across: at least cells()
  virtual sf::gl::Precision precision() const = 0;
  virtual double dt() const = 0;        // of the step being taken
  virtual double time() const = 0;      // at the start of the step being taken, s
  // The passive scalars the effects made, by name ("smoke", "temperature", "fuel"), so that one
  // effect reads or writes another's; nullptr when none of that name was built.
  virtual sf::gl::PingPong* scalar(const std::string& name) = 0;
  virtual void addScalar(const std::string& name, sf::gl::PingPong& field) = 0;
};

// A chapter 03 effect: what it makes and its passes (sf::app::Effect), and what it adds to the
// readbacks, the stats and the picture.
class GasEffect : public sf::app::Effect {
 public:
  // Its fields for --dump and the tests ([y, x], float32), appended to `out`.
  virtual void fields(std::vector<sf::cpu::NamedArray>& out) { (void)out; }
  // Its stats columns (Diagnostics::extra), appended.
  virtual void diagnose(sf::cpu::Diagnostics& d) { (void)d; }
  // Draws `show` (the parameter's value) into the bound framebuffer if it is this effect's
  // picture, and returns what it coloured by (nothing when the picture is not its own).
  virtual std::optional<sf::gl::ColormapUse> draw(const std::string& show) { (void)show; return std::nullopt; }
  // Draws over the picture, whatever it shows (an obstacle's outline), blended.
  virtual void drawOver() {}
};

// The effects the chapter offers, in order (for sf::app::Chapter::effects).
std::vector<sf::app::EffectSpec> effectSpecs();
// Builds the effect `name` (one of effectSpecs()) into the solver that `host` describes.
std::unique_ptr<GasEffect> makeEffect(const std::string& name, Host& host);

// The effects a solver is built with: their specs, in order, and how to make each. A later
// chapter passes chapter 03's with its own added (chapter 07: "obstacles").
struct EffectCatalogue {
  std::vector<sf::app::EffectSpec> specs;
  std::function<std::unique_ptr<GasEffect>(const std::string&, Host&)> make;
};
EffectCatalogue chapterEffects();  // chapter 03's own: effectSpecs(), makeEffect

}  // namespace one_pass_smoke
