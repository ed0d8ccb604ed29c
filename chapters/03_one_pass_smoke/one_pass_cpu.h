// The CPU twin of chapter 03's one pass (shaders/03_one_pass_smoke/one_pass.frag): the same
// float arithmetic in the same order, on Eigen grids, reusing chapter 02's twins (the mirror
// rule, the equation of state, the walls) and chapter 01's (the semi-Lagrangian fetch).
//
// One step, every right-hand side the input (rho^n, u^n), dt the step, h = dt/dx:
//   neighbours  e, w, n, s of each cell, mirrored beyond the walls (chapter 02's velocityAt and
//               scalarAt: the normal velocity flips, the tangential and rho do not)
//   continuity  centredTransport (GCE11 as written): rho' = rho - dt (u.G rho + rho D.u), G and D
//               the centred differences over two cells; otherwise (the default) rho' = rho* - dt
//               rho* D.u with rho* = rho^n(x - h u), the density of the same fetch as the velocity
//               (as chapter 02's advective continuity); then with densityClamp,
//               clamp(rho', 0.5 rho0, 3 rho0) (GCE11). Centred transport with an explicit step
//               amplifies a wave of wavenumber k by 1 + (|u| dt sin(k dx)/dx)^2 a step (forward
//               Euler again), and nothing on rho damps it: a plume at Mach ~1 blows up.
//   velocity    u' = u^n(x - h u) + alpha (u_e + u_w + u_n + u_s - 4 u) - dt G P / max(rho', 1e-6 rho0)
//               the fetch chapter 01's RK2 semi-Lagrangian step (cubicFetch: its backtrace read by
//               sampleCatmullRom, clamped to cellRange), alpha = nu dt/dx^2, P = P(rho^n)
//               of the neighbours (chapter 02's equation of state)
//   walls       the normal component of u' zeroed in the edge cells
#pragma once

#include <complex>

#include "density_pressure.h"  // GasState (the gas at one time: rho and u)
#include "density_pressure_cpu.h"

namespace one_pass_smoke {

using density_pressure::EquationOfState;
using density_pressure::GasState;
using density_pressure::Grid;
using density_pressure::Velocity;

struct OnePassConstants {
  float dt = 0.001f, dx = 1.0f / 64, nu = 0;
  EquationOfState eos;
  bool densityClamp = true;
  bool centredTransport = false;  // density_transport = centred
  bool cubicFetch = false;        // state_fetch = cubic
};

// One step of the one pass, as the GPU takes it.
GasState onePassStep(const GasState& in, const OnePassConstants& c);

// The continuity line and the pressure line (one_pass_update.glsl's two functions).
float densityStep(float rho, float u, float v, float gradX, float gradY, float divU, float dt);
void pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx, float& ax, float& ay);

// The eigenvalue of the linearised one pass for a standing wave along x of wavenumber k
// (domain units: cos(k x) in rho, sin(k x) in u), at rest density: C = c dt/dx, a = nu dt/dx^2.
// Its argument is the phase the wave turns a step, its modulus the amplitude kept a step.
// Linearised about rho0, u = 0, one Fourier mode (kx, ky): the step is the matrix
// G = [[1, -C s], [C s, 1 - a l]] on (rho/rho0, u/c) along the mode, s = sin(kx dx) (the centred
// difference's symbol), l = 4 sin^2(kx dx/2) + 4 sin^2(ky dx/2) (the five-point Laplacian's). Its
// eigenvalues' squared modulus is det G = 1 - a l + C^2 s^2 for an oscillating mode, and
// s^2 = l cos^2(k dx/2) in 1D: every mode is damped when a >= C^2 (dt <= nu/c^2), and the
// checkerboard (s = 0, l = 8) when a <= 1/4. Without viscosity the one pass amplifies every sound
// wave (forward Euler on an oscillator): that is why dt = auto keeps dt <= safety x nu/c^2.
std::complex<double> acousticEigenvalue(double courant, double viscous, double k, double dx);

// The one pass's dt limits (dt = auto takes safety x the smallest): acoustic dx/c_max, viscous
// dx^2/(4 nu), damping nu/c_max^2 (the viscosity must out-damp forward Euler's sound, above), with
// c_max the sound at the density clamp's top (3 rho0), and advective dx/max|u|: below c_max the
// damping limit is the shorter, but buoyancy and fire drive the gas past its sound, and a step
// that carries it several cells lets the forces act on gas that is already elsewhere. A limit
// that does not apply (nu = 0, c = 0, the gas at rest) is infinite.
struct OnePassLimits {
  double acoustic, viscous, damping, advective;
  double smallest() const;
};
OnePassLimits onePassLimits(const EquationOfState& eos, double dx, double nu, double maxSpeed);

}  // namespace one_pass_smoke
