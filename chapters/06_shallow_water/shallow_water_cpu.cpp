#include "shallow_water_cpu.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "app/errors.h"

namespace shallow_water {

using density_pressure::scalarAt;

// ---- the walls' share of the splat --------------------------------------------------------------

Grid wallCorrection(int n, Kernel kernel, float radius) {
  return 1.0f / (1.0f - pic_flip::wallFraction(n, kernel, radius));
}

// ---- forces -------------------------------------------------------------------------------------

// [listing height-force-cpu]
Velocity heightForces(const Velocity& u, const Grid& h, const Grid& ground, float g, Vec2 force, float dt, float dx) {
  const Grid surface = h + ground;  // s = h + b, the "surface" field
  Velocity out{Grid(h.rows(), h.cols()), Grid(h.rows(), h.cols())};
  for (int j = 0; j < int(h.rows()); ++j)
    for (int i = 0; i < int(h.cols()); ++i) {
      // -g grad(s), central over two cells, s mirrored beyond the walls (heightForce() in GLSL)
      const float dsdx = (scalarAt(surface, i + 1, j) - scalarAt(surface, i - 1, j)) / (2.0f * dx);
      const float dsdy = (scalarAt(surface, i, j + 1) - scalarAt(surface, i, j - 1)) / (2.0f * dx);
      out.u(j, i) = u.u(j, i) + dt * (-g * dsdx + force.x);
      out.v(j, i) = u.v(j, i) + dt * (-g * dsdy + force.y);
    }
  return out;
}
// [/listing]

Velocity userForce(const Velocity& u, Vec2 force, float dt) {
  Velocity out{Grid(u.u.rows(), u.u.cols()), Grid(u.u.rows(), u.u.cols())};
  for (int j = 0; j < int(u.u.rows()); ++j)
    for (int i = 0; i < int(u.u.cols()); ++i) {
      out.u(j, i) = u.u(j, i) + dt * force.x;
      out.v(j, i) = u.v(j, i) + dt * force.y;
    }
  return out;
}

// ---- the two steps ------------------------------------------------------------------------------

StepResult stepParticles(ParticleState& p, const Grid& ground, const Grid& correction, const StepOptions& o, int n) {
  const float dx = 1.0f / float(n);
  StepResult result;
  // 1. splat: each particle's mass m h_p (chapter 04's splat with a mass per particle)
  result.before = splatting::normalise(
      splatting::splatDirect(p.positions, p.velocities, o.mass, o.kernel, o.radius, n, &p.heights));
  // 2. forces on h = h_raw x the walls' share given back
  result.height = o.wallCorrection && correction.size() ? Grid(result.before.density * correction) : result.before.density;
  const Velocity before{result.before.u, result.before.v};
  result.after = heightForces(before, result.height, ground, o.gravity, {0, 0}, o.dt, dx);
  result.after = userForce(result.after, o.force, o.dt);                           //    the force effect's f
  result.after = density_pressure::walls(result.after);                            // 3. walls
  pic_flip::blend(p.positions, p.velocities, before, result.after, o.r, n);        // 4. blend
  pic_flip::move(p.positions, result.after, o.dt, n, o.integrator);                // 5. move
  return result;
}

void stepEulerian(GridWater& w, const Grid& ground, const StepOptions& o) {
  const int n = int(w.h.cols());
  const float dx = 1.0f / float(n);
  // 1. u* = u carried by itself (chapter 02)
  const Velocity advected = density_pressure::advectVelocity(w.u, o.dt / dx, o.velocityScheme, o.limiter);
  // 2. the height's continuity with u* (chapter 02's, no clamp), then a cell may dry but not go below
  w.h = density_pressure::continuity(w.h, advected, o.dt, dx, o.continuity, false, 1.0f).max(0.0f);
  // 3. forces on u*, walls
  w.u = density_pressure::walls(userForce(heightForces(advected, w.h, ground, o.gravity, {0, 0}, o.dt, dx), o.force, o.dt));
}

double timeStepLimit(double dx, double gravity, double maxHeight, double maxSpeed) {
  const double fastest = maxSpeed + std::sqrt(gravity * std::max(maxHeight, 0.0));
  return fastest > 0 ? dx / fastest : std::numeric_limits<double>::infinity();
}

// ---- the initial water --------------------------------------------------------------------------

namespace {
// Where a shape reaches, as [x0, x1] x [y0, y1].
void shapeExtent(const advection::Shape& s, double& x0, double& x1, double& y0, double& y1) {
  const double hx = s.kind == advection::Shape::Box ? s.width / 2 : s.radius;
  const double hy = s.kind == advection::Shape::Box ? s.height / 2 : s.radius;
  x0 = s.x - hx, x1 = s.x + hx, y0 = s.y - hy, y1 = s.y + hy;
}
}  // namespace

Water readWater(const sf::app::Scene& scene) {
  Water water;
  if (const toml::node* node = scene.table().get("water")) {
    const toml::table* t = node->as_table();
    if (!t) scene.fail(*node, "'water' must be a table: [water]");
    scene.checkKeys(*t, {"level"});
    water.level = scene.number(*t, "level", 0.0);
    if (water.level < 0) scene.fail(*t->get("level"), "water level must be 0 (no lake) or above, not " + std::to_string(water.level));
  }
  // Chapter 01's shapes, read only when the scene has some (without, chapter 01 would give its disk).
  const toml::node* shapes = scene.table().get("shape");
  if (!shapes) return water;
  water.shapes = advection::readShapes(scene);
  const toml::array& list = *shapes->as_array();  // readShapes has checked it is one
  for (size_t k = 0; k < water.shapes.size(); ++k) {
    const advection::Shape& s = water.shapes[k];
    if (s.value < 0)
      scene.fail(*list.get(k), "a negative initial height: this shape's value is " + std::to_string(s.value) +
                                   " (the height it adds, 0 or above)");
    double x0, x1, y0, y1;
    shapeExtent(s, x0, x1, y0, y1);
    const double slack = 1e-9;  // a box that ends on a wall is inside
    if (x0 < -slack || x1 > 1 + slack || y0 < -slack || y1 > 1 + slack)
      scene.fail(*list.get(k), "this shape reaches outside the box [0, 1] x [0, 1]");
  }
  return water;
}

double initialHeight(const Water& water, const Ground& ground, double x, double y) {
  const double lake = water.level > 0 ? std::max(water.level - groundAt(ground, x, y), 0.0) : 0.0;
  return lake + advection::dyeAt(water.shapes, x, y);
}

Grid initialHeightGrid(const Water& water, const Ground& ground, int n) {
  Grid h(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) h(j, i) = float(initialHeight(water, ground, (i + 0.5) / n, (j + 0.5) / n));
  return h;
}

ParticleState seedWater(const Water& water, const Ground& ground, int particlesAcross, std::uint64_t seed, size_t limit) {
  // The height at the position as the particle will store it (float), so no particle is kept
  // whose stored position has no water.
  auto heightAt = [&](double x, double y) { return initialHeight(water, ground, double(float(x)), double(float(y))); };
  ParticleState p;
  p.positions = splatting::seedParticles([&](double x, double y) { return heightAt(x, y) > 0; }, particlesAcross, 1, seed,
                                         std::numeric_limits<size_t>::max());
  const size_t count = size_t(p.positions.rows());
  if (count > limit)
    throw sf::app::UsageError("the water needs " + std::to_string(count) + " particles, more than the " +
                              std::to_string(limit) + " the buffer holds (lower particles_across)");
  p.velocities = Points::Zero(p.positions.rows(), 2);
  p.heights = Points(p.positions.rows(), 1);
  for (Eigen::Index k = 0; k < p.positions.rows(); ++k) p.heights(k, 0) = float(heightAt(p.positions(k, 0), p.positions(k, 1)));
  return p;
}

// ---- the mesh -----------------------------------------------------------------------------------

// [listing mesh-normal-cpu]
Eigen::Vector3f meshNormal(const Grid& s, int i, int j, float dx, float heightScale) {
  const float dzdx = heightScale * (scalarAt(s, i + 1, j) - scalarAt(s, i - 1, j)) / (2.0f * dx);
  const float dzdy = heightScale * (scalarAt(s, i, j + 1) - scalarAt(s, i, j - 1)) / (2.0f * dx);
  return Eigen::Vector3f(-dzdx, -dzdy, 1.0f).normalized();
}
// [/listing]

Grid displaySmoothing(const Grid& h, int radius) {
  const float sigma = 0.5f * float(radius);
  std::vector<float> w(size_t(2 * radius + 1));
  float weights = 0;
  for (int k = -radius; k <= radius; ++k) weights += w[size_t(k + radius)] = radius == 0 ? 1.0f : std::exp(-float(k * k) / (2 * sigma * sigma));
  const int rows = int(h.rows()), cols = int(h.cols());
  auto along = [&](const Grid& in, int di, int dj) {
    Grid out(rows, cols);
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < cols; ++i) {
        float sum = 0;
        for (int k = -radius; k <= radius; ++k)
          sum += w[size_t(k + radius)] * in(std::clamp(j + k * dj, 0, rows - 1), std::clamp(i + k * di, 0, cols - 1));
        out(j, i) = sum / weights;
      }
    return out;
  };
  return along(along(h, 1, 0), 0, 1);
}

// ---- measures -----------------------------------------------------------------------------------

double volume(const Grid& h, float dx) { return h.cast<double>().sum() * double(dx) * double(dx); }

double particleVolume(const Points& heights, int particlesAcross) {
  return heights.cast<double>().sum() / (double(particlesAcross) * double(particlesAcross));
}

double kineticEnergy(const Grid& h, const Velocity& u, float dx) {
  const auto hd = h.cast<double>(), ud = u.u.cast<double>(), vd = u.v.cast<double>();
  return 0.5 * (hd * (ud * ud + vd * vd)).sum() * double(dx) * double(dx);
}

double potentialEnergy(const Grid& h, const Grid& ground, float gravity, float dx) {
  const Eigen::ArrayXXd b = ground.cast<double>(), s = h.cast<double>() + b;
  return 0.5 * double(gravity) * (s * s - b * b).sum() * double(dx) * double(dx);
}

double surfaceDeviation(const Grid& h, const Grid& ground, double level, double wet) {
  double worst = 0;
  for (Eigen::Index k = 0; k < h.size(); ++k)
    if (h.data()[k] > wet) worst = std::max(worst, std::abs(double(h.data()[k]) + ground.data()[k] - level));
  return worst;
}

double frontX(const Grid& h, double wet) {
  const int n = int(h.cols());
  for (int i = n - 1; i >= 0; --i)
    if (h.col(i).cast<double>().mean() > wet) return (i + 0.5) / n;
  return 0;
}

// ---- the exact dam breaks -----------------------------------------------------------------------

// [listing ritter-cpu]
State1D ritter(double x, double t, double h0, double x0, double g) {
  if (t <= 0) return {x < x0 ? h0 : 0.0, 0.0};
  const double c0 = std::sqrt(g * h0), xi = (x - x0) / t;  // xi: the fan's self-similar variable
  if (xi <= -c0) return {h0, 0.0};                         // still water the rarefaction has not reached
  if (xi > 2 * c0) return {0.0, 0.0};                      // dry bed beyond the front
  const double c = c0 - xi / 2;
  return {4.0 / (9.0 * g) * c * c, 2.0 / 3.0 * (xi + c0)};
}
// [/listing]

// Stoker (1957), Water Waves, ch. 10.8; as written out in Delestre et al. (2013), SWASHES, §4.1.1.
// Left of the dam the rarefaction (a Riemann invariant u + 2c = 2 c_L carries the left state), on
// the right a bore into water of depth h_R at rest, the middle state (h_m, u_m) between them:
//   rarefaction    u_m = 2 (c_L - c_m),                          c = sqrt(g h)
//   bore (mass, momentum conserved across it, Rankine-Hugoniot, u_R = 0):
//                  u_m = (h_m - h_R) sqrt(g (h_m + h_R) / (2 h_m h_R)),   speed s = h_m u_m / (h_m - h_R)
// so h_m is the root of F(h) = 2 (c_L - sqrt(g h)) - (h - h_R) sqrt(g (h + h_R) / (2 h h_R)) in
// (h_R, h_L), where F falls monotonically: Newton's method from the middle, kept in the bracket.
State1D stoker(double x, double t, double hLeft, double hRight, double x0, double g) {
  if (t <= 0) return {x < x0 ? hLeft : hRight, 0.0};
  const double cL = std::sqrt(g * hLeft);
  auto F = [&](double h) { return 2 * (cL - std::sqrt(g * h)) - (h - hRight) * std::sqrt(g * (h + hRight) / (2 * h * hRight)); };
  double lo = hRight, hi = hLeft, hm = 0.5 * (hLeft + hRight);
  for (int it = 0; it < 100; ++it) {
    const double f = F(hm);
    if (f > 0) lo = hm; else hi = hm;  // F falls: the root is above where F > 0
    const double step = 1e-7 * hm;
    const double slope = (F(hm + step) - F(hm - step)) / (2 * step);
    double next = hm - f / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (std::abs(next - hm) <= 1e-15 * hLeft) { hm = next; break; }
    hm = next;
  }
  const double cm = std::sqrt(g * hm), um = 2 * (cL - cm);
  const double shock = hm * um / (hm - hRight);
  const double xi = (x - x0) / t;
  if (xi <= -cL) return {hLeft, 0.0};
  if (xi <= um - cm) {  // inside the rarefaction: as Ritter's fan
    const double c = (2 * cL - xi) / 3;
    return {c * c / g, 2.0 / 3.0 * (xi + cL)};
  }
  if (xi <= shock) return {hm, um};
  return {hRight, 0.0};
}

// ---- the 1D finite-volume reference -------------------------------------------------------------
//
// Conserved (h, q = h u) per cell. At each face, the hydrostatic reconstruction (Audusse, Bouchut,
// Bristeau, Klein & Perthame 2004): b* = max(b_L, b_R), h*_L = max(0, h_L + b_L - b*), h*_R likewise,
// the HLL flux of the reconstructed states, and the face's pressure correction g/2 (h^2 - h*^2)
// given to each side's cell: a lake at rest (h + b flat, u = 0) makes every cell's two faces equal.
// HLL (Harten, Lax & van Leer 1983) with Davis's wave speeds s_L = min(u_L - c_L, u_R - c_R),
// s_R = max(u_L + c_L, u_R + c_R), and next to a dry cell the dry front's speeds u -+ 2c (Toro 2001).
// Walls: a mirror cell beyond each (h, -u, b): the HLL mass flux through it is exactly zero.
namespace {
struct Flux {
  double h, q;
};
constexpr double kDry = 1e-9;

Flux hll(double hL, double uL, double hR, double uR, double g) {
  if (hL <= 0 && hR <= 0) return {0, 0};
  const double cL = std::sqrt(g * hL), cR = std::sqrt(g * hR);
  double sL = std::min(uL - cL, uR - cR), sR = std::max(uL + cL, uR + cR);
  if (hL <= 0) sL = uR - 2 * cR;  // a dry left: the wet side's front
  if (hR <= 0) sR = uL + 2 * cL;
  const Flux fL = {hL * uL, hL * uL * uL + 0.5 * g * hL * hL}, fR = {hR * uR, hR * uR * uR + 0.5 * g * hR * hR};
  if (sL >= 0) return fL;
  if (sR <= 0) return fR;
  const double d = sR - sL;
  return {(sR * fL.h - sL * fR.h + sL * sR * (hR - hL)) / d,
          (sR * fL.q - sL * fR.q + sL * sR * (hR * uR - hL * uL)) / d};
}
}  // namespace

Profile1D solve1D(Profile1D p, const std::vector<double>& groundIn, double g, double tEnd, double cfl) {
  const int n = int(p.h.size());
  const double dx = 1.0 / n;
  const std::vector<double> b = groundIn.empty() ? std::vector<double>(size_t(n), 0.0) : groundIn;
  p.u.resize(size_t(n), 0.0);  // no velocities given: at rest
  std::vector<double> h = p.h;
  std::vector<double> q(size_t(n), 0.0);
  for (int i = 0; i < n; ++i) q[i] = h[i] < kDry ? 0.0 : h[i] * p.u[i];
  auto velocity = [&](int i) { return h[i] < kDry ? 0.0 : q[i] / h[i]; };
  // flux into the face's right cell (toRight) and out of its left cell (fromLeft), per face 0..n
  std::vector<Flux> fromLeft(size_t(n) + 1), toRight(size_t(n) + 1);
  double t = 0;
  while (t < tEnd) {
    double fastest = 0;
    for (int i = 0; i < n; ++i) fastest = std::max(fastest, std::abs(velocity(i)) + std::sqrt(g * std::max(h[i], 0.0)));
    if (!(fastest > 0)) break;  // no water moves, nor can
    const double dt = std::min(cfl * dx / fastest, tEnd - t);
    for (int f = 0; f <= n; ++f) {
      // the cells either side; beyond a wall the mirror of the cell inside
      const int l = f == 0 ? 0 : f - 1, r = f == n ? n - 1 : f;
      const double hl = h[l], hr = h[r], bl = b[l], br = b[r];
      const double ul = f == 0 ? -velocity(l) : velocity(l);
      const double ur = f == n ? -velocity(r) : velocity(r);
      const double top = std::max(bl, br);
      const double hlStar = std::max(0.0, hl + bl - top), hrStar = std::max(0.0, hr + br - top);
      const Flux F = hll(hlStar, ul, hrStar, ur, g);
      fromLeft[f] = {F.h, F.q + 0.5 * g * (hl * hl - hlStar * hlStar)};
      toRight[f] = {F.h, F.q + 0.5 * g * (hr * hr - hrStar * hrStar)};
    }
    for (int i = 0; i < n; ++i) {
      h[i] -= dt / dx * (fromLeft[i + 1].h - toRight[i].h);
      q[i] -= dt / dx * (fromLeft[i + 1].q - toRight[i].q);
      if (h[i] < kDry) q[i] = 0, h[i] = std::max(h[i], 0.0);  // a dry cell holds no momentum
    }
    t += dt;
  }
  for (int i = 0; i < n; ++i) p.h[i] = h[i], p.u[i] = velocity(i);
  return p;
}

}  // namespace shallow_water
