#include "volume_view.h"

#include <cmath>

namespace going3d {

using sf::gl::Field;
using sf::gl::Program;

void declareViewParameters(sf::app::Registry& p) {
  declareCameraParameters(p);
  declareRenderParameters(p);
  p.addInt("picture_width", 1024, 16, 4096, "pixels", "the ray-cast picture's width headless (--png, --frames; times --scale): the paper's 1024");
  p.addInt("picture_height", 768, 16, 4096, "pixels", "the ray-cast picture's height headless: the paper's 768");
}

void bindSolids(const Program& p, const Obstacles3& o, double t) { bindObstacleShapes(p, o, t); }

Solids solidsOf(const Obstacles3& o, double t) {
  auto sample = [](const Sample3& s) {
    return SolidSample{s.phi, Eigen::Vector3f(s.gradient.x, s.gradient.y, s.gradient.z)};
  };
  Solids solids;
  if (o.terrain)
    solids.terrain = [ground = o.ground, sample](const Eigen::Vector3f& x) { return sample(terrainDistance(ground, {x.x(), x.y(), x.z()})); };
  if (o.stone)
    solids.stone = [ball = o.ball, t, sample](const Eigen::Vector3f& x) { return sample(stoneDistance(ball, {x.x(), x.y(), x.z()}, t)); };
  return solids;
}

Ray brushRay(const OrbitCamera& camera, const sf::app::Brush& brush, int width, int height) {
  return camera.rayThrough(brush.x * float(width), brush.y * float(width), width, height);
}

bool hitSphere(const Ray& ray, const Eigen::Vector3f& centre, float radius, float* t) {
  const Eigen::Vector3f oc = ray.origin - centre;
  const float b = oc.dot(ray.direction), c = oc.squaredNorm() - radius * radius;
  const float discriminant = b * b - c;  // |d| = 1
  if (discriminant < 0) return false;
  const float root = std::sqrt(discriminant);
  *t = -b - root > 0 ? -b - root : -b + root;  // from inside the sphere: where the ray leaves it
  return *t > 0;
}

bool stoneUnderBrush(const ObstacleField3d& field, const OrbitCamera& camera, int width, int height, const sf::app::Brush& brush) {
  const Obstacles3& o = field.obstacles();
  if (!o.stone || !o.ball.drag) return false;
  const Vec3 c = stoneCentre(o.ball, field.time());
  float t = 0;
  return hitSphere(brushRay(camera, brush, width, height), Eigen::Vector3f(c.x, c.y, c.z), o.ball.radius, &t);
}

bool dragStoneInView(ObstacleField3d& field, const OrbitCamera& camera, int width, int height, const sf::app::Brush& brush, double dt,
                     float maxSpeed, bool picked) {
  const Obstacles3& o = field.obstacles();
  if (!o.stone || !o.ball.drag) return false;
  const Vec3 c = stoneCentre(o.ball, field.time());
  const Eigen::Vector3f centre(c.x, c.y, c.z);
  sf::app::Brush before = brush;
  before.x -= brush.dx, before.y -= brush.dy;
  const Ray from = brushRay(camera, before, width, height), to = brushRay(camera, brush, width, height);
  float t = 0;
  if (!picked && !hitSphere(from, centre, o.ball.radius, &t)) return false;
  // the two rays' points on the horizontal plane y = c.y (a ray nearly parallel to it moves nothing)
  auto onPlane = [&](const Ray& r, Eigen::Vector3f* p) {
    if (std::abs(r.direction.y()) < 1e-6f) return false;
    const float s = (c.y - r.origin.y()) / r.direction.y();
    *p = r.at(s);
    return s > 0;
  };
  Eigen::Vector3f a, b;
  const bool moves = onPlane(from, &a) && onPlane(to, &b);
  const Eigen::Vector3f motion = moves ? Eigen::Vector3f(b - a) : Eigen::Vector3f::Zero();
  // ObstacleField3d::drag picks by the disc seen along z and moves in x and z: its own centre picks
  return field.drag(c.x, c.y, motion.x(), motion.z(), dt, maxSpeed);
}

VolumeView::VolumeView(const sf::gl::ShaderLibrary& shaders, Look look)
    : rayCaster_(shaders, look),
      fxaa_(shaders),
      copy_(Program::fullscreen(shaders, "lib/copy.frag")),
      points_(shaders, {"08_going_3d/points_3d.vert", "08_going_3d/points_3d.frag", "", "", {}, {}}) {}

// The caller's framebuffer and viewport, made opaque: the picture's alpha (the smoke's opacity,
// 1 - T) stays in the picture field, and a PNG of the framebuffer shows what the window shows.
void VolumeView::bindCallersTarget() const {
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
}

void VolumeView::buildPasses(Built how) {
  passes_.clear();
  rayCaster_.addPass(passes_, [this] { return frame_; }, how.shadows);
  if (how.fxaa) {
    fxaa_.addPass(passes_, [this]() -> const Field* { return &picture_; }, [this] { bindCallersTarget(); });
  } else {
    passes_.add("copy", [this] {
      bindCallersTarget();
      copy_.use();
      copy_.texture("u_field", 0, picture_.texture());
      sf::gl::drawFullscreenBound();
    }, 1);
  }
  built_ = how;
}

sf::gl::ColormapUse VolumeView::draw(const Field& volume, int channel, const sf::app::Registry& params, const ObstacleField3d* obstacles) {
  glGetIntegerv(GL_VIEWPORT, viewport_);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer_);
  const int w = viewport_[2], h = viewport_[3];
  if (picture_.width() != w || picture_.height() != h || !picture_.texture())
    picture_ = Field({w, h, 1, 4, sf::gl::Precision::F16, sf::gl::Filter::Linear, "picture"});
  const Built how{params.b("fxaa"), params.i("light_steps") > 0};
  if (!built_ || *built_ != how) buildPasses(how);
  frame_ = Frame{&volume, channel, cameraFrom(params), renderSettingsFrom(params), &picture_, {}};
  if (obstacles && obstacles->obstacles().any())
    frame_.solids = [shapes = obstacles->obstacles(), t = obstacles->time()](const Program& p) { bindSolids(p, shapes, t); };
  passes_.run();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  passes_.collect(false);
  return sf::gl::noColormap(rayCaster_.look() == Look::Smoke ? "ray-cast smoke, lit: no colour scale"
                                                            : "ray-cast liquid surface, shaded: no colour scale");
}

void VolumeView::drawParticles(const sf::gl::ParticleSet& particles, const sf::app::Registry& params, float brightness) {
  const OrbitCamera camera = cameraFrom(params);
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const float aspect = viewport[3] > 0 ? float(viewport[2]) / float(viewport[3]) : 1.0f;
  drawPoints(particles, camera.projection(aspect) * camera.view(), brightness);
}

void VolumeView::drawParticlesAlongZ(const sf::gl::ParticleSet& particles, float brightness) {
  Eigen::Matrix4f unitSquare = Eigen::Matrix4f::Zero();  // (x, y) in [0, 1]^2 to [-1, 1]^2, z dropped
  unitSquare(0, 0) = 2, unitSquare(0, 3) = -1;
  unitSquare(1, 1) = 2, unitSquare(1, 3) = -1;
  unitSquare(3, 3) = 1;
  drawPoints(particles, unitSquare, brightness);
}

void VolumeView::drawPoints(const sf::gl::ParticleSet& particles, const Eigen::Matrix4f& clip, float brightness) {
  glEnable(GL_BLEND);
  glEnable(GL_PROGRAM_POINT_SIZE);  // points_3d.vert sets the size
  glBlendFunc(GL_ONE, GL_ONE);
  points_.use();
  points_.setMatrix4("u_clip", clip.data());
  points_.set("u_intensity", brightness);
  particles.drawPoints();
  glDisable(GL_PROGRAM_POINT_SIZE);
  glDisable(GL_BLEND);
}

std::vector<Program*> VolumeView::programs() {
  std::vector<Program*> all = rayCaster_.programs();
  for (Program* p : fxaa_.programs()) all.push_back(p);
  all.push_back(&points_);
  return all;
}

}  // namespace going3d
