// Chapter 09's solver: weakly compressible SPH (WCSPH) on compute shaders, the baseline the
// paper measured its liquid against (book/09-measuring.md). The particles carry the liquid and
// its forces alike: each step they are binned into a neighbour grid by a counting sort, each
// sums its density over the 3 x 3 cells around it, takes Tait's pressure, Monaghan's symmetric
// pressure force and artificial viscosity, gravity and the walls' push, and moves by symplectic
// Euler. wcsph_cpu.h writes every pass out as its CPU twin, with the equations.
//
// The step (buildStep in wcsph.cpp, one line a pass): dt limits, count, scan, scatter, density,
// forces, integrate. It needs OpenGL 4.3 (compute, storage buffers, atomics): a context without
// them is refused at construction (exit 2), which is the chapter's point: the paper's splat needs
// none of it.
//
// Storage: the particle set "particles" (positions, velocities), and a storage buffer each for
// the sort's counts and starts (a neighbour cell's), each particle's cell, rank and sorted
// index, its density and its acceleration. config = wcsph | fluidcs11 chooses the constants
// (Wcsph::constants); the scene's [[shape]]s are seeded as a lattice of spacing
// 1 / (resolution sqrt(particles_per_cell)), so chapter 05's scene files seed the same liquid.
#pragma once

#include <string>
#include <vector>

#include "app/grid_solver.h"
#include "gl/handle.h"
#include "gl/particles.h"
#include "wcsph_cpu.h"

namespace measuring {

class Wcsph final : public sf::app::GridSolver {
 public:
  // Throws sf::app::UsageError where the context lacks compute shaders, or for a scene that
  // seeds no particle.
  explicit Wcsph(const sf::app::Setup& setup);

  // The picture `display` asks for, all of the particles (the SPH has no grid): particles, each
  // a point coloured by its speed; density, each coloured by its density error |rho - rho0| /
  // rho0 (its summation density, from 0 to error_max); speed, the speed again on discs as wide
  // as the kernel's reach 2h, so the liquid reads as one field as FLIP's grid speed does;
  // surface, those discs in the liquid's colours on air, deeper where compressed (the look).
  sf::gl::ColormapUse draw() override;
  // The particle set and the seven storage buffers, with their bytes (--describe).
  std::vector<BufferUse> buffers() const override;
  bool runsChapterEffects() const override { return false; }  // chapter 05's effects are the flip solver's
  // "particles_x", "particles_u" ([N, 2]: m, m/s), "particles_density" ([N, 1], kg/m^3).
  std::vector<sf::cpu::NamedArray> fields() override;
  // mass = N m; extra columns: particles, particles_in_domain, particles_per_cell_max (on the
  // resolution's grid), rho0, sound_speed (c0), dt_cfl, dt_force (the limits, s), front_x
  // (chapter 05's surgeFront), density_error (max rho / rho0 - 1 above 0), density_error_mean
  // (its mean over the particles), mach (max |v| / c0).
  sf::cpu::Diagnostics diagnose() override;
  // "N particles, dp = ..., h = ..., c0 = ... m/s, config ...".
  std::string status() const override;

  // For tests and the benchmark.
  const Constants& constants() const { return k_; }
  const CellGrid& cellGrid() const { return grid_; }
  sf::gl::ParticleSet& particles() { return particles_; }
  // Replaces the particles (N x 2 each, at most the buffers' capacity) and the last step's accelerations (zero).
  void setParticles(const Points& positions, const Points& velocities);
  // What the passes left: the cell lists (counts, start, cell, rank, sorted), rho, a.
  CellLists readCellLists() const;
  Eigen::VectorXf readDensity() const;
  Points readAccelerations() const;
  // Runs the count, scan and scatter passes alone on the particles as they are (the tests' sort).
  void sortOnly();

 private:
  void buildStep();
  void limitDt();  // "dt limits": from max|v| and max|a| of the last step (read back)
  void bind() const;
  void countCells();      // "count": clears the counts, binds the buffers and uniforms every pass reads
  void scanCounts();
  void scatterIndices();
  void computeDensity();
  void computeForces();
  void integrate();
  void allocate(size_t capacity);

  Constants k_;
  CellGrid grid_;
  double dtCfl_ = 0, dtForce_ = 0;
  sf::gl::ParticleSet particles_;
  // The storage buffers, at bindings 4..10 of shaders/09_measuring/sph.glsl.
  sf::gl::Buffer counts_, start_, cellOf_, rank_, sorted_, density_, acceleration_;
  sf::gl::Program count_, scan_, scatter_, densityPass_, forces_, integrate_, points_;  // points_: the displays
};

}  // namespace measuring
