// Chapter 08's 3D grid-to-particle transfer, the step of the liquid that follows the splat and
// the forces: chapter 05's blend pass (pic_flip.cpp, shaders/05_pic_flip_liquid/blend.vert) in
// 3D, and its CPU twin. Each particle samples the grid's velocity before the forces, u^n (the
// 3D splat's "grid", splat_3d.h), and after them, u^{n+1}, trilinearly at its position, and
// takes the paper's PIC/FLIP blend (§3.4):
//   u_p <- r u^{n+1}(x_p) + (1 - r) (u_p + u^{n+1}(x_p) - u^n(x_p))
// r the PIC share: 1 pure PIC (the grid's velocity), 0 pure FLIP (the particle's own, changed by
// what the forces changed on the grid); the paper's 3D liquid takes 0.5.
//
// Places: positions in domain units, the fields cell-centred on n^3 cells (splat_3d_cpu.h). The
// trilinear sample (shaders/lib/volume_sampling.glsl, its twin sf::cpu::sampleTrilinear) reads a
// position p in cells, cell (i, j, k)'s centre at (i, j, k) + 0.5, from the eight centres around
// it; cells beyond the grid read as the nearest edge cell (a wall across which the velocity does
// not change), so a particle beyond the last centre sees the edge cell's velocity.
//
// The GPU pass is an OpenGL 4.1 transform feedback (gl::ParticleSet::update): the velocities of
// the read side in, the blended ones into the write side, then the set swaps.
#pragma once

#include "gl/field.h"
#include "gl/particles.h"
#include "gl/shader.h"
#include "splat_3d_cpu.h"  // Points, Volume

namespace going3d {

class Transfer3d {
 public:
  Transfer3d() = default;
  explicit Transfer3d(const sf::gl::ShaderLibrary& shaders);

  // Blends every particle's velocity with `gridBefore`'s .xyz (u^n) and `velocityAfter`'s .xyz
  // (u^{n+1}), both n^3 fields; the positions pass through. Throws std::invalid_argument for
  // particles that are not 3D.
  void blend(sf::gl::ParticleSet& particles, const sf::gl::Field& gridBefore, const sf::gl::Field& velocityAfter, float r);
  // The program, for hot reload.
  sf::gl::Program* program() { return &blend_; }

 private:
  sf::gl::Program blend_;
};

// ---- the CPU twin ----

// A velocity on the grid, one volume a component.
struct Velocity3d {
  Volume u, v, w;
};
// Every particle's velocity blended in place, the grids sampled at its position (domain units).
void blend3d(const Points& positions, Points& velocities, const Velocity3d& before, const Velocity3d& after, float r);

}  // namespace going3d
