// Chapter 04's solver: particles splatted onto a grid (the paper's §4; book/04-splatting.md).
// Particles are seeded in the scene's [[shape]]s, moved by one of chapter 01's flows (or pushed
// with the mouse), and each step splatted into a density and a velocity grid by one of three
// methods, switchable live (splatter.h): the rasterizer (the paper's, OpenGL 4.1), atomics and
// gather (both OpenGL 4.3, refused cleanly where the context lacks them).
//
// The step (buildStep in splatting.cpp, top to bottom): velocity and move (motion = flow only),
// then splat <method> and normalise.
// Fields: "splat" (RGBA sums: W, W u, W v, m W) and "grid" (RGBA: density, u, v, weight; u = v = 0
// below splatting::kWeightGuard), n x n at `precision`; the particle set "particles" (position,
// velocity; at most kMaxParticles). Units, cell centres and the CPU twins: splatting_cpu.h.
#pragma once

#include <string>

#include "app/grid_solver.h"
#include "flows.h"  // chapter 01's flows and their velocity pass
#include "gl/field.h"
#include "gl/particles.h"
#include "splatter.h"  // the splat itself, its methods and parameters
#include "splatting_cpu.h"

namespace splatting {

// The chapter's parameters, declared once for the panel, --set, scenes and --list-params:
//   method (rasterizer|atomics|gather, live), quads (instanced|geometry, live), atomics (auto|float|fixed, live), radius l (cells, 1-6,
//   live), kernel (exponential|cubic, live), particles_per_cell (1-16, rebuilds), mass (live),
//   resolution (16-1024, rebuilds), precision (fp32|fp16, rebuilds), motion (flow|still, live),
//   chapter 01's flow, period, translation_u, translation_v and cfl, brush_radius, display
//   (particles|density|velocity), colormap, display_max.
void declareParameters(sf::app::Registry& params);

// The most particles a run may have: buffers of 2 x 2 x 2 floats a particle (both sides of
// position and velocity) are 64 MiB at this count. A scene that seeds more is bad input.
constexpr size_t kMaxParticles = size_t(1) << 21;  // 2,097,152

class Splatting final : public sf::app::GridSolver {
 public:
  // Throws sf::app::UsageError for a shape outside the domain, more than kMaxParticles
  // particles, or method=atomics|gather (atomics=float) where the context lacks it.
  explicit Splatting(const sf::app::Setup& setup);
  ~Splatting() override;

  sf::gl::ColormapUse draw() override;
  // "density", "u", "v", "weight" ([y, x], the "grid" field), "particles_x" and "particles_u"
  // ([N, 2], axes "particle,component": positions in domain units, velocities in domain/s).
  std::vector<sf::cpu::NamedArray> fields() override;
  // mass = sum rho dx^2 of the grid, max_speed etc. of the grid's velocity; extra columns
  // particles_in_domain, particles_per_cell_max.
  sf::cpu::Diagnostics diagnose() override;
  // Pushes the particles within brush_radius of the brush along its motion.
  void paint(const sf::app::Brush& brush) override;
  // The particle count, the method in use and, when it was asked for and is missing, why not.
  std::string status() const override;

  // For tests and the benchmark.
  sf::gl::ParticleSet& particles() { return particles_; }
  // Replaces the particles (N x 2 each; throws std::invalid_argument beyond kMaxParticles).
  void setParticles(const Points& positions, const Points& velocities);
  // One splat of the particles as they are, by `method` (with the atomics and kernel
  // parameters as set), then the normalise pass: "splat" and "grid" hold the result.
  void splat(Method method);
  Splat readSplat() const;      // the "splat" field read back (its channels as named above)
  GridState readGrid() const;   // the "grid" field read back
  sf::gl::Field& splatField() { return splatter_.splatField(); }
  sf::gl::Field& gridField() { return splatter_.gridField(); }
  sf::gl::Field& velocityField() { return velocity_; }   // the flow the last move used (motion=flow)
  Method method() const { return method_; }              // what a step splats with
  const AtomicsSupport& atomics() const { return atomics_; }
  bool fixedPoint() const;                               // the atomics method would use integers
  Kernel kernel() const;
  float radius() const;                                  // l, in cells
  advection::FlowSpec flow() const;
  size_t textureBytes() const;

 private:
  void buildStep();       // the pass list, from method_ and moving_
  void beforeStep() override;  // the live switches of method and motion, and the step's dt
  std::vector<sf::gl::Program*> morePrograms() override { return splatter_.programs(); }
  double flowDt() const;  // as chapter 01: the fewest whole steps a period within the cfl
  void fillVelocity(double t);  // the pass "velocity"
  void moveParticles();         // the pass "move"
  SplatOptions options(Method m) const;  // the splat parameters as set now, with method m

  AtomicsSupport atomics_;
  Method method_;
  bool moving_;
  std::string notice_;  // why a live switch was refused, for status()

  sf::gl::ParticleSet particles_;
  Splatter splatter_;  // "splat" and "grid", and the methods' buffers and programs
  sf::gl::Field velocity_, speed_;
  // Built when first needed: a live switch of method or motion builds the programs it needs then.
  sf::gl::Program velocityPass_, move_, push_;
  sf::gl::Program display_, points_, speedPass_;
  advection::FlowSpec filledFlow_;
  double filledTime_ = -1;
  mutable advection::FlowSpec peakFlow_;  // the flow whose peak speed peak_ is (flowDt())
  mutable double peak_ = -1;
};

// The displays chapter 04 shares with the later particle chapters, drawn into the bound
// framebuffer: the particles as points coloured by their speed (points.vert/frag; speedMax at the
// top of the colormap), and the grid's speed |u| (speed.frag into `speed`, an n x n field the
// caller allocates, then through the colormap with `display`). Both return what they coloured by.
// The points lie on a near-black background, so they take the colormap's bright part only, from
// kParticleMapFrom up: a particle at rest is never as dark as the ground it lies on.
constexpr float kParticleMapFrom = 0.35f;
sf::gl::ColormapUse drawParticles(const sf::gl::Program& points, const sf::gl::ParticleSet& particles, int cells, float speedMax,
                                  int colormap);
sf::gl::ColormapUse drawGridSpeed(const sf::gl::Program& speedPass, sf::gl::Field& speed, const sf::gl::Field& grid, const sf::gl::Program& display,
                   float speedMax, int colormap);

// For main.cpp and the tests: the chapter as the framework runs it.
sf::app::Chapter chapter();

}  // namespace splatting
