#include "liquid_3d_cpu.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "density_pressure_cpu.h"  // chapter 02: pressureOf

namespace going3d {

// ---- the walls' share of the kernel -------------------------------------------------------------

Volume wallFraction3d(int n, Kernel kernel, float radius) {
  const int reach = int(std::ceil(radius)) + 1, side = 2 * reach + 1, L = kWallLattice3;
  // weight(a, b, c): W3 summed over the L^3 points of the cell (a, b, c) cells from the centre,
  // then its summed volume S(a, b, c) = the weights of the offsets <= (a, b, c), one larger a side.
  std::vector<double> S(size_t(side + 1) * (side + 1) * (side + 1), 0.0);
  auto at = [&](int a, int b, int c) -> double& { return S[(size_t(c) * (side + 1) + size_t(b)) * (side + 1) + size_t(a)]; };
  for (int c = 0; c < side; ++c)
    for (int b = 0; b < side; ++b)
      for (int a = 0; a < side; ++a) {
        double sum = 0;
        for (int t = 0; t < L; ++t)
          for (int s = 0; s < L; ++s)
            for (int q = 0; q < L; ++q) {
              const double ox = a - reach + (q + 0.5) / L - 0.5, oy = b - reach + (s + 0.5) / L - 0.5, oz = c - reach + (t + 0.5) / L - 0.5;
              sum += kernelW3d(kernel, float(std::sqrt(ox * ox + oy * oy + oz * oz)), radius);
            }
        at(a + 1, b + 1, c + 1) = sum + at(a, b + 1, c + 1) + at(a + 1, b, c + 1) + at(a + 1, b + 1, c) - at(a, b, c + 1) -
                                  at(a, b + 1, c) - at(a + 1, b, c) + at(a, b, c);
      }
  const double whole = at(side, side, side);
  // The weight of the offsets in [a0, a1] x [b0, b1] x [c0, c1] (table indices, inclusive).
  auto box = [&](int a0, int a1, int b0, int b1, int c0, int c1) {
    return at(a1 + 1, b1 + 1, c1 + 1) - at(a0, b1 + 1, c1 + 1) - at(a1 + 1, b0, c1 + 1) - at(a1 + 1, b1 + 1, c0) + at(a0, b0, c1 + 1) +
           at(a0, b1 + 1, c0) + at(a1 + 1, b0, c0) - at(a0, b0, c0);
  };
  Volume f(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double nearest = std::min({i + 0.5, n - i - 0.5, j + 0.5, n - j - 0.5, k + 0.5, n - k - 0.5});
        if (nearest >= radius) continue;  // the kernel ends before any wall
        // the offsets that stay inside the cube, as table indices
        const int a0 = std::max(0, reach - i), a1 = std::min(side - 1, reach + n - 1 - i);
        const int b0 = std::max(0, reach - j), b1 = std::min(side - 1, reach + n - 1 - j);
        const int c0 = std::max(0, reach - k), c1 = std::min(side - 1, reach + n - 1 - k);
        f(i, j, k) = float(1.0 - box(a0, a1, b0, b1, c0, c1) / whole);
      }
  return f;
}

Volume wallDensity3d(int n, Kernel kernel, float radius, float rho0) {
  Volume f = wallFraction3d(n, kernel, radius);
  f.values *= rho0;
  return f;
}

float restDensity3d(const Volume& density, const Volume& walls) {
  Eigen::ArrayXf total = density.values;
  if (walls.size()) total += walls.values;
  const float top = total.size() ? total.maxCoeff() : 0.0f;
  if (!(top > 0.0f)) return 1.0f;
  double sum = 0;
  long cells = 0;
  for (Eigen::Index c = 0; c < total.size(); ++c)
    if (total[c] >= 0.9f * top) sum += total[c], ++cells;
  return float(sum / double(cells));
}

// ---- forces and walls ---------------------------------------------------------------------------

Velocity3d applyForces3d(const Grid3d& grid, const Volume& walls, const Volume& obstacle, const Forces& forces, float dt, float dx) {
  const int n = grid.density.nx;
  Volume total = grid.density;  // rho_t = rho + rho_walls + rho_obstacle, in that order
  if (walls.size()) total.values += walls.values;
  if (obstacle.size()) total.values += obstacle.values;
  density_pressure::EquationOfState eos = forces.eos;
  eos.k = forces.k;
  const bool paper = forces.pressure == Pressure::Paper;
  // What the gradient is taken of: rho_t itself (paper) or its pressure (eos).
  Volume term = total;
  if (!paper)
    for (Eigen::Index c = 0; c < term.values.size(); ++c) term.values[c] = density_pressure::pressureOf(total.values[c], eos);
  Velocity3d out{Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float gx = (term.clamped(i + 1, j, k) - term.clamped(i - 1, j, k)) / (2.0f * dx);
        const float gy = (term.clamped(i, j + 1, k) - term.clamped(i, j - 1, k)) / (2.0f * dx);
        const float gz = (term.clamped(i, j, k + 1) - term.clamped(i, j, k - 1)) / (2.0f * dx);
        float ax, ay, az;
        if (paper) {
          ax = -forces.k * gx, ay = -forces.k * gy, az = -forces.k * gz;
        } else {
          const float r = std::max(total(i, j, k), eos.rho0);
          ax = -gx / r, ay = -gy / r, az = -gz / r;
        }
        // u^{n+1} = u^n + dt (a + g), g = (0, -gravity, 0); then no flow into a wall in its edge cells
        out.u(i, j, k) = (i == 0 || i == n - 1) ? 0.0f : grid.u(i, j, k) + dt * ax;
        out.v(i, j, k) = (j == 0 || j == n - 1) ? 0.0f : grid.v(i, j, k) + dt * (ay - forces.gravity);
        out.w(i, j, k) = (k == 0 || k == n - 1) ? 0.0f : grid.w(i, j, k) + dt * az;
      }
  return out;
}

// ---- move ---------------------------------------------------------------------------------------

namespace {
Vec3 clampToBox(Vec3 x, float cells) {
  const float gap = pic_flip::kWallGap / cells;
  return {std::clamp(x.x, gap, 1.0f - gap), std::clamp(x.y, gap, 1.0f - gap), std::clamp(x.z, gap, 1.0f - gap)};
}
Vec3 velocityAt(const Velocity3d& u, Vec3 x, float cells) {
  const float px = x.x * cells, py = x.y * cells, pz = x.z * cells;
  return {sampleTrilinear(u.u, px, py, pz), sampleTrilinear(u.v, px, py, pz), sampleTrilinear(u.w, px, py, pz)};
}
}  // namespace

Vec3 moveParticle3d(Vec3 x, const Velocity3d& u, float dt, int n, Integrator integrator) {
  const float cells = float(n);
  const Vec3 v0 = velocityAt(u, x, cells);
  if (integrator == Integrator::Euler) return clampToBox({x.x + dt * v0.x, x.y + dt * v0.y, x.z + dt * v0.z}, cells);
  // the midpoint rule: half a step with the velocity here, a whole one with the velocity there
  const Vec3 mid = clampToBox({x.x + 0.5f * dt * v0.x, x.y + 0.5f * dt * v0.y, x.z + 0.5f * dt * v0.z}, cells);
  const Vec3 v1 = velocityAt(u, mid, cells);
  return clampToBox({x.x + dt * v1.x, x.y + dt * v1.y, x.z + dt * v1.z}, cells);
}

void move3d(Points& x, const Velocity3d& u, float dt, int n, Integrator integrator) {
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const Vec3 q = moveParticle3d({x(p, 0), x(p, 1), x(p, 2)}, u, dt, n, integrator);
    x(p, 0) = q.x, x(p, 1) = q.y, x(p, 2) = q.z;
  }
}

void brushPush3d(Points& x, Points& u, float bx, float by, float dx, float dy, float radius, float dt, int n) {
  const float cells = float(n);
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float ox = x(p, 0) - bx, oy = x(p, 1) - by;
    const float q = std::min(1.0f, (ox * ox + oy * oy) / (radius * radius));
    const float share = (1.0f - q) * (1.0f - q);
    const Vec3 moved = clampToBox({x(p, 0) + share * dx, x(p, 1) + share * dy, x(p, 2)}, cells);
    x(p, 0) = moved.x, x(p, 1) = moved.y, x(p, 2) = moved.z;
    // mix(u, motion / dt, share), as GLSL's mix
    const float mu = dx / dt, mv = dy / dt;
    u(p, 0) = u(p, 0) + (mu - u(p, 0)) * share;
    u(p, 1) = u(p, 1) + (mv - u(p, 1)) * share;
    u(p, 2) = u(p, 2) + (0.0f - u(p, 2)) * share;
  }
}

// ---- seeding and jets ---------------------------------------------------------------------------

double LiquidRegion3::volume() const {
  if (ball) return 4.0 / 3.0 * 3.14159265358979323846 * double(radius) * radius * radius;
  return double(x1 - x0) * (y1 - y0) * (z1 - z0);
}

bool LiquidRegion3::contains(float px, float py, float pz) const {
  if (ball) return (px - x) * (px - x) + (py - y) * (py - y) + (pz - z) * (pz - z) <= radius * radius;
  return px >= x0 && px <= x1 && py >= y0 && py <= y1 && pz >= z0 && pz <= z1;
}

Seeding3 seedLiquid3d(const std::vector<LiquidRegion3>& regions, int n, int count, std::uint64_t seed) {
  Seeding3 out;
  double volume = 0;
  for (const LiquidRegion3& r : regions) volume += r.volume();
  if (regions.empty() || count <= 0 || !(volume > 0)) {
    out.positions = Points(0, 3), out.velocities = Points(0, 3);
    return out;
  }
  const double s = std::cbrt(volume / count);
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<float> jitter(-kSeedJitter3, kSeedJitter3);
  std::vector<float> xs, us;
  for (const LiquidRegion3& r : regions) {
    // the lattice over the region's bounding box: a whole number of spacings along each side
    const float lo[3] = {r.ball ? r.x - r.radius : r.x0, r.ball ? r.y - r.radius : r.y0, r.ball ? r.z - r.radius : r.z0};
    const float hi[3] = {r.ball ? r.x + r.radius : r.x1, r.ball ? r.y + r.radius : r.y1, r.ball ? r.z + r.radius : r.z1};
    int m[3];
    float h[3];
    for (int a = 0; a < 3; ++a) {
      m[a] = std::max(1, int(std::lround((hi[a] - lo[a]) / s)));
      h[a] = (hi[a] - lo[a]) / float(m[a]);
    }
    for (int c = 0; c < m[2]; ++c)
      for (int b = 0; b < m[1]; ++b)
        for (int a = 0; a < m[0]; ++a) {
          const float p[3] = {lo[0] + (float(a) + 0.5f + jitter(random)) * h[0], lo[1] + (float(b) + 0.5f + jitter(random)) * h[1],
                              lo[2] + (float(c) + 0.5f + jitter(random)) * h[2]};
          if (!r.contains(p[0], p[1], p[2])) continue;
          for (int q = 0; q < 3; ++q) xs.push_back(std::clamp(p[q], pic_flip::kWallGap / n, 1.0f - pic_flip::kWallGap / n));
          us.insert(us.end(), {r.u, r.v, r.w});
        }
  }
  const Eigen::Index rows = Eigen::Index(xs.size() / 3);
  out.positions = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(xs.data(), rows, 3);
  out.velocities = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(us.data(), rows, 3);
  out.mass = rows > 0 ? float(volume * double(n) * n * n / double(rows)) : 1.0f;
  return out;
}

namespace {
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform01(std::uint64_t& state) { return double(splitmix64(state) >> 11) * 0x1.0p-53; }
}  // namespace

Emission3 emit3d(const std::vector<JetEmitter3>& emitters, std::vector<double>& owed, double dt, size_t room, std::uint64_t& rng) {
  owed.resize(emitters.size(), 0.0);
  std::vector<float> xs, us;
  Emission3 out;
  for (size_t e = 0; e < emitters.size(); ++e) {
    const JetEmitter3& j = emitters[e];
    owed[e] += double(j.rate) * dt;
    const long due = long(std::floor(owed[e]));
    owed[e] -= double(due);
    const double speed = std::sqrt(double(j.u) * j.u + double(j.v) * j.v + double(j.w) * j.w);
    if (!(speed > 0)) throw std::invalid_argument("emit3d: an emitter needs a velocity");
    // the disc's frame: n along the velocity, e1 and e2 across it
    const double nx = j.u / speed, ny = j.v / speed, nz = j.w / speed;
    const bool alongX = std::abs(nx) > 0.9;
    const double hx = alongX ? 0 : 1, hy = alongX ? 1 : 0;  // a helper not parallel to n
    double e1x = ny * 0 - nz * hy, e1y = nz * hx - nx * 0, e1z = nx * hy - ny * hx;  // n x h
    const double l1 = std::sqrt(e1x * e1x + e1y * e1y + e1z * e1z);
    e1x /= l1, e1y /= l1, e1z /= l1;
    const double e2x = ny * e1z - nz * e1y, e2y = nz * e1x - nx * e1z, e2z = nx * e1y - ny * e1x;  // n x e1
    for (long p = 0; p < due; ++p) {
      if (xs.size() / 3 >= room) {
        out.full = true;
        break;
      }
      const double rr = j.radius * std::sqrt(uniform01(rng)), a = 2 * 3.14159265358979323846 * uniform01(rng), along = speed * dt * uniform01(rng);
      const double ca = rr * std::cos(a), sa = rr * std::sin(a);
      xs.insert(xs.end(), {float(j.x + ca * e1x + sa * e2x + along * nx), float(j.y + ca * e1y + sa * e2y + along * ny),
                           float(j.z + ca * e1z + sa * e2z + along * nz)});
      us.insert(us.end(), {j.u, j.v, j.w});
    }
  }
  const Eigen::Index rows = Eigen::Index(xs.size() / 3);
  out.positions = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(xs.data(), rows, 3);
  out.velocities = Eigen::Map<const Eigen::Array<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(us.data(), rows, 3);
  return out;
}

float jetMass(const JetEmitter3& e, int n) {
  const double speed = std::sqrt(double(e.u) * e.u + double(e.v) * e.v + double(e.w) * e.w);
  return float(3.14159265358979323846 * double(e.radius) * e.radius * speed * double(n) * n * n / double(e.rate));
}

double acousticDensity3d(const Volume& density, const Volume& walls, double obstacleShare) {
  double top = 0;
  for (Eigen::Index c = 0; c < density.values.size(); ++c)
    if (density.values[c] > 0) top = std::max(top, double(density.values[c]) + (walls.size() ? double(walls.values[c]) : 0.0));
  return top > 0 ? top + obstacleShare : 0.0;
}

// ---- a whole step -------------------------------------------------------------------------------

StepResult3 step3d(Points& x, Points& u, const Volume& walls, const StepOptions3& o, int n) {
  const float dx = 1.0f / float(n);
  StepResult3 r;
  r.before = normalise3d(splatDirect3d(x, u, o.kernel, o.radius, n), o.mass, weightGuard3d(o.kernel, o.radius));
  const double at = o.time + o.dt;  // the obstacles where the step ends
  const Volume obstacle = o.obstacles ? obstacleDensity3d(*o.obstacles, n, at, o.rho0, o.radius) : Volume();
  r.after = applyForces3d(r.before, walls, obstacle, o.forces, o.dt, dx);
  if (o.obstacles) liquidBoundary3d(r.after, *o.obstacles, at);
  blend3d(x, u, {r.before.u, r.before.v, r.before.w}, r.after, o.r);
  move3d(x, r.after, o.dt, n, o.integrator);
  if (o.obstacles) pushOut3d(x, u, *o.obstacles, at, n);
  return r;
}

}  // namespace going3d
