// Chapter 08's smoke_3d: chapter 03's one-pass gas in 3D (the paper's §5: 64^3, 100,000 passive
// particles, fp16). The state texel (u, v, w, rho) of an n^3 field is stepped by ONE full-volume
// pass (gl/volume.h: a layered draw, shaders/08_going_3d/one_pass_3d.frag; its CPU twin in
// smoke_3d_cpu.h), chapter 03's equations in their order with 3D stencils: 7-point differences,
// the RK2 backtrace read trilinearly, walls on six faces.
//
// Effects (app/effects.h; a scene's `effects` names those it runs, the others are not built):
// smoke and temperature, passive scalars on the velocity's grid, emitted by the scene's
// [[emitter]] balls and advected; temperature also cools; buoyancy (needs both) lifts the gas.
// Passive particles (`particles`, a gl::ParticleSet of dimension 3) move RK2 through the new
// velocity, clamped to the box less half a cell, and are drawn as points when `show_particles`.
// The picture (volume_view.h): the smoke ray cast from the orbit camera and smoothed by FXAA,
// passes of their own that the panel lists under "Picture"; or a z slice through a colormap.
//
// dt = auto: safety x the smallest of the one pass's limits from the parameters alone, as in
// chapter 03: acoustic dx/c_max, viscous dx^2/(6 nu) (the 7-point Laplacian's), damping nu/c_max^2,
// and advective dx/max|u| (the state read back before each step). The step's passes are listed at buildStep() in smoke_3d.cpp, the dumps at
// fields() and the stats columns at diagnose().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/grid_solver.h"
#include "gl/field.h"
#include "gl/particles.h"
#include "gl/volume.h"
#include "smoke_3d_cpu.h"
#include "volume_view.h"

namespace going3d {

constexpr int kMaxEmitters3 = 8;     // the uniform arrays of emit_velocity_3d.frag
constexpr float kWallGap3 = 0.5f;    // cells: how near a wall a particle may come (move_3d.vert)

// The cells an emitter's ball reaches (a cell centre within radius + 0.5 of the ball's centre),
// and one more on each side: the box its emit pass draws (gl::drawVolumeBox).
sf::gl::CellBox coveredCells(const Ball& b);

// The parts of a step, in the order they run (the stage of sf::app::Effect::addPasses).
enum Stage3 : int { Sources, Forces, Flow, Transport };

// A scene's [[emitter]]: a ball (domain units) adding smoke and heat per second, holding the
// velocity at (u, v, w) where one of them is not zero.
struct Emitter3 {
  double x = 0.5, y = 0.1, z = 0.5, radius = 0.08;
  double smoke = 1, temperature = 1;  // per second, >= 0
  double u = 0, v = 0, w = 0;         // domain/s
};
// The scene: [[emitter]] tables (x, y, z, radius, smoke, temperature, u, v, w) and `fluid`
// ("smoke"). Without --scene: one emitter at the bottom centre.
std::vector<Emitter3> readEmitters(const sf::app::Scene& scene);

void declareParameters(sf::app::Registry& params);
std::vector<sf::app::EffectSpec> effectSpecs();  // smoke, temperature, buoyancy

class Smoke3D;
// A chapter 08 smoke effect: its passes (sf::app::Effect) and what it adds to the dumps, the
// stats and the picture.
class SmokeEffect3 : public sf::app::Effect {
 public:
  virtual void fields(std::vector<sf::cpu::NamedArray>& out) = 0;  // [z, y, x]
  virtual void diagnose(sf::cpu::Diagnostics& d) = 0;
  // Draws its z slice `layer` when `show` is its own, returning what it coloured by.
  virtual std::optional<sf::gl::ColormapUse> drawSlice(const std::string& show, int layer) = 0;
};

class Smoke3D final : public sf::app::GridSolver {
 public:
  explicit Smoke3D(const sf::app::Setup& setup);
  ~Smoke3D() override;

  // view = 3d: the smoke (or, without it, the temperature) ray cast from the orbit camera, the
  // particles over it; view = slice: the z slice `show` asks for, the particles seen along z.
  sf::gl::ColormapUse draw() override;
  int pictureWidth() const override;
  int pictureHeight() const override;
  void mouse(sf::app::Registry& params, const sf::app::Brush& brush) override;  // turns the camera
  sf::gl::PassList* picturePasses() override;
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  std::string mouseHelp() const override;
  std::string status() const override;
  std::string refuseLive(const sf::app::Registry& params) const override;

  // What the effects are lent, and the tests and the bench read.
  const sf::app::Registry& params() const { return params_; }
  const sf::gl::ShaderLibrary& shaders() const { return shaders_; }
  const std::vector<Emitter3>& emitters() const { return emitters_; }
  sf::gl::Precision precision() const { return precision_; }
  sf::gl::PingPong& state() { return state_; }  // (u, v, w, rho - densityOffset())
  // The density the state's fourth channel is stored less: with density_storage = difference,
  // rho0 as the solver was built (fp16 keeps the differences from it; a live change of rho0
  // moves the rest state, not the offset); 0 with whole.
  float densityOffset() const { return densityOffset_; }
  sf::gl::PingPong* scalar(const std::string& name);  // "smoke", "temperature"; nullptr when not built
  void addScalar(const std::string& name, sf::gl::PingPong& field);
  const std::vector<std::string>& effectNames() const { return effectNames_; }
  std::vector<Ball> balls(double Emitter3::*rate) const;  // the emitters in cells, with that rate

  Gas3 gas();
  void setGas(const Gas3& gas);
  density_pressure::EquationOfState equationOfState() const;
  double soundSpeed() const;  // at rest density
  sf::gl::ParticleSet* particles() { return particles_.capacity() ? &particles_ : nullptr; }
  void setParticles(const sf::cpu::Points& positions);
  void moveParticles();  // the move pass alone, with the step's dt (tests)

 private:
  void buildStep();
  void beforeStep() override;
  std::vector<sf::gl::Program*> morePrograms() override;
  double chooseDt() const;
  void emitVelocity();
  void onePass();

  sf::gl::Precision precision_;
  std::vector<Emitter3> emitters_;
  sf::gl::PingPong state_;
  float densityOffset_ = 1;
  sf::gl::ParticleSet particles_;
  // The volume the 3D view ray casts: the smoke, else the temperature; nullptr without either.
  const sf::gl::Field* pictured();

  sf::gl::Program onePass_, emitVelocity_, slice_, move_;
  std::unique_ptr<VolumeView> view_;
  double maxSpeed_ = 0;  // the fastest gas before the step (dt = auto's advective limit)
  std::vector<std::pair<std::string, sf::gl::PingPong*>> scalars_;
  std::vector<std::string> effectNames_;
  std::vector<std::unique_ptr<SmokeEffect3>> effects_;
};

std::unique_ptr<sf::app::Simulation> makeSmoke3D(const sf::app::Setup& setup);

}  // namespace going3d
