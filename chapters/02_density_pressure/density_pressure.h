// Chapter 02's solver: a weakly compressible gas in a closed box, on the GPU. The pressure is not
// solved for: an equation of state gives it from the density (the paper's §3.1-3.2), and a few
// Jacobi iterations of a Poisson projection can follow it (§3.3's remedy: the effect
// `projection`, off by default, with its `jacobi` iterations).
//
// Its step is buildStep() at the top of density_pressure.cpp, a pass a line; the discretisation
// of each pass is written out in density_pressure_cpu.h beside its CPU twin. Only the passes and
// fields the parameters and effects call for are built (--describe lists them, each effect's
// pass marked with its name). The scenes it reads are in gas_scene.h; the dumps and stats
// columns are documented at fields() and diagnose() in the .cpp. Live, a change that would take
// a manual dt the gas ran within its limits beyond one is refused (refuseLive).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/grid_solver.h"
#include "density_pressure_cpu.h"
#include "gas_scene.h"
#include "gl/field.h"

namespace density_pressure {

// The chapter's parameters, as chapter 03's split solvers and the benchmark build the solver:
// with `jacobi` (0..200, 0: no projection), which runs the projection where the registry has no
// effect switch. The chapter's own program declares them without it, and the projection as an
// effect (effects(): its switch, and its own `jacobi`, 1..200).
void declareParameters(sf::app::Registry& params);

// Its effects (app/effects.h): projection, divergence + jacobi + project after the walls, with
// the fields "divergence" and "phi"; off by default. Its parameter: jacobi (iterations, >= 1).
std::vector<sf::app::EffectSpec> effects();
enum Stage : int { Projection };  // where the effects add their passes: after the walls

// The Jacobi projection on the GPU as a part other solvers hold too (chapter 05 projects its
// liquid's u^{n+1} with it): the fields "divergence" and "phi" (ping-pong), n x n at `precision`,
// the divergence, jacobi and project programs, and their three passes (the CPU twins: divergence,
// jacobiStep, subtractGradient of density_pressure_cpu.h).
class JacobiProjection {
 public:
  JacobiProjection() = default;
  JacobiProjection(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision precision, int iterations);
  // Adds "divergence" (D u of `velocity`), "jacobi" (phi from 0, all the iterations timed as one
  // pass) and "project" (u - G phi, written back into `velocity`).
  void addPasses(sf::gl::PassList& passes, sf::gl::PingPong& velocity, float dx);
  sf::gl::Field& divergence() { return divergence_; }
  sf::gl::Field& phi() { return phi_.read(); }
  size_t bytes() const { return divergence_.bytes() + 2 * phi_.read().bytes(); }
  std::vector<sf::gl::Program*> programs() { return {&divergencePass_, &jacobiPass_, &project_}; }

 private:
  int iterations_ = 0;
  sf::gl::Field divergence_;
  sf::gl::PingPong phi_;
  sf::gl::Program divergencePass_, jacobiPass_, project_;
};

class DensityPressure final : public sf::app::GridSolver {
 public:
  // With the effects the registry switches on (effects(); without their switches, as
  // declareParameters declares it: the projection where jacobi > 0).
  explicit DensityPressure(const sf::app::Setup& setup);
  // With exactly `running` of effects() (chapter 03's split solvers choose theirs by `solver`).
  DensityPressure(const sf::app::Setup& setup, std::vector<std::string> running);
  ~DensityPressure() override;

  sf::gl::ColormapUse draw() override;
  // "density", "pressure", "u", "v" (domain/s), "divergence" (D u, the projection's), [y, x].
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;  // drag pushes the gas (stir)
  std::string mouseHelp() const override { return "left-drag pushes the gas, right-drag stills it"; }
  // The sound speed, the three dt limits, which binds and the dt taken (or by how much a manual
  // dt exceeds a limit).
  std::string status() const override;
  // stiffness = realtime: dt = auto's rule with k put in; manual timestep refused.
  sf::app::StiffnessModel stiffness() const override;
  // Live: a change that takes a manual dt the gas ran within its acoustic, advective and viscous
  // limits beyond one of them (k, gamma or nu raised, dt itself); a run started beyond is not.
  std::string refuseLive(const sf::app::Registry& params) const override;

  // For tests, the benchmark and chapter 03.
  sf::gl::Field& velocity() { return velocity_.read(); }
  sf::gl::PingPong& velocityPair() { return velocity_; }  // chapter 03 lends it to its effects
  sf::gl::Field& density() { return density_.read(); }
  sf::gl::Field& pressureField() { return pressure_; }
  sf::gl::Field& divergenceField() { return projection_->divergence(); }  // with the projection only
  sf::gl::Field& phi() { return projection_->phi(); }                     // with the projection only
  const std::vector<std::string>& effectNames() const { return effectNames_; }  // built, in order
  EquationOfState equationOfState() const;  // as the parameters say now
  double soundSpeed() const { return density_pressure::soundSpeed(equationOfState()); }
  // The limits for the state now (max|u| and max rho as measured at the start of the last step,
  // or now before the first step).
  TimeStepLimits limits() const;
  TimeStepLimits limitsWith(const sf::app::Registry& params) const;  // the same state, other parameters
  double fastestSoundSpeed() const { return soundSpeedAt(equationOfState(), maxDensity_); }
  const GasScene& scene() const { return scene_; }
  size_t textureBytes() const;  // GPU memory of the fields allocated
  // Replace the state (tests: a CPU-made state to compare a pass with its twin).
  void setState(const Grid& density, const Velocity& velocity);

 private:
  class ProjectionEffect;  // density_pressure.cpp
  void buildStep();
  std::vector<sf::gl::Program*> morePrograms() override;  // the effects'
  double chooseDt() const;  // auto: safety x the smallest limit; manual: the dt parameter
  void measureLimits();     // maxSpeed_, maxDensity_ from the fields
  // The passes, in the step's order (density_pressure_cpu.h has each one's CPU twin).
  void limitDt();
  void carryVelocity(const sf::gl::Field& what, sf::gl::Field& out, float h);  // u.grad(u), one step
  float cellsPerStep() const { return float(stepDt_) / float(dx()); }
  void advectVelocity();
  void correctVelocity();
  void transportDensity();
  void continuity();
  void equationOfStatePass();
  void pressureGradient();
  void viscosity();
  void holdJets();
  void walls();

  VelocityScheme scheme_;
  Continuity continuityForm_;
  GasScene scene_;
  double maxSpeed_ = 0;    // max|u| at the start of the step
  double maxDensity_ = 0;  // max rho at the start of the step
  bool withinLimits_ = true;  // the last step's dt was within every limit (refuseLive)

  sf::gl::PingPong velocity_, density_;  // "velocity" (2 channels), "density"
  sf::gl::Field pressure_;
  sf::gl::Field forward_, backward_;  // MacCormack only: "velocity forward", "velocity backward"
  sf::gl::Field transported_;         // continuity = advective only: rho*, "density transported"
  sf::gl::Program advect_, transport_, correct_, continuity_, stateEquation_, gradient_, viscosity_, jet_, walls_,
      stir_, display_;
  std::vector<std::string> effectNames_;
  std::vector<std::unique_ptr<sf::app::Effect>> effects_;
  JacobiProjection* projection_ = nullptr;  // the projection effect's, while it runs
};

// The mouse's stir (stir.frag, built into `stir`) on a velocity pair, brush_radius and stir_gain
// from `params`; the pass keeps .zw, so chapter 03 stirs its (u, v, rho, 0) state with it too.
void stirVelocity(const sf::gl::Program& stir, sf::gl::PingPong& velocity, const sf::app::Brush& brush,
                  const sf::app::Registry& params);

// Chapter 02's walls pass (walls.frag, built into `walls`) on a velocity pair: the normal component
// zero in the edge cells. Chapters 05 and 06 close their grids with it too.
void applyWalls(const sf::gl::Program& walls, sf::gl::PingPong& velocity);

// The MacCormack correction of a velocity pair (velocity_maccormack.frag, built into `correct`),
// from its forward and backward semi-Lagrangian steps, h = dt / dx; chapter 06's eulerian water
// corrects its velocity with it too.
void correctMacCormack(const sf::gl::Program& correct, sf::gl::PingPong& velocity, const sf::gl::Field& forward,
                       const sf::gl::Field& backward, float h, bool limiter);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace density_pressure
