#include "obstacle_field.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "gl/pass.h"
#include "pic_flip.h"  // chapter 05's particlePass: the particles' feedback and their wall gap

namespace obstacles {

using GlField = sf::gl::Field;
using sf::gl::FieldSpec;
using sf::gl::Precision;
using sf::gl::Program;

void declareObstacleParameters(sf::app::Registry& p) {
  p.addChoice("obstacle_gradient", "fd", {"fd", "analytic"},
              "grad phi of the obstacles: fd centred differences on the grid (the paper's), analytic the shapes' own (a mask's is always fd)")
      .rebuilds();
  p.addFloat("drag_speed_max", 2, 0, 100, "domain/s", "the fastest a dragged obstacle moves: the mouse's velocity is clamped to it");
  p.addBool("show_obstacle", true, "draw the obstacles over the picture: shaded by their normal, outlined (over a liquid, the contact line light)");
  for (size_t k = p.all().size() - 3; k < p.all().size(); ++k) p.all()[k].group = "obstacles";
}

namespace {

// A float as a GLSL literal ("0.05", "4.0").
std::string glslFloat(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", double(v));
  std::string s = text;
  return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
}

// The sizes of the shapes' uniform arrays (obstacles.glsl), and whether the passes read the
// obstacle's velocity field.
std::map<std::string, std::string> shapeDefines(bool moves) {
  return {{"MAX_SHAPES", std::to_string(kMaxShapes)},
          {"MAX_BALLS", std::to_string(kMaxBalls)},
          {"MAX_HEIGHTS", std::to_string(kMaxHeights)},
          {"MOVES", moves ? "1" : "0"}};
}

FieldSpec spec(int n, int channels, const char* name) {
  return {n, n, 1, channels, Precision::F32, sf::gl::Filter::Nearest, name};
}

}  // namespace

ObstacleField::ObstacleField(const sf::gl::ShaderLibrary& shaders, std::vector<Shape> shapes, int n, GradientMode mode,
                             float rho0, float radiusCells)
    : shapes_(std::move(shapes)), n_(n), mode_(mode), rho0_(rho0), radiusCells_(radiusCells), shaders_(shaders) {
  if (int(shapes_.size()) > kMaxShapes) throw std::invalid_argument("ObstacleField: more than kMaxShapes shapes");
  const auto defines = shapeDefines(moves());
  field_ = GlField(spec(n, 4, "obstacle"));
  if (mode_ == GradientMode::FiniteDifference) phi_ = GlField(spec(n, 4, "obstacle"));
  if (moves()) velocity_ = GlField(spec(n, 2, "obstacle velocity"));
  fieldPass_ = Program::fullscreen(shaders_, "07_obstacles/obstacle_field.frag", defines);
  if (mode_ == GradientMode::FiniteDifference) gradientPass_ = Program::fullscreen(shaders_, "07_obstacles/obstacle_gradient.frag");
  smokePass_ = Program::fullscreen(shaders_, "07_obstacles/smoke_boundary.frag", defines);
  liquidPass_ = Program::fullscreen(shaders_, "07_obstacles/liquid_boundary.frag", defines);
  outline_ = Program::fullscreen(shaders_, "07_obstacles/outline.frag");
  targets_ = sf::gl::Framebuffer::make();
  if (hasMask()) {  // its distance texture now, its jump flood in the pass "mask distance"
    const Shape& mask = *std::find_if(shapes_.begin(), shapes_.end(), [](const Shape& s) { return s.kind == Kind::Mask; });
    if (mask.mask.rows() != n_ || mask.mask.cols() != n_)
      throw std::invalid_argument("ObstacleField: the mask must be sampled on the field's n x n cells");
    maskDistance_ = GlField(spec(n_, 1, "mask distance"));
    maskOwed_ = true;
  }
  sf::gl::checkError("ObstacleField");
}

// ---- the mask's distance: the jump flood ---------------------------------------------------------

// [listing jump-flood]
// Seeds from the mask, a round for each step of jumpFloodSteps (the twin's), then phi from the
// seeds found. Once: a mask does not change, so the pass finds nothing owed after its first run.
bool ObstacleField::updateMaskDistance() {
  if (!maskOwed_) return false;
  const Shape& mask = *std::find_if(shapes_.begin(), shapes_.end(), [](const Shape& s) { return s.kind == Kind::Mask; });
  GlField solid(spec(n_, 1, "mask"));
  solid.upload(mask.mask);
  sf::gl::PingPong seeds(spec(n_, 4, "jump flood seeds"));  // (nearest solid seed, nearest fluid seed)
  Program init = Program::fullscreen(shaders_, "07_obstacles/jump_flood_init.frag");
  Program round = Program::fullscreen(shaders_, "07_obstacles/jump_flood.frag");
  Program finish = Program::fullscreen(shaders_, "07_obstacles/jump_flood_finish.frag");
  init.use();
  init.texture("u_mask", 0, solid.texture());
  sf::gl::drawFullscreen(seeds.write());
  seeds.swap();
  round.use();
  for (int step : jumpFloodSteps(n_)) {
    round.texture("u_seeds", 0, seeds.read().texture());
    round.set("u_step", step);
    sf::gl::drawFullscreen(seeds.write());
    seeds.swap();
  }
  finish.use();
  finish.texture("u_seeds", 0, seeds.read().texture());
  finish.texture("u_mask", 1, solid.texture());
  finish.set("u_dx", 1.0f / float(n_));
  sf::gl::drawFullscreen(maskDistance_);
  maskGrid_ = maskDistance_.downloadChannel(0);
  // The shapes the CPU twins are given carry the GPU's distance, so that they see the same mask.
  for (Shape& s : shapes_)
    if (s.kind == Kind::Mask) s.maskDistance = maskGrid_;
  maskOwed_ = false;
  sf::gl::checkError("ObstacleField::updateMaskDistance");
  return true;
}
// [/listing]

// ---- the shapes and the field --------------------------------------------------------------------

void ObstacleField::bindShapes(const Program& p) const {
  const int count = int(shapes_.size());
  std::vector<int> kind(count), operation(count);
  std::vector<float> place, velocity, size, balls, heights;
  for (const Shape& s : shapes_) {
    kind[&s - shapes_.data()] = int(s.kind);
    operation[&s - shapes_.data()] = int(s.operation);
    const Vec2 at = positionAt(s, time_), v = velocityAt(s, time_);
    const float radians = s.angle * float(3.14159265358979323846 / 180);  // as obstacles_cpu.cpp turns it
    if (s.kind == Kind::Terrain)  // the heights are in the domain's frame: only how far it moved
      place.insert(place.end(), {at.x - s.x, at.y - s.y, 1, 0});
    else
      place.insert(place.end(), {at.x, at.y, std::cos(radians), std::sin(radians)});
    velocity.insert(velocity.end(), {v.x, v.y});
    switch (s.kind) {
      case Kind::Circle: size.insert(size.end(), {s.radius, 0, 0, 0}); break;
      case Kind::Box: size.insert(size.end(), {s.halfWidth, s.halfHeight, 0, 0}); break;
      case Kind::Capsule: size.insert(size.end(), {s.length, s.radius, 0, 0}); break;
      case Kind::Metaballs:
        size.insert(size.end(), {s.threshold, float(balls.size() / 3), float(s.balls.size()), 0});
        for (const Ball& b : s.balls) balls.insert(balls.end(), {b.dx, b.dy, b.r});
        break;
      case Kind::Terrain:
        size.insert(size.end(), {float(heights.size()), float(s.heights.size()), 0, 0});
        heights.insert(heights.end(), s.heights.begin(), s.heights.end());
        break;
      case Kind::Mask: size.insert(size.end(), {0, 0, 0, 0}); break;
    }
  }
  if (balls.size() / 3 > size_t(kMaxBalls) || heights.size() > size_t(kMaxHeights))
    throw std::invalid_argument("ObstacleField: more balls or heights than the shaders' arrays hold");
  p.set("u_shapeCount", count);
  if (count == 0) return;
  p.setInts("u_kind", kind.data(), count);
  p.setInts("u_operation", operation.data(), count);
  p.set("u_place", place.data(), count, 4);
  p.set("u_shapeVelocity", velocity.data(), count, 2);
  p.set("u_size", size.data(), count, 4);
  if (!balls.empty()) p.set("u_balls", balls.data(), int(balls.size() / 3), 3);
  if (!heights.empty()) p.set("u_heights", heights.data(), int(heights.size()), 1);
  // A texture is always bound to the mask's sampler, so that no pass samples an empty unit.
  p.texture("u_maskDistance", 7, maskDistance_.texture() ? maskDistance_.texture() : field_.texture());
}

bool ObstacleField::hasMask() const {
  return std::any_of(shapes_.begin(), shapes_.end(), [](const Shape& s) { return s.kind == Kind::Mask; });
}

bool ObstacleField::moves() const {
  return std::any_of(shapes_.begin(), shapes_.end(), [](const Shape& s) { return s.path != Path::None || s.drag; });
}

bool ObstacleField::updateField(double t) {
  const bool pathMoved = t != time_ && std::any_of(shapes_.begin(), shapes_.end(), [](const Shape& s) { return s.path != Path::None; });
  time_ = t;
  if (maskOwed_) throw std::logic_error("ObstacleField::updateField: the mask's distance first (updateMaskDistance)");
  if (made_ && !dirty_ && !pathMoved) return false;
  makeField();
  made_ = true;
  dirty_ = false;
  gradientOwed_ = mode_ == GradientMode::FiniteDifference;
  return true;
}

void ObstacleField::updateGradient() {
  if (!gradientOwed_) return;
  gradientPass_.use();
  gradientPass_.texture("u_field", 0, phi_.texture());
  gradientPass_.set("u_dx", 1.0f / float(n_));
  sf::gl::drawFullscreen(field_);
  gradientOwed_ = false;
  sf::gl::checkError("ObstacleField::updateGradient");
}

void ObstacleField::makeField() {
  const float dx = 1.0f / float(n_);
  GlField& first = mode_ == GradientMode::FiniteDifference ? phi_ : field_;
  // The field pass renders into `first` and, when a shape moves, the velocity (two targets).
  glBindFramebuffer(GL_FRAMEBUFFER, targets_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, first.texture(), 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, velocity_.texture(), 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(velocity_.texture() ? 2 : 1, buffers);
  glViewport(0, 0, n_, n_);
  fieldPass_.use();
  bindShapes(fieldPass_);
  fieldPass_.set("u_dx", dx);
  fieldPass_.set("u_rho0", rho0_);
  fieldPass_.set("u_radiusCells", radiusCells_);
  sf::gl::drawFullscreenBound();
  sf::gl::checkError("ObstacleField::updateField");
}

// ---- the mouse -----------------------------------------------------------------------------------

bool ObstacleField::drag(float x, float y, float dx, float dy, double dt, float maxSpeed, float reach) {
  Shape* nearest = nullptr;
  float best = reach;
  for (Shape& s : shapes_) {
    if (!s.drag) continue;
    const float away = std::max(0.0f, shapeDistance(s, {x, y}, time_).phi);  // 0 on or inside it
    if (away <= best) best = away, nearest = &s;
  }
  if (!nearest) return false;
  nearest->dragX += dx;
  nearest->dragY += dy;
  float u = dt > 0 ? float(dx / dt) : 0.0f, v = dt > 0 ? float(dy / dt) : 0.0f;
  const float speed = std::hypot(u, v);
  if (speed > maxSpeed) u *= maxSpeed / speed, v *= maxSpeed / speed;
  nearest->dragU = u;
  nearest->dragV = v;
  dirty_ = true;
  return true;
}

void ObstacleField::endStep() {
  for (Shape& s : shapes_) {
    if (s.dragU != 0 || s.dragV != 0) dirty_ = true;  // its velocity changes: the field must too
    s.dragU = s.dragV = 0;
  }
}

float ObstacleField::fastestSpeed() const {
  float fastest = 0;
  for (const Shape& s : shapes_) {
    const Vec2 v = velocityAt(s, time_);
    fastest = std::max(fastest, std::hypot(v.x, v.y));
  }
  return fastest;
}

// ---- the boundary passes -------------------------------------------------------------------------

void ObstacleField::smokeBoundary(sf::gl::PingPong& state, float rho0) {
  smokePass_.use();
  smokePass_.texture("u_state", 0, state.read().texture());
  smokePass_.texture("u_obstacle", 1, field_.texture());
  smokePass_.texture("u_obstacleVelocity", 2, (velocity_.texture() ? velocity_ : field_).texture());
  smokePass_.set("u_dx", 1.0f / float(n_));
  smokePass_.set("u_rho0", rho0);
  sf::gl::drawFullscreen(state.write());
  state.swap();
}

void ObstacleField::liquidBoundary(sf::gl::PingPong& velocity) {
  liquidPass_.use();
  liquidPass_.texture("u_velocity", 0, velocity.read().texture());
  liquidPass_.texture("u_obstacle", 1, field_.texture());
  liquidPass_.texture("u_obstacleVelocity", 2, (velocity_.texture() ? velocity_ : field_).texture());
  liquidPass_.set("u_dx", 1.0f / float(n_));
  sf::gl::drawFullscreen(velocity.write());
  velocity.swap();
}

const Program& ObstacleField::pushProgram(bool withPushed) {
  Program& p = withPushed ? pushFlagged_ : push_;
  if (!p.id()) {
    sf::gl::ProgramSources src = pic_flip::particlePass("07_obstacles/push_out.vert");
    for (const auto& [name, value] : shapeDefines(moves())) src.defines[name] = value;
    src.defines["PUSH_MARGIN"] = glslFloat(kPushMargin);
    src.defines["PUSH_ITERATIONS"] = std::to_string(kPushIterations);
    src.defines["PUSHED"] = withPushed ? "1" : "0";
    if (withPushed) src.feedback.push_back("newPushed");
    p = Program(shaders_, src);
  }
  return p;
}

void ObstacleField::pushOut(sf::gl::ParticleSet& particles) {
  const auto& attributes = particles.spec().attributes;
  const auto named = std::find_if(attributes.begin(), attributes.end(), [](const auto& a) { return a.name == "pushed"; });
  const bool withPushed = named != attributes.end();
  // Transform feedback writes its k-th varying into quantity k: "pushed" must come right after
  // position and velocity.
  if (withPushed && (named != attributes.begin() || named->components != 1))
    throw std::logic_error("ObstacleField::pushOut: \"pushed\" must be the particles' first attribute, one float");
  if (particles.size() == 0) return;
  const Program& p = pushProgram(withPushed);
  p.use();
  bindShapes(p);
  p.set("u_cells", float(n_));
  particles.update(p);
}

// ---- the picture ---------------------------------------------------------------------------------

void ObstacleField::drawOutline(const GlField* liquid, float threshold) {
  if (!made_) return;  // nothing to outline before the field is first made
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  outline_.use();
  outline_.texture("u_obstacle", 0, field_.texture());
  outline_.set("u_pixel", 1.0f / float(std::max(1, std::min(viewport[2], viewport[3]))));
  outline_.set("u_hasLiquid", int(liquid != nullptr));
  outline_.texture("u_liquid", 1, (liquid ? *liquid : field_).texture());
  outline_.set("u_threshold", threshold);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  sf::gl::drawFullscreenBound();
  glDisable(GL_BLEND);
}

// ---- what the tests and the dumps read -----------------------------------------------------------

const GlField& ObstacleField::field() const { return field_; }
const GlField* ObstacleField::velocity() const { return velocity_.texture() ? &velocity_ : nullptr; }
const Grid& ObstacleField::maskDistance() const { return maskGrid_; }

obstacles::Field ObstacleField::download() const {
  obstacles::Field f;
  f.phi = field_.downloadChannel(0);
  f.gradX = field_.downloadChannel(1);
  f.gradY = field_.downloadChannel(2);
  f.density = field_.downloadChannel(3);
  if (velocity_.texture()) {
    f.velocity.u = velocity_.downloadChannel(0);
    f.velocity.v = velocity_.downloadChannel(1);
  } else {
    f.velocity.u = Grid::Zero(n_, n_);
    f.velocity.v = Grid::Zero(n_, n_);
  }
  return f;
}

std::vector<Program*> ObstacleField::programs() {
  std::vector<Program*> all;
  for (Program* p : {&fieldPass_, &gradientPass_, &smokePass_, &liquidPass_, &outline_, &push_, &pushFlagged_})
    if (p->id()) all.push_back(p);
  return all;
}

size_t ObstacleField::textureBytes() const { return field_.bytes() + phi_.bytes() + velocity_.bytes() + maskDistance_.bytes(); }

}  // namespace obstacles
