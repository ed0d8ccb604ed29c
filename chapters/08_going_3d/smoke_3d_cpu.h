// The CPU twin of every pass of chapter 08's 3D smoke (smoke_3d.h), on sf::cpu::Volume (x
// fastest, cell (i, j, k) centred at (i + 0.5, j + 0.5, k + 0.5) in cells): the same float
// arithmetic in the same order as the shaders in shaders/08_going_3d/, for small grids.
//
// One pass (one_pass_3d.frag), every right-hand side the input (rho^n, u^n), h = dt/dx:
//   neighbours  the six of each cell, mirrored beyond the walls (the normal velocity flips)
//   continuity  advective: rho' = rho* - dt rho* D.u, rho* = rho^n(x - h u), D the centred
//               divergence over two cells; conservative: rho' = rho - dt sum_faces F / dx, F the
//               donor-cell flux (face velocity times the upwind density); then with densityClamp
//               clamp(rho', 0.5 rho0, 3 rho0)
//   velocity    u' = u^n(x - h u) + alpha (sum of the six neighbours - 6 u) - dt G P / max(rho', 1e-6 rho0)
//               the fetch the RK2 backtrace read trilinearly, alpha = nu dt/dx^2, P = P(rho^n)
//   walls       the normal component of u' zeroed in the edge cells
// Effects and particles: emit (a ball's coverage ramp), the velocity emitters, buoyancy
// v += dt (beta T - alpha s), a scalar's semi-Lagrangian step (and cooling), the particles' RK2 move.
#pragma once

#include <vector>

#include "cpu/points.h"
#include "cpu/volume.h"
#include "density_pressure_cpu.h"

namespace going3d {

using sf::cpu::Volume;

// The gas on one grid: its density and its velocity's three components (domain/s).
struct Gas3 {
  Volume rho, u, v, w;
};
Gas3 uniformGas(int n, float rho0);  // at rest at rho0

// The state texel (u, v, w, rho - densityOffset) of a Gas3, as uploaded and read back: the
// solver stores the density less the rest density it was built with, so that an fp16 state
// rounds the small differences near rest, not the density (whose ulp just above 1 is twice the
// one just below: rounding there takes small gains away and makes small losses larger).
std::vector<float> stateTexels(const Gas3& g, float densityOffset);
Gas3 gasOfTexels(const std::vector<float>& texels, int n, float densityOffset);

// Trilinear samples are sf::cpu::sampleTrilinear (cpu/volume.h), the GLSL one's twin.
// The RK2 backtrace from p with the velocity up there (backtrace3 in GLSL).
void backtrace3(const Gas3& g, const float p[3], const float up[3], float h, float out[3]);

struct OnePass3Constants {
  float dt = 0.001f, dx = 1.0f / 16, nu = 0;
  density_pressure::EquationOfState eos;
  bool densityClamp = true;
  bool conservative = false;  // continuity = conservative
};
Gas3 onePassStep3(const Gas3& in, const OnePass3Constants& c);

// An emitter ball in cells of the grid, with what it adds per second and the velocity it holds.
struct Ball {
  float x = 0, y = 0, z = 0, radius = 1;  // cells
  float rate = 0;                         // of the scalar being emitted, per second
  float u = 0, v = 0, w = 0;              // domain/s
};
// q <- q + dt rate coverage, ball by ball (emit_3d.frag, each ball's draw blended onto the last).
Volume emitScalar(const Volume& q, const std::vector<Ball>& balls, float dt);
// The ball's coverage of the cell centred at p (in cells): 1 inside, a one-cell ramp at the rim.
float coverage(const Ball& b, float px, float py, float pz);
// The velocity held at (u, v, w) inside each ball that pushes (emit_velocity_3d.frag).
Gas3 emitVelocity(const Gas3& g, const std::vector<Ball>& balls);
// v += dt (beta T - alpha s) (buoyancy_3d.frag).
Gas3 buoyancy(const Gas3& g, const Volume& smoke, const Volume& temperature, float dt, float alpha, float beta);
// A scalar's semi-Lagrangian step through the gas's velocity, h = dt/dx, times keep =
// exp(-cooling dt) (advect_scalar_3d.frag).
Volume advectScalar(const Volume& q, const Gas3& g, float h, float keep = 1.0f);

// The passive particles' RK2 move (move_3d.vert): positions N x 3 in domain units, the velocity
// each moved with written to `velocities`; wallGap in cells.
sf::cpu::Points moveParticles(const sf::cpu::Points& x, const Gas3& g, float dt, float wallGap, sf::cpu::Points* velocities);

}  // namespace going3d
