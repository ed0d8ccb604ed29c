#include "pic_flip_cpu.h"

#include <algorithm>
#include <cmath>

namespace pic_flip {

using advection::Vec2;

float liquidMass(Kernel kernel, float radius, double perCell) {
  // A uniform fill splats m ppc l^2 kernelIntegral (chapter 04): m makes that 1.
  return float(1.0 / (double(perCell) * double(radius) * double(radius) * splatting::kernelIntegral(kernel)));
}

// ---- the walls' share of the kernel ---------------------------------------------------------
//
// The choice: the kernel's weight is integrated by the midpoint rule on a lattice of 8 x 8
// points in every cell, the lattice fixed to the grid (point (s, t) of cell (a, b) at
// (a + (s + 0.5)/8, b + (t + 0.5)/8) in cells). Seen from any cell centre the lattice is the
// same, so one table of weights serves every cell, and its sum over the whole plane is the
// denominator: inside + outside = 1 exactly for the quadrature (a cell far from the walls has
// exactly 0, one whose neighbourhood the walls cut in half has 1/2 by symmetry), rather than a
// fraction of the exact integral that the lattice's own error would push off.
namespace {
constexpr int kLattice = 8;
}

Grid wallFraction(int n, Kernel kernel, float radius) {
  // Cells of the lattice that a point within `radius` of a centre can lie in: |da| - 1/2 < radius.
  const int reach = int(std::ceil(radius)) + 1, side = 2 * reach + 1;
  // weight(da, db) = sum of W over the 64 points of the cell (da, db) cells from the centre.
  std::vector<double> weight(size_t(side) * side, 0.0);
  double plane = 0;
  for (int db = -reach; db <= reach; ++db)
    for (int da = -reach; da <= reach; ++da) {
      double sum = 0;
      for (int t = 0; t < kLattice; ++t)
        for (int s = 0; s < kLattice; ++s) {
          // offset of the point from the centre of cell (0, 0), in cells
          const double ox = da + (s + 0.5) / kLattice - 0.5, oy = db + (t + 0.5) / kLattice - 0.5;
          sum += splatting::kernelW(kernel, float(std::sqrt(ox * ox + oy * oy)), radius);
        }
      weight[size_t(db + reach) * side + size_t(da + reach)] = sum;
      plane += sum;
    }

  Grid f = Grid::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double nearest = std::min({i + 0.5, n - i - 0.5, j + 0.5, n - j - 0.5});  // to a wall, cells
      if (nearest >= radius) continue;  // the kernel ends before any wall: exactly 0
      double outside = 0;
      for (int db = -reach; db <= reach; ++db)
        for (int da = -reach; da <= reach; ++da) {
          const int a = i + da, b = j + db;
          if (a >= 0 && a < n && b >= 0 && b < n) continue;  // inside the box
          outside += weight[size_t(db + reach) * side + size_t(da + reach)];
        }
      f(j, i) = float(outside / plane);
    }
  return f;
}

Grid wallDensity(int n, Kernel kernel, float radius, float rho0) { return rho0 * wallFraction(n, kernel, radius); }

float restDensityOf(const Grid& density, const Grid& wallDensity) {
  const Grid total = wallDensity.size() ? Grid(density + wallDensity) : density;
  const float top = total.size() ? total.maxCoeff() : 0.0f;
  // No liquid yet (a scene that starts empty and pours): the units make a uniform fill 1.
  if (!(top > 0.0f)) return 1.0f;
  double sum = 0;
  long cells = 0;
  for (Eigen::Index k = 0; k < total.size(); ++k)
    if (total.data()[k] >= 0.9f * top) sum += total.data()[k], ++cells;
  return float(sum / double(cells));
}

// ---- forces and walls -----------------------------------------------------------------------

namespace {
// The EOS the eos form uses: the scene's gamma, rho0 and clamp with the one k of the parameters
// (Forces::k), so the two k can never disagree.
density_pressure::EquationOfState eosOf(const Forces& forces) {
  density_pressure::EquationOfState eos = forces.eos;
  eos.k = forces.k;
  return eos;
}
}  // namespace

Velocity applyForces(const GridState& grid, const Grid& wallDensity, const Forces& forces, float dt, float dx) {
  using density_pressure::pressureOf;
  using density_pressure::scalarAt;
  const int rows = int(grid.density.rows()), cols = int(grid.density.cols());
  // rho_t = rho + rho_walls: the density the pressure sees.
  const Grid total = wallDensity.size() ? Grid(grid.density + wallDensity) : grid.density;
  const density_pressure::EquationOfState eos = eosOf(forces);
  Velocity out{Grid(rows, cols), Grid(rows, cols)};
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      float ax, ay;  // the pressure's acceleration
      if (forces.pressure == Pressure::Paper) {
        // a = -k grad(rho_t), central differences, rho_t mirrored beyond the walls
        const float gx = (scalarAt(total, i + 1, j) - scalarAt(total, i - 1, j)) / (2.0f * dx);
        const float gy = (scalarAt(total, i, j + 1) - scalarAt(total, i, j - 1)) / (2.0f * dx);
        ax = -forces.k * gx;
        ay = -forces.k * gy;
      } else {
        // a = -grad(P(rho_t)) / rho_t, chapter 02's P; a thin cell divides by rho0 (an empty one
        // beside compressed liquid would take a push without bound)
        const float gx = (pressureOf(scalarAt(total, i + 1, j), eos) - pressureOf(scalarAt(total, i - 1, j), eos)) / (2.0f * dx);
        const float gy = (pressureOf(scalarAt(total, i, j + 1), eos) - pressureOf(scalarAt(total, i, j - 1), eos)) / (2.0f * dx);
        const float r = std::max(total(j, i), eos.rho0);
        ax = -gx / r;
        ay = -gy / r;
      }
      // u^{n+1} = u^n + dt (a + g), g = (0, -gravity)
      out.u(j, i) = grid.u(j, i) + dt * ax;
      out.v(j, i) = grid.v(j, i) + dt * (ay - forces.gravity);
    }
  return density_pressure::walls(out);
}

// ---- blend ------------------------------------------------------------------------------------

// [listing blend-cpu]
Vec2 picFlipBlend(Vec2 up, Vec2 oldGrid, Vec2 newGrid, float r) {
  const Vec2 pic = newGrid;                                                        // the grid's new velocity
  const Vec2 flip = {up.x + (newGrid.x - oldGrid.x), up.y + (newGrid.y - oldGrid.y)};  // u_p - du
  return {r * pic.x + (1.0f - r) * flip.x, r * pic.y + (1.0f - r) * flip.y};
}
// [/listing]

namespace {
// The grid's velocity at a position in domain units: chapter 01's bilinear sample, in cells.
Vec2 velocityAtPoint(const Velocity& u, Vec2 x, float cells) {
  const Vec2 p = {x.x * cells, x.y * cells};
  return {advection::sampleBilinear(u.u, p), advection::sampleBilinear(u.v, p)};
}
}  // namespace

void blend(const Points& positions, Points& velocities, const Velocity& before, const Velocity& after, float r, int n) {
  const float cells = float(n);
  for (Eigen::Index p = 0; p < positions.rows(); ++p) {
    const Vec2 x = {positions(p, 0), positions(p, 1)};
    const Vec2 u = picFlipBlend({velocities(p, 0), velocities(p, 1)}, velocityAtPoint(before, x, cells),
                                velocityAtPoint(after, x, cells), r);
    velocities(p, 0) = u.x;
    velocities(p, 1) = u.y;
  }
}

// ---- move -------------------------------------------------------------------------------------

// [listing move-cpu]
namespace {
// The domain [0, 1] on both axes, less kWallGap cells: a particle never sits on or beyond a wall.
Vec2 clampToDomain(Vec2 x, float cells) {
  const float gap = kWallGap / cells;
  return {std::clamp(x.x, gap, 1.0f - gap), std::clamp(x.y, gap, 1.0f - gap)};
}
}  // namespace

Vec2 moveParticle(Vec2 x, const Velocity& u, float dt, int n, Integrator integrator) {
  const float cells = float(n);
  if (integrator == Integrator::Euler) {
    const Vec2 v = velocityAtPoint(u, x, cells);
    return clampToDomain({x.x + dt * v.x, x.y + dt * v.y}, cells);
  }
  // the midpoint rule: half a step with the velocity here, a whole one with the velocity there
  const Vec2 v0 = velocityAtPoint(u, x, cells);
  const Vec2 mid = clampToDomain({x.x + 0.5f * dt * v0.x, x.y + 0.5f * dt * v0.y}, cells);
  const Vec2 v1 = velocityAtPoint(u, mid, cells);
  return clampToDomain({x.x + dt * v1.x, x.y + dt * v1.y}, cells);
}
// [/listing]

void move(Points& positions, const Velocity& u, float dt, int n, Integrator integrator) {
  for (Eigen::Index p = 0; p < positions.rows(); ++p) {
    const Vec2 x = moveParticle({positions(p, 0), positions(p, 1)}, u, dt, n, integrator);
    positions(p, 0) = x.x;
    positions(p, 1) = x.y;
  }
}

// ---- emitters ---------------------------------------------------------------------------------
//
// The generator: splitmix64 (Steele, Lea & Flood 2014) on the caller's 64-bit state, a few lines
// that give the same numbers on every compiler and library (std::uniform_real_distribution does
// not promise that), so a seed reproduces a pour. Uniform in the disk: radius R sqrt(u1) (the
// area inside radius s grows as s^2), angle 2 pi u2. The disk must lie inside the box (the scene
// reader's check); the next move clamps a particle anyway.
namespace {
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t& state) { return double(splitmix64(state) >> 11) * 0x1.0p-53; }  // [0, 1)
}  // namespace

Emission emit(const std::vector<Emitter>& emitters, std::vector<double>& owed, double dt, size_t room, std::uint64_t& rng) {
  const double pi = 3.141592653589793;
  owed.resize(emitters.size(), 0.0);
  std::vector<float> xy, uv;
  size_t left = room;
  bool full = false;
  for (size_t e = 0; e < emitters.size(); ++e) {
    const Emitter& em = emitters[e];
    owed[e] += em.rate * dt;
    const double whole = std::floor(owed[e]);
    owed[e] -= whole;  // the fraction waits for the next step
    const size_t due = size_t(whole), placed = std::min(due, left);
    if (due > placed) full = true;  // the rest is dropped: never over the buffer
    for (size_t k = 0; k < placed; ++k) {
      const double s = em.radius * std::sqrt(uniform01(rng)), angle = 2 * pi * uniform01(rng);
      xy.push_back(float(em.x + s * std::cos(angle)));
      xy.push_back(float(em.y + s * std::sin(angle)));
      uv.push_back(float(em.u));
      uv.push_back(float(em.v));
    }
    left -= placed;
  }
  Emission out;
  out.positions = Points(Eigen::Index(xy.size() / 2), 2);
  out.velocities = Points(Eigen::Index(uv.size() / 2), 2);
  std::copy(xy.begin(), xy.end(), out.positions.data());
  std::copy(uv.begin(), uv.end(), out.velocities.data());
  out.full = full;
  return out;
}

// ---- the whole step ---------------------------------------------------------------------------

StepResult step(Points& positions, Points& velocities, const Grid& wallDensity, const StepOptions& o, int n) {
  const float dx = 1.0f / float(n);
  StepResult result;
  result.before = splatting::normalise(
      splatting::splatDirect(positions, velocities, o.mass, o.kernel, o.radius, n));  // 1. splat: u^n
  result.after = applyForces(result.before, wallDensity, o.forces, o.dt, dx);      // 2., 3. forces, walls
  if (o.jacobi > 0) result.after = density_pressure::projectJacobi(result.after, dx, o.jacobi);  // 4.
  blend(positions, velocities, {result.before.u, result.before.v}, result.after, o.r, n);      // 5.
  move(positions, result.after, o.dt, n, o.integrator);                                          // 6.
  return result;
}

double soundSpeed(const Forces& forces, double rho) {
  if (forces.pressure == Pressure::Paper) return std::sqrt(double(forces.k) * std::max(rho, 0.0));
  return density_pressure::soundSpeedAt(eosOf(forces), rho);
}

double acousticDensity(const Grid& density, const Grid& walls, const Grid& extra) {
  Grid total = density;
  if (walls.size()) total += walls;
  if (extra.size()) total += extra;
  return density.size() ? double((density > 0).select(total, 0.0f).maxCoeff()) : 0.0;
}

// ---- measures ---------------------------------------------------------------------------------

double particleKineticEnergy(const Points& velocities, float mass) {
  double sum = 0;
  for (Eigen::Index p = 0; p < velocities.rows(); ++p)
    sum += double(velocities(p, 0)) * velocities(p, 0) + double(velocities(p, 1)) * velocities(p, 1);
  return 0.5 * double(mass) * sum;
}

double potentialEnergy(const Points& positions, float mass, float gravity) {
  double sum = 0;
  for (Eigen::Index p = 0; p < positions.rows(); ++p) sum += positions(p, 1);
  return double(mass) * double(gravity) * sum;
}

// The percentile by nearest rank: the smallest x of the low particles that at least 99 % of them
// do not pass (rank ceil(0.99 m) of m, counted from 1). No interpolation, so the front is the
// position of a particle.
double surgeFront(const Points& positions, double band) {
  std::vector<float> xs;
  for (Eigen::Index p = 0; p < positions.rows(); ++p)
    if (positions(p, 1) < band) xs.push_back(positions(p, 0));
  if (xs.empty()) return 0;
  const size_t rank = (99 * xs.size() + 99) / 100 - 1;  // ceil(0.99 m) - 1, in integers
  std::nth_element(xs.begin(), xs.begin() + std::ptrdiff_t(rank), xs.end());
  return xs[rank];
}

}  // namespace pic_flip
