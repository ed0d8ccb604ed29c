// Chapter 02's CPU twins: every GPU pass of the weakly compressible gas, as plain loops on Eigen
// grids, in the same float arithmetic and order as the shaders (shaders/02_density_pressure/),
// plus the exact projection (Eigen's sparse conjugate gradient) the Jacobi passes are judged by.
// The passes below are numbered in the order DensityPressure::buildStep runs them.
//
// The discretisation, which the GPU passes share exactly:
//   Grid     n x n cells on the unit square, dx = 1/n, collocated: every field lives at the cell
//            centres ((i + 0.5) dx, (j + 0.5) dx); grids are indexed g(j, i) (row j is y, j = 0 at
//            the bottom), as in chapter 00.
//   Units    length in domain units (the box is 1 across), time in seconds, velocity in domain/s,
//            density in the units of rho0, pressure P in the units of k; the sound speed
//            c = sqrt(k gamma / rho0) is in domain/s.
//   Walls    the four sides of the box, closed and free slip: a stencil reaches beyond them
//            through mirror() below.
//   Stencils central differences over two cells, d/dx f at i = (f[i+1] - f[i-1]) / (2 dx); the
//            viscosity's Laplacian is the five-point one over neighbours.
// Gas at rest (rho = rho0, u = 0) stays exactly at rest: every difference of a uniform field is
// an exact 0, (rho0/rho0)^gamma - 1 is an exact 0, and the projection of u = 0 is 0.
#pragma once

#include <functional>
#include <string>

#include "advection_cpu.h"  // chapter 01: Grid, Velocity, semiLagrangian, macCormack
#include "cpu/grid.h"

namespace density_pressure {

using advection::Velocity;
using sf::cpu::Grid;

// The cell a stencil reads for index k on a row of n cells: k itself inside, its mirror image
// in the wall outside (-1 -> 0, -2 -> 1, n -> n-1, n+1 -> n-2). The walls lie at the outer faces
// of the edge cells. Scalars (rho, P, the Poisson unknown phi) read the mirrored cell as it is:
// zero normal gradient (Neumann). Velocity reads its tangential component as it is (free slip)
// and its normal component with the sign flipped, so the flow through the wall face, the average
// of a cell and its image, is zero. The walls pass also sets the normal component in the edge
// cells to zero (GCE11's rule). Advection (chapter 01's passes) reads beyond the walls as chapter
// 01 does: the edge cell, which for the normal component is the zero the walls pass left there.
inline int mirror(int k, int n) { return k < 0 ? -1 - k : (k >= n ? 2 * n - 1 - k : k); }
// A scalar at cell (i, j), mirrored beyond the walls (zero normal gradient).
inline float scalarAt(const Grid& g, int i, int j) { return g(mirror(j, int(g.rows())), mirror(i, int(g.cols()))); }
// The velocity at cell (i, j), mirrored beyond the walls: the component normal to the wall
// crossed changes sign, the tangential one does not (closed, free slip).
struct Vec2f {
  float x, y;
};
inline Vec2f velocityAt(const Velocity& u, int i, int j) {
  const int nx = int(u.u.cols()), ny = int(u.u.rows());
  const float sx = (i < 0 || i >= nx) ? -1.0f : 1.0f;
  const float sy = (j < 0 || j >= ny) ? -1.0f : 1.0f;
  const int mi = mirror(i, nx), mj = mirror(j, ny);
  return {sx * u.u(mj, mi), sy * u.v(mj, mi)};
}

// ---- the parameters of the passes --------------------------------------------------------

enum class Continuity { Advective, Conservative };     // the `continuity` parameter's choices
enum class VelocityScheme { SemiLagrangian, MacCormack };  // `velocity_scheme`

struct EquationOfState {
  float k = 1;        // stiffness
  float rho0 = 1;     // rest density
  int gamma = 1;      // 1 (paper eq. 4) or odd 3..7 (BT07)
  bool clamp = false; // max(P, 0): no suction where the gas is thinner than rho0
};

// GCE11's density clamp: [0.5, 3] rho0.
constexpr float kDensityClampLow = 0.5f, kDensityClampHigh = 3.0f;

// c = sqrt(k gamma / rho0): the speed of sound of the equation of state at rho0 (dP/drho there).
double soundSpeed(const EquationOfState& eos);
// The speed of sound at density rho, sqrt(dP/drho) = c (rho/rho0)^((gamma - 1)/2): faster where
// the gas is squeezed when gamma > 1 (0 below rho0 with the pressure clamp, where P is flat).
// The acoustic limit takes it at the densest cell.
double soundSpeedAt(const EquationOfState& eos, double rho);

// What weak compressibility costs, the stats columns density_error and mach (chapters 02, 03, 05
// and 07): over the cells `fluid` counts (its nonzero cells; every cell when it is empty), the
// largest |rho/rho0 - 1| — or, with `compressionOnly` (a liquid, whose cells thinner than rho0
// are its surface, not a rarefaction), the largest rho/rho0 - 1 above 0 — and the largest
// |u| / c, c = `soundSpeedAt`(rho) at the cell's density, taken at rho0 where it is 0 there (a
// cell thinner than rho0 under the pressure clamp, where P is flat).
struct Compressibility {
  double densityError = 0, mach = 0;
};
Compressibility compressibility(const Grid& rho, const Velocity& u, double rho0, const std::function<double(double)>& soundSpeedAt,
                                const Grid& fluid = {}, bool compressionOnly = false);

// ---- the passes, one function each ---------------------------------------------------------

// 1. u* = u carried by itself for dt = h dx (h = dt / dx); chapter 01's schemes on each component.
Velocity advectVelocity(const Velocity& u, float h, VelocityScheme scheme, bool limiter);

// 2. One step of the continuity equation with velocity u (both passes of the advective form);
//    densityClamp applies [0.5, 3] rho0.
Grid continuity(const Grid& rho, const Velocity& u, float dt, float dx, Continuity form, bool densityClamp,
                float rho0);
// The "continuity" pass alone: the advective form's compression of an already transported rho,
// or the conservative form's whole step.
Grid compressOrFlux(const Grid& rho, const Velocity& u, float dt, float dx, Continuity form, bool densityClamp,
                    float rho0);

// 3. P = k ((rho/rho0)^gamma - 1), max(P, 0) with eos.clamp; (rho/rho0)^gamma by repeated
//    multiplication, as the GPU does it.
float pressureOf(float rho, const EquationOfState& eos);
Grid pressure(const Grid& rho, const EquationOfState& eos);

// 4. u + dt (-grad(P) / rho), central differences, P mirrored; a density below 1e-6 rho0
//    divides as 1e-6 rho0 (a cell the gas emptied when dt was too large).
Velocity pressureGradientStep(const Velocity& u, const Grid& p, const Grid& rho, float dt, float dx, float rho0);

// 5. u + alpha (sum of the four neighbours - 4 u), alpha = nu dt / dx^2 (in float, as the
//    host computes the GPU's uniform): the five-point Laplacian with the velocity's mirror rule.
Velocity viscosityStep(const Velocity& u, float nu, float dt, float dx);

// 6. A jet of the scene: inside the disk of `radius` (domain units) around (x, y) the velocity
//    is set to (ju, jv) and the density to rho0. Cells whose centre lies within the radius are inside.
void applyJet(Velocity& u, Grid& rho, float x, float y, float radius, float ju, float jv, float rho0);

// The mouse stirring the gas: u += gain (bdx, bdy) w(r), w = (1 - (r/R)^2)^2 for r < R, with
// (bx, by) the brush centre and R its radius (all in domain units) and (bdx, bdy) the brush's
// motion since the last frame; erase instead damps the velocity, u *= 1 - w.
void stir(Velocity& u, float bx, float by, float bdx, float bdy, float radius, float gain, bool erase);

// 7. The walls: the normal velocity component of the edge cells set to zero.
Velocity walls(const Velocity& u);

// 8. The projection. D u: the central divergence with the velocity's mirror rule; this is the
//    divergence the stats report (divergence_l2) and the one the projection removes.
//    Why its stencil reaches two cells: with D and G (the gradient) the central differences
//    above, the Laplacian whose solution makes D(u - G phi) exactly zero is L = D G, on a
//    collocated grid the five-point stencil over cells two apart, (phi[i+2] + phi[i-2] +
//    phi[j+2] + phi[j-2] - 4 phi) / (4 dx^2), with the mirror rule at the walls (D = -G^T under
//    it, so L is symmetric and CG applies). Its diagonal is -1/dx^2 in every cell, so Jacobi's
//    residual, which is the divergence after the projection, never grows. Cells two apart couple
//    only through the walls: the collocated grid's odd-even decoupling (checkerboard()). The
//    compact five-point Laplacian over neighbours is not D G on this grid.
Grid divergence(const Velocity& u, float dx);
// One Jacobi iteration of L phi = div (L = D G, cells two apart, phi mirrored).
Grid jacobiStep(const Grid& phi, const Grid& div, float dx);
// u - G phi, central differences, phi mirrored.
Velocity subtractGradient(const Velocity& u, const Grid& phi, float dx);
// The whole Jacobi projection as the GPU runs it: phi from 0, `iterations` steps, then u - G phi.
Velocity projectJacobi(const Velocity& u, float dx, int iterations);

// The exact projection: L phi = D u solved by Eigen's ConjugateGradient on -L (symmetric,
// positive semi-definite; its null space is the constant, which D u is orthogonal to), in double,
// to a relative residual `tolerance`. Returns u - G phi; `iterations` and `phi` when asked.
struct ExactProjection {
  Velocity velocity;
  Grid phi;
  int iterations = 0;
  double residual = 0;  // |L phi - D u| / |D u| that CG reached
};
ExactProjection projectExact(const Velocity& u, float dx, double tolerance = 1e-10);

// ---- what the stats report -----------------------------------------------------------------

// (sum (D u)^2 dx^2)^(1/2): the L2 norm of divergence() over the domain.
double divergenceL2(const Velocity& u, float dx);

// The odd-even (checkerboard) indicator of a field f: the share of its fluctuation energy in
// the three modes the central differences cannot see, (-1)^i, (-1)^j and (-1)^(i+j):
//   f' = f - mean(f),  a_m = sum f' (-1)^m,  checkerboard = (a_i^2 + a_j^2 + a_ij^2) / (N sum f'^2),
// N the number of cells. 0 for a smooth field (and for a uniform one), 1 for a pure
// checkerboard; between, the fraction of the variance in those modes (Parseval: the three
// modes are orthogonal, each of norm N).
double checkerboard(const Grid& f);

// ---- the time step ----------------------------------------------------------------------------

// The three limits of an explicit step, in seconds: acoustic dx/c (the pressure wave may not
// cross more than a cell per step; the pass order, density then velocity from the new
// density, is the forward-backward scheme, whose exact bound with central differences in 2D is
// sqrt(2) dx/c, so dx/c keeps a margin; c the fastest sound speed in the grid, soundSpeedAt() of the
// densest cell, which is sqrt(k gamma / rho0) for gamma = 1 or a gas at rest density), advective dx/max|u| (nor the gas), viscous dx^2/(4 nu)
// (explicit diffusion with the five-point Laplacian in 2D). A limit that does not apply
// (u = 0, nu = 0) is +infinity.
struct TimeStepLimits {
  enum Which { Acoustic = 0, Advective = 1, Viscous = 2 };  // the stats column dt_binding
  double acoustic = 0, advective = 0, viscous = 0;

  double smallest() const;
  Which binding() const;  // the smallest one
  double of(Which w) const { return w == Acoustic ? acoustic : (w == Advective ? advective : viscous); }
};
TimeStepLimits timeStepLimits(double dx, double soundSpeed, double maxSpeed, double nu);
const char* name(TimeStepLimits::Which w);  // "acoustic", "advective", "viscous"

// GCE11's constants in grid units (dx = 1, the time unit one step of dt_g = 0.15 of theirs,
// u -= K grad(rho) with K = 0.2, nu_g = 0.16..0.55 cells^2 per unit) map onto this program as
// dimensionless step numbers, which are what decide the behaviour:
//   acoustic Courant  c dt / dx    = sqrt(K dt_g) = sqrt(0.2 * 0.15) = 0.17
//   viscous number    nu dt / dx^2 = nu_g dt_g    = 0.024 .. 0.083   (limit 0.25)
// (GCE11's u -= K grad(rho) is u -= dt (c^2/rho0) grad(rho) with c^2 dt^2 / dx^2 = K dt_g.)
// So at resolution n with dt = auto, a safety of 0.17 on the acoustic limit is GCE11's step,
// and nu = nu_g dt_g dx^2 / dt = nu_g dt_g / (n^2 dt) their viscosity.
constexpr double kGce11Dt = 0.15, kGce11K = 0.2, kGce11NuLow = 0.16, kGce11NuHigh = 0.55;

}  // namespace density_pressure
