// Chapter 03's solver: the weakly compressible gas of chapter 02 stepped by ONE fragment pass per
// step (Guay, Colin & Egli 2011; the paper's §3.3), with the smoke, heat, buoyancy, vorticity and
// fire a scene calls for added as effects (smoke_effects.h) and nothing else built.
//
// `solver` picks how the velocity and the gas density are stepped: one-pass (one draw over the
// state texture (u, v, rho, 0), shaders/03_one_pass_smoke/one_pass.frag, its CPU twin in
// one_pass_cpu.h), split (chapter 02's passes, a density_pressure::DensityPressure built from the
// same parameters and scene) or split-jacobi (those and its `jacobi` Poisson iterations).
//
// Its step is buildStep() at the top of one_pass_smoke.cpp: its own passes and, at each Stage
// (smoke_effects.h), the running effects' passes. One-pass dt = auto is safety x the smallest of
// the acoustic, viscous and damping limits (from the parameters; one_pass_cpu.h works the damping
// limit out, the book's chapter 03 explains them) and the advective dx/max|u|, max|u| read back
// before each step (a buoyant or burning gas outruns its sound). Dumps and stats: fields() and
// diagnose() in the .cpp. The picture: show = look (the default, smoke_look.h, its passes the
// picturePasses()) or a diagnostic view of one field.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/grid_solver.h"
#include "density_pressure.h"
#include "density_pressure_cpu.h"
#include "gl/field.h"
#include "smoke_effects.h"
#include "smoke_look.h"

namespace one_pass_smoke {

using density_pressure::Grid;
using density_pressure::Velocity;

// Chapter 02's parameters (so split reads the same names) with chapter 03's defaults, and its
// own; the effects' switches and parameters are declared by the framework (Chapter::effects).
void declareParameters(sf::app::Registry& params);

enum class Solver { OnePass, Split, SplitJacobi };  // the `solver` parameter's choices
Solver solverOf(const sf::app::Registry& params);

// The scene: chapter 02's tables (bump, box, jet, taylor_green: the initial gas) and
//   [[emitter]]  x, y, radius, smoke, temperature, fuel, u, v  (struct Emitter; rates per second)
// A centre outside [0, 1]^2, a radius <= 0 or a negative rate fails at its line (exit 2). At most
// 8 emitters (emit_velocity.frag's MAX_EMITTERS). Without --scene: scenes/plume.toml's emitter.
struct SmokeScene {
  density_pressure::GasScene gas;
  std::vector<Emitter> emitters;
};
SmokeScene readSmokeScene(const sf::app::Scene& scene);

class OnePassSmoke final : public sf::app::GridSolver, public Host {
 public:
  // `effects`: the effects it may build (those switched on run); a later chapter adds its own.
  explicit OnePassSmoke(const sf::app::Setup& setup, EffectCatalogue effects = chapterEffects());
  ~OnePassSmoke() override;

  // sf::app::Simulation
  double dt() const override;  // split: chapter 02's, chosen by its "dt limits" pass; also Host::dt()
  sf::gl::ColormapUse draw() override;  // the picture `show` asks for, then what each effect draws over it
  sf::gl::PassList* picturePasses() override;  // show = look: the look's passes (smoke_look.h); otherwise none
  std::vector<sf::cpu::NamedArray> fields() override;  // "density", "u", "v", then the effects'
  sf::cpu::Diagnostics diagnose() override;
  // The effect built last is offered the stroke first; if none takes it, the core stirs the gas.
  void paint(const sf::app::Brush& brush) override;
  std::string mouseHelp() const override;
  // The one pass's three limits and its damping condition (split: chapter 02's line), the effects.
  std::string status() const override;
  // One-pass: nu = 0 with dt = auto; live, also a manual dt pushed beyond the one pass's limits.
  std::string refuseLive(const sf::app::Registry& params) const override;
  sf::app::StiffnessModel stiffness() const override;  // the one pass's three limits with k put in (split: chapter 02's)

  // Host (what the effects are lent)
  const sf::app::Registry& params() const override { return params_; }
  const sf::gl::ShaderLibrary& shaders() const override { return shaders_; }
  const std::vector<Emitter>& emitters() const override { return scene_.emitters; }
  sf::gl::PingPong& velocity() override;
  int cells() const override { return n_; }
  int scalarCells() const override { return scalarN_; }
  sf::gl::Precision precision() const override { return precision_; }
  double time() const override { return time_; }
  sf::gl::PingPong* scalar(const std::string& name) override;
  void addScalar(const std::string& name, sf::gl::PingPong& field) override;

  // For tests, the benchmark and later chapters.
  Solver solver() const { return solver_; }
  const std::vector<std::string>& effectNames() const { return effectNames_; }  // built, in order
  GasEffect* effect(const std::string& name);  // nullptr when not built
  Grid density();        // rho [y, x]
  Velocity flow();       // (u, v) [y, x]
  // Replace the gas's state (tests: a CPU-made state to compare the one pass with its twin).
  void setState(const Grid& density, const Velocity& velocity);
  density_pressure::EquationOfState equationOfState() const;
  double soundSpeed() const;    // at rest density
  size_t textureBytes() const;  // the core's fields (the effects' are in sf::gl::liveFields())
  sf::gl::Field& state();       // one-pass: the RGBA state; split: chapter 02's velocity
  density_pressure::DensityPressure* split() { return split_.get(); }  // split solvers only

 private:
  void buildStep();
  void beforeStep() override;  // one-pass: the step's dt, from the parameters (they are live) and max|u|
  std::vector<sf::gl::Program*> morePrograms() override;  // the effects' and split's
  double chooseDt() const;
  std::string refusal(const sf::app::Registry& params) const;  // what the constructor refuses too
  void measureSpeed();  // maxSpeed_ from the state (one-pass)
  // Chapter 02's passes, run as they are on split's own fields: its "dt limits" alone, or the rest.
  enum class SplitPart { DtLimits, Flow };
  void addSplit(sf::app::Step& step, SplitPart part);
  void onePass();
  sf::gl::ColormapUse drawPicture();  // the picture `show` asks for (draw() adds the effects' drawOver)

  EffectCatalogue catalogue_;
  int scalarN_;
  sf::gl::Precision precision_;
  Solver solver_;
  SmokeScene scene_;

  sf::gl::PingPong state_;  // one-pass: "state", (u, v, rho, 0)
  std::unique_ptr<density_pressure::DensityPressure> split_;
  sf::gl::Program onePass_, display_, speed_, stir_;
  std::vector<std::pair<std::string, sf::gl::PingPong*>> scalars_;
  std::vector<std::string> effectNames_;
  std::vector<std::unique_ptr<GasEffect>> effects_;
  std::unique_ptr<SmokeLook> look_;  // show = look, from the effects built
  mutable std::string showNote_;  // why the picture is not the one asked for ("" when it is)
  double maxSpeed_ = 0;           // one-pass, dt = auto: max|u| at the start of the step, for its advective limit
  bool withinLimits_ = true;      // one-pass: the last step's dt was within the limits (refuseLive)
};

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace one_pass_smoke
