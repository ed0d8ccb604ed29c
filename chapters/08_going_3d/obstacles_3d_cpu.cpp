#include "obstacles_3d_cpu.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "app/text.h"
#include "obstacles_cpu.h"     // chapter 07: obstacleDensity
#include "pic_flip_cpu.h"      // chapter 05: kWallGap

namespace going3d {

namespace {
constexpr float kTwoPi = 6.28318530717958647692f;
float dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float length3(Vec3 a) { return std::sqrt(dot3(a, a)); }
}  // namespace

float terrainHeight(const Terrain3& t, float x, float z) {
  float h = t.base;
  for (const Bump3& b : t.bumps) {
    const float dx = x - b.x, dz = z - b.z;
    h += b.height * std::exp(-(dx * dx + dz * dz) / (b.width * b.width));
  }
  return h;
}

Vec3 stoneCentre(const Stone3& s, double t) {
  Vec3 c{s.x + s.dragX, s.y, s.z + s.dragZ};
  if (s.path == StonePath::Circular) {
    const float a = kTwoPi * float(t / s.period);
    c.x += s.pathRadius * std::cos(a), c.z += s.pathRadius * std::sin(a);
  }
  return c;
}

Vec3 stoneVelocity(const Stone3& s, double t) {
  Vec3 u{s.dragU, 0, s.dragW};
  if (s.path == StonePath::Circular) {
    const float a = kTwoPi * float(t / s.period), speed = kTwoPi * s.pathRadius / s.period;
    u.x -= speed * std::sin(a), u.z += speed * std::cos(a);
  }
  return u;
}

Sample3 terrainDistance(const Terrain3& t, Vec3 p) {
  // h and its gradient, summed bump by bump in the shader's order
  float h = t.base, hx = 0, hz = 0;
  for (const Bump3& b : t.bumps) {
    const float dx = p.x - b.x, dz = p.z - b.z, w2 = b.width * b.width;
    const float e = b.height * std::exp(-(dx * dx + dz * dz) / w2);
    h += e, hx += -2.0f * dx / w2 * e, hz += -2.0f * dz / w2 * e;
  }
  const float norm = std::sqrt(1.0f + hx * hx + hz * hz);
  Sample3 s;
  s.phi = (p.y - h) / norm;
  s.gradient = {-hx / norm, 1.0f / norm, -hz / norm};
  return s;
}

Sample3 stoneDistance(const Stone3& st, Vec3 p, double t) {
  const Vec3 c = stoneCentre(st, t);
  const Vec3 d{p.x - c.x, p.y - c.y, p.z - c.z};
  const float r = length3(d);
  Sample3 s;
  s.phi = r - st.radius;
  s.gradient = r > 0 ? Vec3{d.x / r, d.y / r, d.z / r} : Vec3{0, 1, 0};
  s.velocity = stoneVelocity(st, t);
  return s;
}

Sample3 sampleObstacles3(const Obstacles3& o, Vec3 p, double t) {
  Sample3 s;
  if (o.terrain) s = terrainDistance(o.ground, p);
  if (o.stone) {
    const Sample3 b = stoneDistance(o.ball, p, t);
    if (b.phi < s.phi) s = b;
  }
  return s;
}

// ---- the scene --------------------------------------------------------------------------------

Obstacles3 readObstacles3(const sf::app::Scene& scene) {
  Obstacles3 o;
  if (scene.empty()) return o;
  if (const toml::node* node = scene.table().get("terrain")) {
    const toml::table* t = node->as_table();
    if (!t) scene.fail(*node, "'terrain' must be a table: [terrain]");
    scene.checkKeys(*t, {"base", "bump"});
    o.terrain = true;
    o.ground.base = float(scene.number(*t, "base", o.ground.base));
    if (const toml::node* list = t->get("bump")) {
      const toml::array* a = list->as_array();
      if (!a) scene.fail(*list, "'bump' must be an array of tables: [[terrain.bump]]");
      for (const auto& item : *a) {
        const toml::table* b = item.as_table();
        if (!b) scene.fail(item, "each [[terrain.bump]] must be a table");
        scene.checkKeys(*b, {"x", "z", "height", "width"});
        Bump3 bump;
        bump.x = float(scene.number(*b, "x", bump.x)), bump.z = float(scene.number(*b, "z", bump.z));
        bump.height = float(scene.number(*b, "height", bump.height));
        bump.width = float(scene.positive(*b, "width", bump.width));
        o.ground.bumps.push_back(bump);
      }
      if (int(o.ground.bumps.size()) > kMaxBumps3)
        scene.fail(*list, "at most " + std::to_string(kMaxBumps3) + " [[terrain.bump]]s (obstacle3d.glsl's array)");
    }
  }
  if (const toml::node* node = scene.table().get("stone")) {
    const toml::table* t = node->as_table();
    if (!t) scene.fail(*node, "'stone' must be a table: [stone]");
    scene.checkKeys(*t, {"x", "y", "z", "radius", "path", "path_radius", "period", "drag"});
    o.stone = true;
    Stone3& s = o.ball;
    for (auto [key, value] : {std::pair{"x", &s.x}, {"y", &s.y}, {"z", &s.z}}) {
      *value = float(scene.number(*t, key, *value));
      if (*value < 0 || *value > 1)
        scene.fail(*t->get(key), std::string("stone ") + key + " = " + sf::app::format("%g", double(*value)) + " lies outside the unit cube [0, 1]");
    }
    s.radius = float(scene.positive(*t, "radius", s.radius));
    const std::string path = scene.string(*t, "path", "none");
    if (path == "circular") s.path = StonePath::Circular;
    else if (path != "none") scene.fail(*t->get("path"), "stone path = '" + path + "': \"none\" or \"circular\"");
    s.pathRadius = float(scene.number(*t, "path_radius", s.pathRadius));
    s.period = float(scene.positive(*t, "period", s.period));
    if (const toml::node* drag = t->get("drag")) {
      if (!drag->is_boolean()) scene.fail(*drag, "stone drag must be true or false");
      s.drag = drag->as_boolean()->get();
    }
  }
  return o;
}

// ---- the passes' twins ------------------------------------------------------------------------

sf::cpu::Volume obstacleDensity3d(const Obstacles3& o, int n, double t, float rho0, float radiusCells) {
  const float dx = 1.0f / float(n);
  sf::cpu::Volume rho(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Sample3 s = sampleObstacles3(o, {(float(i) + 0.5f) * dx, (float(j) + 0.5f) * dx, (float(k) + 0.5f) * dx}, t);
        rho(i, j, k) = obstacles::obstacleDensity(s.phi, rho0, radiusCells, dx);
      }
  return rho;
}

void liquidBoundary3d(Velocity3d& u, const Obstacles3& o, double t) {
  const int n = u.u.nx;
  const float dx = 1.0f / float(n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Sample3 s = sampleObstacles3(o, {(float(i) + 0.5f) * dx, (float(j) + 0.5f) * dx, (float(k) + 0.5f) * dx}, t);
        if (s.phi >= dx) continue;
        float& a = u.u(i, j, k);
        float& b = u.v(i, j, k);
        float& c = u.w(i, j, k);
        if (s.phi < 0) {
          a = s.velocity.x, b = s.velocity.y, c = s.velocity.z;
          continue;
        }
        const float g = length3(s.gradient);
        if (g == 0) continue;
        const Vec3 nrm{s.gradient.x / g, s.gradient.y / g, s.gradient.z / g};
        const float normal = (a - s.velocity.x) * nrm.x + (b - s.velocity.y) * nrm.y + (c - s.velocity.z) * nrm.z;
        a -= normal * nrm.x, b -= normal * nrm.y, c -= normal * nrm.z;
      }
}

int pushOut3d(sf::cpu::Points& x, sf::cpu::Points& u, const Obstacles3& o, double t, int n) {
  const float dx = 1.0f / float(n), margin = kPushMargin3 * dx;
  const float lo = pic_flip::kWallGap * dx, hi = 1.0f - pic_flip::kWallGap * dx;
  int moved = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    Vec3 q{x(p, 0), x(p, 1), x(p, 2)};
    Sample3 s = sampleObstacles3(o, q, t);
    if (s.phi >= margin) continue;
    ++moved;
    for (int step = 0; step < kPushIterations3 && s.phi < margin; ++step) {  // Newton along n
      const float g = length3(s.gradient);
      if (g == 0) break;
      const float by = (margin - s.phi) / g;
      q = {std::clamp(q.x + by * s.gradient.x, lo, hi), std::clamp(q.y + by * s.gradient.y, lo, hi), std::clamp(q.z + by * s.gradient.z, lo, hi)};
      s = sampleObstacles3(o, q, t);
    }
    x(p, 0) = q.x, x(p, 1) = q.y, x(p, 2) = q.z;
    // no velocity into the obstacle, relative to it, at the point it now sits
    const float g = length3(s.gradient);
    if (g > 0) {
      const Vec3 nrm{s.gradient.x / g, s.gradient.y / g, s.gradient.z / g};
      const float approach = (u(p, 0) - s.velocity.x) * nrm.x + (u(p, 1) - s.velocity.y) * nrm.y + (u(p, 2) - s.velocity.z) * nrm.z;
      if (approach < 0) u(p, 0) -= approach * nrm.x, u(p, 1) -= approach * nrm.y, u(p, 2) -= approach * nrm.z;
    }
  }
  return moved;
}

int particlesInside3d(const sf::cpu::Points& x, const Obstacles3& o, double t) {
  int inside = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) inside += sampleObstacles3(o, {x(p, 0), x(p, 1), x(p, 2)}, t).phi < 0;
  return inside;
}

}  // namespace going3d
