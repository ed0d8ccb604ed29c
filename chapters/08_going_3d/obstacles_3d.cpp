#include "obstacles_3d.h"

#include <algorithm>
#include <cmath>

#include "app/text.h"
#include "gl/volume.h"
#include "pic_flip_cpu.h"  // kWallGap

namespace going3d {

namespace {
std::string literal(float v) {
  const std::string s = sf::app::format("%.9g", double(v));
  return s.find('.') == std::string::npos && s.find('e') == std::string::npos ? s + ".0" : s;
}
}  // namespace

ObstacleField3d::ObstacleField3d(const sf::gl::ShaderLibrary& shaders, const Obstacles3& obstacles, int n, float rho0, float radiusCells)
    : obstacles_(obstacles), n_(n), rho0_(rho0), radius_(radiusCells) {
  density_ = sf::gl::Field({n, n, n, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "obstacle density"});
  densityPass_ = sf::gl::volumeProgram(shaders, "08_going_3d/obstacle3d_density.frag");
  boundaryPass_ = sf::gl::volumeProgram(shaders, "08_going_3d/obstacle3d_boundary.frag");
  sf::gl::ProgramSources src;
  src.vertex = "08_going_3d/obstacle3d_push.vert";
  src.feedback = {"newPosition", "newVelocity"};
  src.defines = {{"PUSH_MARGIN", literal(kPushMargin3)}, {"PUSH_ITERATIONS", std::to_string(kPushIterations3)},
                 {"WALL_GAP", literal(pic_flip::kWallGap)}};
  push_ = sf::gl::Program(shaders, src);
}

void bindObstacleShapes(const sf::gl::Program& p, const Obstacles3& o, double t) {
  p.set("u_hasTerrain", int(o.terrain));
  p.set("u_terrainBase", o.ground.base);
  std::vector<float> bumps;
  for (const Bump3& b : o.ground.bumps) bumps.insert(bumps.end(), {b.x, b.z, b.height, b.width});
  p.set("u_bumpCount", int(o.ground.bumps.size()));
  if (!bumps.empty()) p.set("u_bumps", bumps.data(), int(bumps.size() / 4), 4);
  p.set("u_hasStone", int(o.stone));
  const Vec3 c = stoneCentre(o.ball, t);
  p.set("u_stone", c.x, c.y, c.z, o.ball.radius);
}

void ObstacleField3d::bind(const sf::gl::Program& p) const {
  bindObstacleShapes(p, obstacles_, time_);
  const Vec3 u = stoneVelocity(obstacles_.ball, time_);
  p.set("u_stoneVelocity", u.x, u.y, u.z);
}

bool ObstacleField3d::update(double t) {
  const bool moving = obstacles_.stone && obstacles_.ball.path != StonePath::None;
  const bool moved = !drawn_ || dirty_ || (moving && t != time_);
  time_ = t;
  if (!moved) return false;
  densityPass_.use();
  bind(densityPass_);
  densityPass_.set("u_dx", float(1.0 / n_));
  densityPass_.set("u_rho0", rho0_);
  densityPass_.set("u_radius", radius_);
  sf::gl::drawVolume(density_);
  drawn_ = true, dirty_ = false;
  return true;
}

void ObstacleField3d::boundary(sf::gl::PingPong& velocity) {
  boundaryPass_.use();
  bind(boundaryPass_);
  boundaryPass_.texture("u_velocity", 0, velocity.read().texture(), GL_TEXTURE_3D);
  boundaryPass_.set("u_dx", float(1.0 / n_));
  sf::gl::drawVolume(velocity.write());
  velocity.swap();
}

void ObstacleField3d::pushOut(sf::gl::ParticleSet& particles) {
  push_.use();
  bind(push_);
  push_.set("u_cells", float(n_));
  particles.update(push_);
}

bool ObstacleField3d::drag(float x, float y, float dx, float dy, double dt, float maxSpeed) {
  if (!obstacles_.stone || !obstacles_.ball.drag) return false;
  Stone3& s = obstacles_.ball;
  const Vec3 c = stoneCentre(s, time_);
  if ((x - c.x) * (x - c.x) + (y - c.y) * (y - c.y) > s.radius * s.radius) return false;
  // the horizontal plane: the screen's x is x, its y is z, kept inside the cube
  const float nx = std::clamp(c.x + dx, s.radius, 1.0f - s.radius), nz = std::clamp(c.z + dy, s.radius, 1.0f - s.radius);
  const float mx = nx - c.x, mz = nz - c.z;
  s.dragX += mx, s.dragZ += mz;
  const float step = float(std::max(dt, 1e-6));
  s.dragU = std::clamp(mx / step, -maxSpeed, maxSpeed), s.dragW = std::clamp(mz / step, -maxSpeed, maxSpeed);
  dirty_ = true;
  return true;
}

void ObstacleField3d::endStep() {
  Stone3& s = obstacles_.ball;
  if (s.dragU != 0 || s.dragW != 0) s.dragU = 0, s.dragW = 0, dirty_ = true;
}

float ObstacleField3d::stoneSpeed() const {
  if (!obstacles_.stone) return 0;
  const Vec3 u = stoneVelocity(obstacles_.ball, time_);
  return std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

}  // namespace going3d
