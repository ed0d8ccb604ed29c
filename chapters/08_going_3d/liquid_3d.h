// Chapter 08's liquid_3d: chapter 05's PIC/FLIP liquid on a cube of n^3 cells (the paper's §5:
// 96^3, 125,000 particles, PIC/FLIP 0.5, gravity 4, a terrain and a stone). The particles are
// the liquid; each step they are splatted to the grid (Splatter3d, splat_3d.h), the grid takes
// the pressure force and gravity (one volume pass, shaders/08_going_3d/liquid3d_forces.frag, the
// walls in it), the particles take the grid's change back (Transfer3d, transfer_3d.h) and move
// RK2 through it, clamped to the box. liquid_3d_cpu.h is every pass of its own on the CPU.
//
// The step (buildStep in liquid_3d.cpp, one line a pass): dt limits, splat <method>, normalise,
// forces, blend, move, with the effects' passes at their stages (LiquidStage):
//   wall_density  rho_walls (a texture made once, no pass), the density the walls stand in for
//   obstacles     obstacle density, obstacle boundary, push out (obstacles_3d.h): the scene's
//                 [terrain] and [stone]; the mouse drags the stone in the horizontal plane
//   emitter       emit: the scene's [[emitter]] discs pour particles (the jet) until max_particles
// Without an obstacle under it, the mouse pushes the liquid (seen along z, liquid3d_push.vert).
//
// dt = auto as chapter 05's: safety x min(dx/c, dx/max(|u|, the stone's speed)), c at the
// densest liquid cell of the last splat (acousticDensity3d). Scenes: [[liquid]] boxes and balls
// (liquid_3d_cpu.h's LiquidRegion3) seeded with `particles` on a lattice; fields(), diagnose()
// say what is dumped and which stats columns there are. Until the ray caster is wired, the
// picture is a z slice of the density or the speed with the particles over it, seen along z.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/grid_solver.h"
#include "gl/field.h"
#include "gl/particles.h"
#include "liquid_3d_cpu.h"
#include "obstacles_3d.h"
#include "splat_3d.h"
#include "volume_view.h"
#include "transfer_3d.h"

namespace going3d {

// The parts of the liquid's step where its effects add passes (sf::app::Effect::addPasses).
enum LiquidStage : int { LiquidLimits, LiquidBoundaries, LiquidCorrection, LiquidEmit };

// The scene: `fluid = "liquid"`, [[liquid]] (kind = "box": x0, y0, z0, x1, y1, z1; kind =
// "ball": x, y, z, radius; u, v, w), [[emitter]] (x, y, z, radius, u, v, w, rate), [terrain],
// [stone] (obstacles_3d_cpu.h). Bad input is an sf::app::UsageError at its line (exit 2).
std::vector<LiquidRegion3> readLiquid3(const sf::app::Scene& scene);
std::vector<JetEmitter3> readJets3(const sf::app::Scene& scene);

void declareLiquidParameters(sf::app::Registry& params);
std::vector<sf::app::EffectSpec> liquidEffectSpecs();  // wall_density, obstacles, emitter

class Liquid3D final : public sf::app::GridSolver {
 public:
  explicit Liquid3D(const sf::app::Setup& setup);
  ~Liquid3D() override;

  // view = 3d: the surface ray cast from the orbit camera; slice: a z slice through a colormap.
  sf::gl::ColormapUse draw() override;
  int pictureWidth() const override;
  int pictureHeight() const override;
  void mouse(sf::app::Registry& params, const sf::app::Brush& brush) override;  // 3d: the camera; slice: paint
  sf::gl::PassList* picturePasses() override;
  std::vector<sf::cpu::NamedArray> fields() override;
  sf::cpu::Diagnostics diagnose() override;
  void paint(const sf::app::Brush& brush) override;
  std::string mouseHelp() const override;
  std::string status() const override;

  // For the tests and the bench.
  const sf::app::Registry& params() const { return params_; }
  sf::gl::ParticleSet& particles() { return particles_; }
  void setParticles(const Points& positions, const Points& velocities);  // within the buffer's capacity
  Splatter3d& splatter() { return splatter_; }
  Grid3d readGrid() const;            // the splat's grid of this step (u^n)
  Velocity3d readNewVelocity() const; // u^{n+1} of this step
  sf::gl::PingPong& velocityNew() { return velocityNew_; }
  const Volume& wallDensity() const { return wallGrid_; }  // empty without wall_density
  ObstacleField3d* obstacleField() { return obstacles_.get(); }
  float mass() const { return mass_; }
  float restDensity() const { return rho0_; }
  Forces forces() const;
  Splat3dOptions splatOptions() const;
  bool emitterFull() const { return fullAtStep_ >= 0; }
  double soundSpeed() const;  // at rho0

  // The solver's own passes, alone (tests).
  void applyForces();
  void blendGridIntoParticles();
  void moveThroughGrid();

 private:
  class WallDensityEffect;
  class ObstaclesEffect;
  class EmitterEffect;
  void buildStep();
  void beforeStep() override;
  std::vector<sf::gl::Program*> morePrograms() override;
  void limitDt();
  double chooseDt() const;
  double limitSpeed() const;

  AtomicsSupport atomics_;
  Method method_;
  std::vector<JetEmitter3> jets_;
  std::vector<double> owed_;
  std::uint64_t rng_ = 1;
  long fullAtStep_ = -1;
  float mass_ = 1, rho0_ = 1;
  double maxSpeed_ = 0, maxDensity_ = 0;
  sf::gl::ParticleSet particles_;
  Splatter3d splatter_;
  Transfer3d transfer_;
  sf::gl::PingPong velocityNew_;  // "velocity new": u^{n+1} in .xyz
  sf::gl::Field walls_;           // "wall density", when wall_density runs
  Volume wallGrid_;
  std::unique_ptr<ObstacleField3d> obstacles_;  // when obstacles runs and the scene has a shape
  // What the mouse's stroke in the 3D view holds, decided by its press (mouse()); None before any.
  enum class Stroke { None, Camera, Stone } stroke_ = Stroke::None;
  sf::gl::Program forces_, move_, push_, slice_;
  std::unique_ptr<VolumeView> view_;
  std::vector<std::string> effectNames_;
  std::vector<std::unique_ptr<sf::app::Effect>> effects_;
};

std::unique_ptr<sf::app::Simulation> makeLiquid3D(const sf::app::Setup& setup);

}  // namespace going3d
