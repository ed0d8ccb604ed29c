#include "one_pass_cpu.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace one_pass_smoke {

using density_pressure::scalarAt;
using density_pressure::Vec2f;
using density_pressure::velocityAt;

// [listing one-pass-update-cpu]
float densityStep(float rho, float u, float v, float gradX, float gradY, float divU, float dt) {
  return rho - dt * ((u * gradX + v * gradY) + rho * divU);
}

void pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx, float& ax, float& ay) {
  const float guard = std::max(rho, 1e-6f * rho0);
  ax = -((pe - pw) / (2.0f * dx)) / guard;
  ay = -((pn - ps) / (2.0f * dx)) / guard;
}
// [/listing]

namespace {
Grid fetchState(const Grid& field, const Velocity& vel, float h, bool cubic) {
  if (!cubic) return advection::semiLagrangian(field, vel, h);
  Grid out(field.rows(), field.cols());
  for (Eigen::Index j = 0; j < field.rows(); ++j)
    for (Eigen::Index i = 0; i < field.cols(); ++i) {
      const advection::Vec2 from = advection::backtrace(vel, {float(i) + 0.5f, float(j) + 0.5f}, h);
      float lo, hi;
      advection::cellRange(field, from, lo, hi);
      out(j, i) = std::clamp(advection::sampleCatmullRom(field, from), lo, hi);
    }
  return out;
}
}  // namespace

// [listing one-pass-cpu]
GasState onePassStep(const GasState& in, const OnePassConstants& c) {
  const Grid& rho = in.density;
  const Velocity& vel = in.velocity;
  const int ny = int(rho.rows()), nx = int(rho.cols());
  const float h = c.dt / c.dx, alpha = c.nu * c.dt / (c.dx * c.dx), rho0 = c.eos.rho0;
  // The state carried to each cell from x - dt u: chapter 01's semi-Lagrangian step, or (cubic
  // fetch) the same backtrace read by the limited Catmull-Rom cubic.
  const Velocity carried = {fetchState(vel.u, vel, h, c.cubicFetch), fetchState(vel.v, vel, h, c.cubicFetch)};
  const Grid carriedRho = fetchState(rho, vel, h, c.cubicFetch);
  GasState out{Grid(ny, nx), {Grid(ny, nx), Grid(ny, nx)}};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2f u = velocityAt(vel, i, j);
      const Vec2f ue = velocityAt(vel, i + 1, j), uw = velocityAt(vel, i - 1, j);
      const Vec2f un = velocityAt(vel, i, j + 1), us = velocityAt(vel, i, j - 1);
      const float re = scalarAt(rho, i + 1, j), rw = scalarAt(rho, i - 1, j);
      const float rn = scalarAt(rho, i, j + 1), rs = scalarAt(rho, i, j - 1);

      const float divU = (ue.x - uw.x + un.y - us.y) / (2.0f * c.dx);
      float next = c.centredTransport
                       ? densityStep(rho(j, i), u.x, u.y, (re - rw) / (2.0f * c.dx), (rn - rs) / (2.0f * c.dx), divU, c.dt)
                       : densityStep(carriedRho(j, i), u.x, u.y, 0.0f, 0.0f, divU, c.dt);
      if (c.densityClamp)
        next = std::clamp(next, density_pressure::kDensityClampLow * rho0, density_pressure::kDensityClampHigh * rho0);

      float ax, ay;
      pressureForce(density_pressure::pressureOf(re, c.eos), density_pressure::pressureOf(rw, c.eos),
                    density_pressure::pressureOf(rn, c.eos), density_pressure::pressureOf(rs, c.eos), next, rho0, c.dx,
                    ax, ay);
      const float lapX = ue.x + uw.x + un.x + us.x - 4.0f * u.x, lapY = ue.y + uw.y + un.y + us.y - 4.0f * u.y;
      out.density(j, i) = next;
      out.velocity.u(j, i) = carried.u(j, i) + alpha * lapX + c.dt * ax;
      out.velocity.v(j, i) = carried.v(j, i) + alpha * lapY + c.dt * ay;
    }
  out.velocity = density_pressure::walls(out.velocity);
  return out;
}
// [/listing]

std::complex<double> acousticEigenvalue(double courant, double viscous, double k, double dx) {
  const double s = std::sin(k * dx), l = 2 - 2 * std::cos(k * dx);
  // G = [[1, -C s], [C s, 1 - a l]]: trace 2 - a l, determinant 1 - a l + C^2 s^2.
  const double trace = 2 - viscous * l, det = 1 - viscous * l + courant * courant * s * s;
  return 0.5 * (trace + std::sqrt(std::complex<double>(trace * trace - 4 * det)));
}


double OnePassLimits::smallest() const { return std::min({acoustic, viscous, damping, advective}); }

OnePassLimits onePassLimits(const EquationOfState& eos, double dx, double nu, double maxSpeed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double c = density_pressure::soundSpeedAt(eos, density_pressure::kDensityClampHigh * eos.rho0);
  return {c > 0 ? dx / c : inf, nu > 0 ? dx * dx / (4 * nu) : inf, c > 0 ? nu / (c * c) : inf, maxSpeed > 0 ? dx / maxSpeed : inf};
}

}  // namespace one_pass_smoke
