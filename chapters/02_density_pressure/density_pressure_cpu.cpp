#include "density_pressure_cpu.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <limits>

namespace density_pressure {

namespace {
// Every pass below runs over the cells the same way.
template <class F>
void forEachCell(const Grid& g, F f) {
  for (int j = 0; j < int(g.rows()); ++j)
    for (int i = 0; i < int(g.cols()); ++i) f(i, j);
}

Velocity sameShape(const Velocity& u) { return {Grid(u.u.rows(), u.u.cols()), Grid(u.v.rows(), u.v.cols())}; }
}  // namespace

double soundSpeed(const EquationOfState& eos) { return std::sqrt(double(eos.k) * eos.gamma / eos.rho0); }

double soundSpeedAt(const EquationOfState& eos, double rho) {
  if (eos.clamp && rho < eos.rho0) return 0;
  return soundSpeed(eos) * std::pow(std::max(rho, 0.0) / eos.rho0, 0.5 * (eos.gamma - 1));
}

Compressibility compressibility(const Grid& rho, const Velocity& u, double rho0, const std::function<double(double)>& soundSpeedAt,
                                const Grid& fluid, bool compressionOnly) {
  Compressibility c;
  const double restSound = soundSpeedAt(rho0);
  for (Eigen::Index j = 0; j < rho.rows(); ++j)
    for (Eigen::Index i = 0; i < rho.cols(); ++i) {
      if (fluid.size() && fluid(j, i) == 0) continue;
      const double r = rho(j, i), deviation = r / rho0 - 1;
      c.densityError = std::max(c.densityError, compressionOnly ? deviation : std::abs(deviation));
      const double atCell = soundSpeedAt(r), sound = atCell > 0 ? atCell : restSound;
      c.mach = std::max(c.mach, std::hypot(double(u.u(j, i)), double(u.v(j, i))) / sound);
    }
  return c;
}

Velocity advectVelocity(const Velocity& u, float h, VelocityScheme scheme, bool limiter) {
  if (scheme == VelocityScheme::MacCormack)
    return {advection::macCormack(u.u, u, h, limiter), advection::macCormack(u.v, u, h, limiter)};
  return {advection::semiLagrangian(u.u, u, h), advection::semiLagrangian(u.v, u, h)};
}

// [listing continuity-cpu]
namespace {
float faceFlux(float rho, float rhoNext, float u, float uNext) {  // donor cell, as continuity.frag
  const float face = 0.5f * (u + uNext);
  return face * (face > 0.0f ? rho : rhoNext);
}
}  // namespace

Grid continuity(const Grid& rho, const Velocity& u, float dt, float dx, Continuity form, bool densityClamp, float rho0) {
  // The advective form transports first (chapter 01's semi-Lagrangian step), then compresses.
  const Grid in = form == Continuity::Advective ? advection::semiLagrangian(rho, u, dt / dx) : rho;
  return compressOrFlux(in, u, dt, dx, form, densityClamp, rho0);
}

Grid compressOrFlux(const Grid& rho, const Velocity& u, float dt, float dx, Continuity form, bool densityClamp, float rho0) {
  Grid out(rho.rows(), rho.cols());
  forEachCell(rho, [&](int i, int j) {
    const float r = scalarAt(rho, i, j);
    const Vec2f uc = velocityAt(u, i, j);
    const Vec2f ue = velocityAt(u, i + 1, j), uw = velocityAt(u, i - 1, j);
    const Vec2f un = velocityAt(u, i, j + 1), us = velocityAt(u, i, j - 1);
    float next;
    if (form == Continuity::Conservative) {
      const float fe = faceFlux(r, scalarAt(rho, i + 1, j), uc.x, ue.x);
      const float fw = faceFlux(scalarAt(rho, i - 1, j), r, uw.x, uc.x);
      const float fn = faceFlux(r, scalarAt(rho, i, j + 1), uc.y, un.y);
      const float fs = faceFlux(scalarAt(rho, i, j - 1), r, us.y, uc.y);
      next = r - dt * (fe - fw + fn - fs) / dx;
    } else {
      const float divergence = (ue.x - uw.x + un.y - us.y) / (2.0f * dx);
      next = r - dt * r * divergence;
    }
    out(j, i) = densityClamp ? std::clamp(next, kDensityClampLow * rho0, kDensityClampHigh * rho0) : next;
  });
  return out;
}
// [/listing]

// [listing equation-of-state-cpu]
float pressureOf(float rho, const EquationOfState& eos) {
  const float r = rho / eos.rho0;
  float power = r;
  for (int n = 1; n < eos.gamma; ++n) power *= r;
  const float p = eos.k * (power - 1.0f);
  return eos.clamp ? std::max(p, 0.0f) : p;
}

Grid pressure(const Grid& rho, const EquationOfState& eos) {
  Grid out(rho.rows(), rho.cols());
  forEachCell(rho, [&](int i, int j) { out(j, i) = pressureOf(rho(j, i), eos); });
  return out;
}

Velocity pressureGradientStep(const Velocity& u, const Grid& p, const Grid& rho, float dt, float dx, float rho0) {
  Velocity out = sameShape(u);
  forEachCell(p, [&](int i, int j) {
    const float gx = (scalarAt(p, i + 1, j) - scalarAt(p, i - 1, j)) / (2.0f * dx);
    const float gy = (scalarAt(p, i, j + 1) - scalarAt(p, i, j - 1)) / (2.0f * dx);
    const float r = std::max(rho(j, i), 1e-6f * rho0);  // guards an emptied cell
    out.u(j, i) = u.u(j, i) + dt * (-gx / r);
    out.v(j, i) = u.v(j, i) + dt * (-gy / r);
  });
  return out;
}
// [/listing]

Velocity viscosityStep(const Velocity& u, float nu, float dt, float dx) {
  const float alpha = nu * dt / (dx * dx);
  Velocity out = sameShape(u);
  forEachCell(u.u, [&](int i, int j) {
    const Vec2f c = velocityAt(u, i, j), e = velocityAt(u, i + 1, j), w = velocityAt(u, i - 1, j);
    const Vec2f n = velocityAt(u, i, j + 1), s = velocityAt(u, i, j - 1);
    const float sx = e.x + w.x + n.x + s.x, sy = e.y + w.y + n.y + s.y;
    out.u(j, i) = c.x + alpha * (sx - 4.0f * c.x);
    out.v(j, i) = c.y + alpha * (sy - 4.0f * c.y);
  });
  return out;
}

void applyJet(Velocity& u, Grid& rho, float x, float y, float radius, float ju, float jv, float rho0) {
  const float cells = float(u.u.cols());
  forEachCell(u.u, [&](int i, int j) {
    const float px = (float(i) + 0.5f) / cells, py = (float(j) + 0.5f) / cells;
    if (std::sqrt((px - x) * (px - x) + (py - y) * (py - y)) <= radius) u.u(j, i) = ju, u.v(j, i) = jv, rho(j, i) = rho0;
  });
}

void stir(Velocity& u, float bx, float by, float bdx, float bdy, float radius, float gain, bool erase) {
  const float cells = float(u.u.cols());
  forEachCell(u.u, [&](int i, int j) {
    const float dx = ((float(i) + 0.5f) / cells - bx) / radius, dy = ((float(j) + 0.5f) / cells - by) / radius;
    const float s = std::max(0.0f, 1.0f - (dx * dx + dy * dy));
    const float w = s * s;
    if (erase) {
      u.u(j, i) *= 1.0f - w, u.v(j, i) *= 1.0f - w;
    } else {
      u.u(j, i) += gain * w * bdx, u.v(j, i) += gain * w * bdy;
    }
  });
}

Velocity walls(const Velocity& u) {
  Velocity out = u;
  const int nx = int(u.u.cols()), ny = int(u.u.rows());
  for (int j = 0; j < ny; ++j) out.u(j, 0) = out.u(j, nx - 1) = 0.0f;
  for (int i = 0; i < nx; ++i) out.v(0, i) = out.v(ny - 1, i) = 0.0f;
  return out;
}

// [listing projection-cpu]
Grid divergence(const Velocity& u, float dx) {
  Grid out(u.u.rows(), u.u.cols());
  forEachCell(out, [&](int i, int j) {
    const Vec2f ue = velocityAt(u, i + 1, j), uw = velocityAt(u, i - 1, j);
    const Vec2f un = velocityAt(u, i, j + 1), us = velocityAt(u, i, j - 1);
    out(j, i) = (ue.x - uw.x + un.y - us.y) / (2.0f * dx);
  });
  return out;
}

Grid jacobiStep(const Grid& phi, const Grid& div, float dx) {
  Grid out(phi.rows(), phi.cols());
  forEachCell(phi, [&](int i, int j) {
    const float far = scalarAt(phi, i + 2, j) + scalarAt(phi, i - 2, j) + scalarAt(phi, i, j + 2) + scalarAt(phi, i, j - 2);
    out(j, i) = 0.25f * far - dx * dx * div(j, i);
  });
  return out;
}

Velocity subtractGradient(const Velocity& u, const Grid& phi, float dx) {
  Velocity out = sameShape(u);
  forEachCell(phi, [&](int i, int j) {
    out.u(j, i) = u.u(j, i) - (scalarAt(phi, i + 1, j) - scalarAt(phi, i - 1, j)) / (2.0f * dx);
    out.v(j, i) = u.v(j, i) - (scalarAt(phi, i, j + 1) - scalarAt(phi, i, j - 1)) / (2.0f * dx);
  });
  return out;
}
// [/listing]

Velocity projectJacobi(const Velocity& u, float dx, int iterations) {
  const Grid div = divergence(u, dx);
  Grid phi = Grid::Zero(u.u.rows(), u.u.cols());
  for (int k = 0; k < iterations; ++k) phi = jacobiStep(phi, div, dx);
  return subtractGradient(u, phi, dx);
}

ExactProjection projectExact(const Velocity& u, float dx, double tolerance) {
  const int nx = int(u.u.cols()), ny = int(u.u.rows());
  const auto index = [nx](int i, int j) { return j * nx + i; };
  // -L: 4 / (4 dx^2) on the diagonal, -1 / (4 dx^2) for each mirrored neighbour two cells away
  // (duplicates add up, as L's stencil does when two reads land on one cell).
  const double w = 1.0 / (4.0 * double(dx) * dx);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(size_t(nx) * ny * 5);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int row = index(i, j);
      entries.emplace_back(row, row, 4.0 * w);
      entries.emplace_back(row, index(mirror(i + 2, nx), j), -w);
      entries.emplace_back(row, index(mirror(i - 2, nx), j), -w);
      entries.emplace_back(row, index(i, mirror(j + 2, ny)), -w);
      entries.emplace_back(row, index(i, mirror(j - 2, ny)), -w);
    }
  Eigen::SparseMatrix<double> minusL(nx * ny, nx * ny);
  minusL.setFromTriplets(entries.begin(), entries.end());

  const Grid div = divergence(u, dx);
  Eigen::VectorXd rhs(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) rhs[index(i, j)] = -double(div(j, i));
  rhs.array() -= rhs.mean();  // D u sums to zero up to rounding; L's range is exactly mean-free

  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
  cg.setTolerance(tolerance);
  cg.setMaxIterations(20 * nx * ny);
  cg.compute(minusL);
  Eigen::VectorXd x = cg.solve(rhs);
  x.array() -= x.mean();

  ExactProjection out;
  out.iterations = int(cg.iterations());
  out.residual = cg.error();
  out.phi = Grid(ny, nx);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) out.phi(j, i) = float(x[index(i, j)]);
  out.velocity = subtractGradient(u, out.phi, dx);
  return out;
}

double divergenceL2(const Velocity& u, float dx) {
  const Grid div = divergence(u, dx);
  return std::sqrt(div.cast<double>().square().sum()) * dx;
}

double checkerboard(const Grid& f) {
  const double mean = f.cast<double>().mean();
  double ai = 0, aj = 0, aij = 0, energy = 0;
  forEachCell(f, [&](int i, int j) {
    const double d = double(f(j, i)) - mean;
    const double si = (i % 2) ? -1.0 : 1.0, sj = (j % 2) ? -1.0 : 1.0;
    ai += si * d, aj += sj * d, aij += si * sj * d;
    energy += d * d;
  });
  if (!(energy > 0)) return 0;
  return (ai * ai + aj * aj + aij * aij) / (double(f.size()) * energy);
}

double TimeStepLimits::smallest() const { return of(binding()); }

TimeStepLimits::Which TimeStepLimits::binding() const {
  Which w = Acoustic;
  if (advective < of(w)) w = Advective;
  if (viscous < of(w)) w = Viscous;
  return w;
}

TimeStepLimits timeStepLimits(double dx, double c, double maxSpeed, double nu) {
  const double inf = std::numeric_limits<double>::infinity();
  return {c > 0 ? dx / c : inf, maxSpeed > 0 ? dx / maxSpeed : inf, nu > 0 ? dx * dx / (4 * nu) : inf};
}

const char* name(TimeStepLimits::Which w) {
  return w == TimeStepLimits::Acoustic ? "acoustic" : (w == TimeStepLimits::Advective ? "advective" : "viscous");
}

}  // namespace density_pressure
