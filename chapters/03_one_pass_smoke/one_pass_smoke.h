// Chapter 03's solver: the weakly compressible gas of chapter 02 stepped by ONE fragment pass per
// step (Guay, Colin & Egli 2011; the paper's §3.3), with the smoke, heat, buoyancy, vorticity and
// fire a scene calls for added as effects (smoke_effects.h) and nothing else built.
//
// The flow. `solver` picks how the velocity and the gas density are stepped (the Flow stage):
//   one-pass      one draw over the state texture (u, v, rho, 0) (shaders/03_one_pass_smoke/
//                 one_pass.frag): centred differences of u, v, rho from the four neighbours
//                 with chapter 02's wall mirror; the state fetched semi-Lagrangian at x - dt u
//                 (chapter 01's backtrace; read bilinear, or with state_fetch = cubic by the
//                 Catmull-Rom cubic limited to bilinear's four cells); rho -= dt (u.grad rho + rho div u), u.grad rho by
//                 that fetch (density_transport = semi-lagrangian, the default) or by centred
//                 differences (= centred, GCE11 as written, unstable for a fast plume) [clamped
//                 to [0.5, 3] rho0 with density_clamp]; u += dt (nu lap u - grad P / rho), P chapter 02's
//                 equation of state; the normal velocity of the edge cells zeroed. Everything on
//                 the right-hand sides reads the step's input (rho in 1/rho is the new one).
//   split         chapter 02's passes (a density_pressure::DensityPressure built from the same
//                 parameters and scene), jacobi = 0.
//   split-jacobi  the same with its `jacobi` Poisson iterations (jacobi >= 1).
//   The rule for `jacobi`: it counts for split-jacobi only; jacobi > 0 with one-pass or split,
//   or jacobi = 0 with split-jacobi, is refused (UsageError, exit 2, saying which solver to pick).
//
// The pass list, stage by stage (smoke_effects.h's Stage; each running effect adds its own):
//   Sources    split: chapter 02's "dt limits" (the step's dt, which the sources and forces use);
//              "emitters: velocity" (the core's, only when an emitter has u or v): the velocity
//              held at (u, v) in the emitter's disk; then the effects' emitters
//   Reactions  fire
//   Forces     buoyancy, vorticity confinement
//   Flow       "one pass" | chapter 02's other passes ("advect velocity", ...)
//   Boundaries none of chapter 03's: a later chapter's effect (07: the obstacles' boundary)
//   Transport  the passive scalars carried by the new velocity
// With no effects and no moving emitter, one-pass's list is the single entry "one pass" and a
// step is exactly one draw.
//
// The time step (timestep = auto | manual, chapter 02's parameters). One-pass reads nothing
// back: dt = safety x the smallest of three limits that depend on the parameters alone,
//   acoustic  dx / c_max             (c_max the sound speed at 3 rho0, the clamp's top, for gamma > 1)
//   viscous   dx^2 / (4 nu)          (the five-point Laplacian's explicit limit)
//   damping   nu / c_max^2           every right-hand side reads the old state, so the sound
//                                    wave is stepped by forward Euler, which amplifies each
//                                    mode by |G|^2 = 1 + (c dt k)^2 - ...; the viscosity must
//                                    take away at least as much: nu dt k^2 >= (c dt k)^2,
//                                    i.e. nu dt/dx^2 >= (c dt/dx)^2 (one_pass_cpu.h works it out).
// There is no advective limit (the fetch is semi-Lagrangian, and reading max|u| back each step
// would cost what the one pass saves), but the flow still bounds the step: the pressure and
// divergence are taken where the cell is while the fetch brings u from upstream, and that
// mismatch grows waves once the gas moves a good part of a cell a step. Measured at 256^2 with
// safety 0.8 (c dt/dx = 0.39): the default plume (emitter temperature 1/s) stayed bounded for
// 300 steps (max|u| 0.28 domain/s, 0.34 cells a step), and at 128^2 for 1000 (max|u| 0.42,
// 0.26 cells a step); an emitter twice as hot blew up near step 220 (max|u| 0.33 -> 50) with
// vorticity confinement on, not with it off. Hence the default safety 0.5 (c dt/dx = 0.24), at
// which buoyancy_beta = 2 and 4 stay bounded for 400 steps (max|u| 0.50 and 0.71). With density_transport =
// centred, u.grad rho also grows at (|u| dt/dx)^2 a step. Split with auto takes chapter 02's dt
// (its "dt limits" pass reads max|u| back). status() gives the acoustic Courant number c dt/dx.
//
// Fields (FieldSpec::name) of the core: one-pass "state" (RGBA, ping-pong); split: chapter 02's.
// The effects add theirs (smoke_effects.h). Dumps (--dump, [y, x], float32): "density", "u", "v",
// then each effect's. Stats (Diagnostics::extra): sound_speed, courant_acoustic (c dt/dx),
// viscous_number (nu dt/dx^2), density_min, density_max (units of rho0), enstrophy
// (sum 1/2 w^2 dx^2, w the centred curl), then each effect's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/simulation.h"
#include "density_pressure.h"
#include "density_pressure_cpu.h"
#include "gl/field.h"
#include "smoke_effects.h"

namespace one_pass_smoke {

using density_pressure::Grid;
using density_pressure::Velocity;

// Chapter 02's parameters (so split reads the same names), with chapter 03's defaults, and:
//   solver (one-pass|split|split-jacobi, rebuilds), density_transport (semi-lagrangian|centred),
//   state_fetch (bilinear|cubic: how the one pass reads the state at x - dt u, live),
//   smoke_resolution (cells, rebuilds, >= resolution),
//   scalar_scheme (semi-lagrangian|maccormack|bfecc, rebuilds), scalar_limiter,
//   show (smoke|temperature|fuel|fire|curl|density|speed|u|v), display_range, speed_range,
//   brush_radius, brush_amount, stir_gain (the effects draw their pictures and declare their ranges).
// The effects' switches and parameters are declared by the framework (Chapter::effects).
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

class OnePassSmoke final : public sf::app::Simulation, public Host {
 public:
  // `effects`: the effects it may build (those switched on run); a later chapter adds its own.
  explicit OnePassSmoke(const sf::app::Setup& setup, EffectCatalogue effects = chapterEffects());
  ~OnePassSmoke() override;

  // sf::app::Simulation
  void step() override;
  double dt() const override;  // also Host::dt()
  double dx() const override { return 1.0 / n_; }
  int width() const override { return n_; }
  int height() const override { return n_; }
  void draw() override;
  sf::gl::PassList& passes() override { return passes_; }
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;
  std::string mouseHelp() const override;
  std::string status() const override;
  std::string reloadShaders() override;

  // Host (what the effects are lent)
  const sf::app::Registry& params() const override { return params_; }
  const sf::gl::ShaderLibrary& shaders() const override { return shaders_; }
  const std::vector<Emitter>& emitters() const override { return scene_.emitters; }
  sf::gl::PingPong& velocity() override;
  int cells() const override { return n_; }
  int scalarCells() const override { return scalarN_; }
  sf::gl::Precision precision() const override { return precision_; }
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
  double soundSpeed() const;  // at rest density
  double time() const override { return time_; }  // also Host::time()
  size_t textureBytes() const;  // the core's fields (the effects' are in sf::gl::liveFields())
  sf::gl::Field& state();       // one-pass: the RGBA state; split: chapter 02's velocity
  density_pressure::DensityPressure* split() { return split_.get(); }  // split solvers only

 private:
  class Core;  // the core as an effect: its Sources (split's dt, moving emitters) and Flow stages
  double chooseDt() const;
  void drawPicture();  // the picture `show` asks for (draw() adds the effects' drawOver)
  void addOnePass(sf::gl::PassList& passes);
  void addSplit(sf::gl::PassList& passes, int stage);  // Sources: its "dt limits"; Flow: the rest
  void addEmitterVelocity(sf::gl::PassList& passes);

  const sf::app::Registry& params_;
  const sf::gl::ShaderLibrary& shaders_;
  EffectCatalogue catalogue_;
  int n_, scalarN_;
  sf::gl::Precision precision_;
  Solver solver_;
  SmokeScene scene_;
  double time_ = 0;
  double stepDt_ = 0;

  sf::gl::PingPong state_;  // one-pass: (u, v, rho, 0)
  std::unique_ptr<density_pressure::DensityPressure> split_;
  sf::gl::Program onePass_, emitVelocity_, display_, speed_, stir_;
  std::vector<sf::gl::Program*> programs_;
  std::vector<std::pair<std::string, sf::gl::PingPong*>> scalars_;
  std::vector<std::string> effectNames_;
  std::vector<std::unique_ptr<GasEffect>> effects_;
  std::unique_ptr<Core> core_;
  sf::gl::PassList passes_;
  mutable std::string showNote_;  // why the picture is not the one asked for ("" when it is)
};

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace one_pass_smoke
