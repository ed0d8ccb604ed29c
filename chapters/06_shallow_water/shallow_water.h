// Chapter 06's solver: chapter 05's liquid read as the shallow-water (Saint-Venant) equations, the
// paper's §3.5, on the GPU (book/06-shallow-water.md). Seen from above, the splatted density is
// the water's height h, and the pressure gradient becomes gravity on the surface h + h_ground.
// Two variants (`solver`, a choice: each its own passes and fields): particles (the paper's: each
// carries a fixed height, which never diffuses) and eulerian (h and u fields of the grid, chapter
// 02's advection and continuity). shallow_water_cpu.h writes every pass out as its CPU twin.
//
// The step (buildStep in shallow_water.cpp, one line a pass): dt limits; splat <method>,
// normalise (particles) or the advection and continuity passes (eulerian); surface, forces, the
// effects' (Stage), walls; blend, move (particles). Effects: wall_correction (on) gives back the
// kernel's share the walls cut off, a texture made once, no pass; force (on), the user's force in
// its own pass "force". Live, a change that takes a manual dt beyond the gravity-wave limit the
// water ran within is refused (refuseLive).
// The picture: display = look (the default) smooths h for display only, displaces the mesh by
// it and shades it (Fresnel's blend of sky and ground seen through the water), in passes of its
// own (picturePasses); the diagnostic views: split (the lit mesh of h + h_ground beside the
// colormap of h), mesh, height, speed, particles.
//
// Scenes (scenes/*.toml): [ground] (ground.h), [water] level, chapter 01's [[shape]]s adding
// height (shallow_water_cpu.h: Water). Bad input exits 2 with the reason.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/grid_solver.h"
#include "gl/field.h"
#include "gl/particles.h"
#include "shallow_water_cpu.h"
#include "splatter.h"

namespace shallow_water {

void declareParameters(sf::app::Registry& params);
std::vector<sf::app::EffectSpec> effects();
enum Stage : int { Push };  // where the effects add passes: after the forces, before the walls

class ShallowWater final : public sf::app::GridSolver {
 public:
  // Throws sf::app::UsageError for bad input (above).
  explicit ShallowWater(const sf::app::Setup& setup);
  ~ShallowWater() override;

  // The step's passes; a drag's force lasts the step it was painted before.
  void step() override;
  sf::gl::ColormapUse draw() override;
  sf::gl::PassList* picturePasses() override;  // display = look, once drawn: the look's passes (the smoothing, the surface)
  int pictureWidth() const override;  // display = split: the mesh and the depth side by side, twice the grid's width
  // "height" (h as the forces saw it), "ground", "surface" (h + h_ground), "u", "v" (u^{n+1} of
  // the last step), all [y, x]; particles: "particles_x", "particles_u" ([N, 2]), "particles_h"
  // ([N, 1]: h_p).
  std::vector<sf::cpu::NamedArray> fields() override;
  // Of h as the forces saw it and u^{n+1} (before the first step: the water as seeded): mass =
  // the grid's volume, max_speed = max|u^{n+1}|, kinetic_energy = 1/2 sum h |u|^2 dx^2. Extra
  // columns: particles, volume (sum h dx^2), particle_volume (sum h_p A), h_max, wave_speed
  // (sqrt(g h_max)), dt_cfl (the limit, before safety), potential_energy, surface_deviation
  // (from the scene's level; 0 without one), front_x (frontX, wet = 1e-3).
  sf::cpu::Diagnostics diagnose() override;
  // Left-drag: the whole water pushed along the drag at force_max while the button is held;
  // right-drag: the camera orbits (display = look | split | mesh).
  void paint(const sf::app::Brush& brush) override;
  std::string mouseHelp() const override {
    return pushing_ ? "left-drag pushes the water, right-drag turns the camera" : "right-drag turns the camera (no force effect: nothing pushes)";
  }
  std::string status() const override;
  std::string refuseLive(const sf::app::Registry& params) const override;

  // For tests and the benchmark.
  Variant variant() const { return variant_; }
  sf::gl::ParticleSet& particles() { return particles_; }   // particles only
  ParticleState readParticles() const;                     // particles only
  void setParticles(const ParticleState& state);           // particles only; N must fit the buffer
  GridState readGrid() const;        // particles: the splat's grid (u^n, density h_raw); eulerian: (h, u, v, 1)
  Grid readHeight() const;           // h as the forces saw it
  Velocity readNewVelocity() const;  // u^{n+1} of the last step
  void setGridWater(const GridWater& water);  // eulerian only
  const Grid& ground() const { return groundGrid_; }
  const Grid& correction() const { return correctionGrid_; }  // ones when wall_correction is off
  StepOptions options() const;       // as the parameters say now (dt: the last step's)
  Grid readLookDepth() const;        // the look's smoothed depth h_s, [y, x] (empty before the look is first drawn)
  Vec2 force() const;                // f this step (parameters, schedule and the mouse); 0 without the force effect
  const std::vector<std::string>& effectNames() const { return effectNames_; }  // built as Effects, in order
  size_t textureBytes() const;

 private:
  class Impl;  // shallow_water.cpp: fields, programs, the mesh renderer
  class ForceEffect;
  class WallCorrectionEffect;
  void buildStep();
  void beforeStep() override;  // the wall correction and the splat method, as the parameters are now
  std::vector<sf::gl::Program*> morePrograms() override;  // the Splatter's (particles) and the effects'
  // The solver's own passes (buildStep names them).
  void limitDt();          // "dt limits"
  void advectVelocity();   // "advect velocity" (semi-Lagrangian), or MacCormack's three:
  void advectForward();    //   "advect velocity: forward"
  void advectBackward();   //   "advect velocity: backward"
  void correctVelocity();  //   "advect velocity: correct"
  void transportHeight();  // "continuity: transport" (continuity = advective)
  void applyContinuity();  // "continuity"
  void dryCells();         // "dry cells": h >= 0
  void computeSurface();   // "surface": (s, h), h = h_raw x the correction, s = h + h_ground
  void applyForces();      // "forces": u + dt (-g grad(h + h_ground) + f)
  void applyWalls();       // "walls"
  void blendGridIntoParticles();  // "blend": chapter 05's
  void moveThroughGrid();         // "move": chapter 05's; the heights ride along
  void updateCorrection();  // the wall correction for the kernel and radius now (made again when they change)
  void measureLimits();    // maxHeight_, maxSpeed_ from the grid (dt limits)
  double chooseDt() const; // auto: safety x timeStepLimit; manual: the dt parameter
  splatting::SplatOptions splatOptions() const;
  // The splat's m: liquidMass for ppc = (particles_across / n)^2, the particles a cell (203
  // across on 256^2: 0.63), so one particle a lattice cell of height H splats H.
  float mass() const;
  void drawMesh();
  sf::gl::ColormapUse drawHeight();
  sf::gl::ColormapUse drawParticles(float speedMax, int colormap);
  // The look: its programs, fields and passes (made when first drawn); one axis of the smoothing
  // (0: x, reading h from the surface; 1: y, adding h_ground); the shaded surface.
  sf::gl::ColormapUse drawLook();
  void buildLook();
  void smoothForLook(const sf::gl::Field& from, sf::gl::Field& to, int axis);
  void shadeLook();
  sf::gl::Program& program(sf::gl::Program& p, const sf::gl::ProgramSources& sources);  // built when first used

  std::unique_ptr<Impl> impl_;
  std::vector<std::string> effectNames_;  // the running effects built as Effects (wall_correction with particles, force)
  std::vector<std::unique_ptr<sf::app::Effect>> effects_;
  bool pushing_ = false;     // the force effect runs
  bool withinLimits_ = true;  // the last step's dt was within the gravity-wave limit (refuseLive)
  Variant variant_;
  Grid groundGrid_, correctionGrid_;
  double level_ = 0;       // the scene's still-water level (0: none)
  double maxHeight_ = 0, maxSpeed_ = 0;
  Vec2 drag_ = {0, 0};     // the left-drag's force this step (domain/s^2)
  bool dragHeld_ = false;  // paint() was called since the last step
  float yawTurn_ = 0, pitchTurn_ = 0;  // the right-drag's turn of the camera, degrees, on top of the parameters
  sf::gl::ParticleSet particles_;
};

sf::app::Chapter chapter();

}  // namespace shallow_water
