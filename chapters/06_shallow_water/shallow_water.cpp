#include "shallow_water.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "app/effects.h"
#include "app/errors.h"
#include "app/text.h"
#include "density_pressure.h"  // chapter 02: its parameters' enums
#include "gl/canvas.h"
#include "gl/context.h"
#include "gl/paths.h"
#include "pic_flip.h"          // chapter 05: the particle passes (blend, move)
#include "splatting.h"         // chapter 04: its particle and speed displays

namespace shallow_water {

// What `./course run 06` runs without --scene: a lake over a bump, stirred by an oscillating force;
// on a software renderer (llvmpipe, no GPU) its 64^2 variant, which moves within seconds there.
const char* const kMainScene = "chapters/06_shallow_water/scenes/waves.toml";
const char* const kSmallScene = "chapters/06_shallow_water/scenes/waves_small.toml";

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

namespace {
constexpr double kWet = 1e-3;   // a cell holds water when h is above this (stats, the mesh's colour)
constexpr float kPi = 3.14159265358979f;
constexpr int kHeightQuantity = 2;  // the particles' h_p: after position and velocity
}  // namespace

void declareParameters(sf::app::Registry& p) {
  splatting::declareSplatParameters(p, "auto");
  p.addInt("resolution", 256, 16, 1024, "cells", "grid cells across the unit square (the paper's: 256)").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "the grids' storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addChoice("solver", "particles", {"particles", "eulerian"},
              "particles: the paper's, particles carry the height (it never diffuses); eulerian: h and u fields of the grid, "
              "chapter 02's advection and continuity")
      .rebuilds();
  p.addInt("particles_across", 203, 8, 1024, "particles",
           "the seeding lattice: this many particles across the box, one per lattice cell where there is water (203: 41,209 in a full box)")
      .rebuilds();
  p.addFloat("gravity", 9.81, 0, 100, "domain/s^2", "g, along the vertical (must be > 0; the domain is 1 m across: 9.81 is Earth's)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x dx / (max|u| + sqrt(g max h)), the gravity wave's limit");
  p.addFloat("dt", 1e-3, 0, 1, "s", "the time step when timestep = manual (must be > 0)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the limit");
  p.addFloat("r", 0.05, 0, 1, "", "PIC share of the blend: 1 pure PIC, 0 pure FLIP (particles only)");
  p.addChoice("integrator", "rk2", {"rk2", "euler"}, "the particles' move through u^{n+1}: the midpoint rule or one Euler step");
  p.addChoice("velocity_scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack"},
              "eulerian: the velocity's self-advection, chapter 02's")
      .rebuilds();
  p.addBool("limiter", true, "eulerian, maccormack: clamp to the neighbours' range (chapter 01's limiter)");
  p.addChoice("continuity", "conservative", {"advective", "conservative"},
              "eulerian: the height's step, chapter 02's: advective (semi-Lagrangian transport, then -h div u), conservative (donor-cell fluxes, volume kept)")
      .rebuilds();
  p.addChoice("display", "look", {"look", "split", "mesh", "height", "speed", "particles"},
              "look: the water as it looks (a smoothed surface, the sky reflected, the ground seen through by depth); the diagnostic "
              "views: split, the shaded mesh beside the height's colormap; mesh; height h; speed |u|; particles (coloured by speed)");
  p.addChoice("colormap", "viridis", {"viridis", "gray", "diverging"}, "how values become colours");
  p.addFloat("display_max", 0.25, 1e-3, 100, "", "the top of the colormap: height in domain units (the mesh's darkest water), speed in domain/s");
  p.addFloat("height_scale", 1, 0, 20, "", "the mesh and the look: heights drawn this many times taller");
  p.addInt("look_smoothing", 4, 0, 32, "cells",
           "the look: the depth smoothed for display by a Gaussian (sigma = half this radius, cut at it; 0: none); the solver "
           "reads the unsmoothed depth");
  p.addFloat("look_absorption", 8, 0, 200, "1/domain", "the look: Beer-Lambert's sigma for green along the path through the water "
             "(red x 2.2, blue x 0.6): higher, deep water hides its ground sooner");
  p.addFloat("camera_yaw", 30, -360, 360, "degrees", "the mesh's camera: turned about the vertical (0: from the south, y = 0)");
  p.addFloat("camera_pitch", 40, 5, 89, "degrees", "the mesh's camera: above the horizon");
  p.addFloat("camera_distance", 1.9, 0.5, 10, "domain", "the mesh's camera: from the box's centre");
}

namespace {
void declareForce(sf::app::Registry& p) {
  p.addFloat("force_x", 0, -100, 100, "domain/s^2", "f along x, on all the water");
  p.addFloat("force_y", 0, -100, 100, "domain/s^2", "f along y, on all the water");
  p.addFloat("force_max", 2, 0, 100, "domain/s^2", "the force of a left-drag, along the drag");
  p.addFloat("force_period", 0, 0, 100, "s", "0: f constant; else f x sin(2 pi t / period)");
}
}  // namespace

std::vector<sf::app::EffectSpec> effects() {
  return {
      {"wall_correction",
       "particles: h_raw x 1 / (1 - wallFraction), the kernel's share the walls cut off given back (a texture, made once); "
       "off, a lake at rest runs into the walls",
       {}, true, nullptr},
      {"force", "the user's force on all the water: force_x, force_y on their schedule and the left-drag's (1 pass, u += dt f)",
       {}, true, declareForce},
  };
}

// ---- the mesh renderer ------------------------------------------------------------------------

namespace {

// The camera's place on a sphere around the box's centre, z up; yaw 0 looks from the south.
Eigen::Vector3f eyeOf(float yawDegrees, float pitchDegrees, float distance) {
  const float yaw = yawDegrees * kPi / 180, pitch = pitchDegrees * kPi / 180;
  return {distance * std::cos(pitch) * std::sin(yaw), -distance * std::cos(pitch) * std::cos(yaw), distance * std::sin(pitch)};
}

// A perspective camera at eyeOf(...), looking at the box's centre.
Eigen::Matrix4f viewProjection(float yawDegrees, float pitchDegrees, float distance, float aspect) {
  const Eigen::Vector3f eye = eyeOf(yawDegrees, pitchDegrees, distance);
  const Eigen::Vector3f forward = (-eye).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f(0, 0, 1)).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye), view(1, 3) = -up.dot(eye), view(2, 3) = forward.dot(eye);
  const float fov = 40 * kPi / 180, f = 1 / std::tan(fov / 2), nearZ = 0.05f, farZ = 20;
  Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
  // The field of view spans the narrower side, so a tall viewport (split) still shows the box.
  projection(0, 0) = f / std::max(aspect, 1.0f);
  projection(1, 1) = f * std::min(aspect, 1.0f);
  projection(2, 2) = (farZ + nearZ) / (nearZ - farZ);
  projection(2, 3) = 2 * farZ * nearZ / (nearZ - farZ);
  projection(3, 2) = -1;
  return projection * view;
}

}  // namespace

// ---- what the solver holds --------------------------------------------------------------------

class ShallowWater::Impl {
 public:
  splatting::AtomicsSupport atomics;
  splatting::Method method = splatting::Method::Rasterizer;
  density_pressure::VelocityScheme scheme = density_pressure::VelocityScheme::SemiLagrangian;
  density_pressure::Continuity continuity = density_pressure::Continuity::Conservative;
  bool corrected = false;                   // the wall_correction effect is built (particles only)
  Kernel correctionKernel = Kernel::Exponential;  // what the correction was made for (kernel and
  float correctionRadius = 0;                     // radius change live: it is made again then)
  splatting::Splatter splatter;             // particles
  sf::gl::PingPong height;                  // eulerian: h
  Field transported, forward, backward;     // eulerian: advective continuity; maccormack
  Field ground, correction;                 // h_ground; the wall correction (the effect's)
  Field surface;                            // (s = h + h_ground, h)
  sf::gl::PingPong velocity;                // particles: "velocity new" u^{n+1}; eulerian: "velocity" u
  Field speed;                              // display = speed only
  Program surfacePass, forces, walls, dry, advect, correct, transport, continuityPass, blend, move;
  Program display, points, speedPass, meshPass;
  // The mesh is drawn offscreen with a depth buffer, then copied into the framebuffer that was
  // bound (the window's, or a PNG canvas), which has none; made when a mesh is first drawn.
  std::unique_ptr<sf::gl::Canvas> meshCanvas;
  // The look (display = look): its programs and fields, made when it is first drawn; its passes
  // are the picture's (picturePasses), timed apart from the step's.
  Program lookSmooth, lookPass;
  Field lookAlongX, lookSmoothed;  // the depth smoothed along x; then along y, as (h_s + h_ground, h_s)
  sf::gl::PassList look;
};

// The force effect: its program, made here, and its pass after the forces (force.frag, twin
// userForce); the solver's force() is f while it runs, and the left-drag pushes only then.
class ShallowWater::ForceEffect final : public sf::app::Effect {
 public:
  explicit ForceEffect(ShallowWater& s) : s_(s), push_(Program::fullscreen(s.shaders_, "06_shallow_water/force.frag")) {}
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage != Push) return;
    passes.add("force", [this] {
      sf::gl::PingPong& velocity = s_.impl_->velocity;
      const Vec2 f = s_.force();
      push_.use();
      push_.texture("u_velocity", 0, velocity.read().texture());
      push_.set("u_force", f.x, f.y);
      push_.set("u_dt", float(s_.stepDt_));
      sf::gl::drawFullscreen(velocity.write());
      velocity.swap();
    }, sf::gl::Reads{1});  // u^{n+1} at the cell
  }
  std::vector<Program*> programs() override { return {&push_}; }

 private:
  ShallowWater& s_;
  Program push_;
};

// The wall correction effect: its field, made here (and made again when the kernel or radius
// changes, updateCorrection), read by the surface pass; no pass of its own.
class ShallowWater::WallCorrectionEffect final : public sf::app::Effect {
 public:
  explicit WallCorrectionEffect(ShallowWater& s) : s_(s) {
    Impl& m = *s.impl_;
    m.corrected = true;
    m.correctionRadius = 0;  // not made yet: updateCorrection makes it
    m.correction = Field(sf::gl::FieldSpec{s.n_, s.n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "wall correction"});
    s.updateCorrection();
  }
  ~WallCorrectionEffect() override {  // the solver's impl_ outlives its effects
    Impl& m = *s_.impl_;
    m.corrected = false, m.correction = Field();
  }
  void addPasses(int, sf::gl::PassList&) override {}

 private:
  ShallowWater& s_;
};

ShallowWater::ShallowWater(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution")),
      impl_(std::make_unique<Impl>()),
      variant_(Variant(s.params.i("solver"))) {
  Impl& m = *impl_;
  if (!(params_.number("gravity") > 0))
    throw UsageError("gravity = " + params_.param("gravity").text() + ": g must be > 0 domain/s^2 (the water falls down its surface)");
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s (or timestep=auto)");
  m.atomics = splatting::atomicsSupport(s.gl);
  m.method = splatting::chosenMethod(params_, m.atomics);
  if (variant_ == Variant::Particles && m.method != splatting::Method::Rasterizer && !m.atomics.compute)
    throw UsageError(std::string("method=") + splatting::name(m.method) + ": " + m.atomics.why + "; use method=rasterizer");

  // The scene: its ground and water (bad input fails at its line). Without one, the main scene.
  const sf::app::Scene mainScene = s.scene.empty() ? sf::app::Scene::load((sf::sourceRoot() / kMainScene).string()) : sf::app::Scene();
  const sf::app::Scene& scene = s.scene.empty() ? mainScene : s.scene;
  const Ground ground = readGround(scene);
  const Water water = readWater(scene);
  level_ = water.level;
  groundGrid_ = groundGrid(ground, n_);

  const sf::gl::Precision precision = sf::gl::parsePrecision(params_.choice("precision"));
  const auto spec = [&](int channels, const char* name) {
    return sf::gl::FieldSpec{n_, n_, 1, channels, precision, sf::gl::Filter::Nearest, name};
  };
  auto build = [this](Program& p, const char* fragment) { fullscreen(p, fragment); };
  m.ground = Field(sf::gl::FieldSpec{n_, n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "ground"});
  m.ground.upload(groundGrid_);
  m.surface = Field(spec(2, "surface"));
  build(m.surfacePass, "06_shallow_water/surface.frag");
  build(m.forces, "06_shallow_water/forces.frag");
  build(m.walls, "02_density_pressure/walls.frag");
  build(m.display, "lib/display.frag");

  const std::vector<std::string> running = sf::app::activeEffects(effects(), params_);
  correctionGrid_ = Grid::Ones(n_, n_);

  if (variant_ == Variant::Particles) {
    const ParticleState seeded = seedWater(water, ground, params_.i("particles_across"), s.seed, size_t(1) << 22);
    particles_ = sf::gl::ParticleSet({std::max<size_t>(1, size_t(seeded.positions.rows())), 2, {{"height", 1}}, "particles"});
    particles_.upload(seeded.positions, seeded.velocities, {&seeded.heights});
    m.splatter = splatting::Splatter(shaders_, n_, precision, m.atomics);
    m.velocity = sf::gl::PingPong(spec(2, "velocity new"));
    m.velocity.read().fill(0);
    m.blend = Program(shaders_, pic_flip::particlePass("05_pic_flip_liquid/blend.vert"));
    m.move = Program(shaders_, pic_flip::particlePass("05_pic_flip_liquid/move.vert"));
    keep(m.blend);
    keep(m.move);
    m.splatter.splat(particles_, splatOptions());  // the grid the first step's dt is measured on
  } else {
    m.scheme = density_pressure::VelocityScheme(params_.i("velocity_scheme"));
    m.continuity = density_pressure::Continuity(params_.i("continuity"));
    m.height = sf::gl::PingPong(spec(1, "height"));
    m.velocity = sf::gl::PingPong(spec(2, "velocity"));
    m.height.read().upload(initialHeightGrid(water, ground, n_));
    m.velocity.read().fill(0);
    build(m.advect, "02_density_pressure/advect_velocity.frag");
    build(m.continuityPass, "02_density_pressure/continuity.frag");
    build(m.dry, "06_shallow_water/dry.frag");
    if (m.continuity == density_pressure::Continuity::Advective) {
      m.transported = Field(spec(1, "height transported"));
      build(m.transport, "01_advection/semi_lagrangian.frag");  // chapter 01's pass, on h
    }
    if (m.scheme == density_pressure::VelocityScheme::MacCormack) {
      m.forward = Field(spec(2, "velocity forward"));
      m.backward = Field(spec(2, "velocity backward"));
      build(m.correct, "02_density_pressure/velocity_maccormack.frag");
    }
  }
  for (const std::string& name : running) {
    if (name == "wall_correction" && variant_ == Variant::Particles) {  // the eulerian heights need none
      effectNames_.push_back(name);
      effects_.push_back(std::make_unique<WallCorrectionEffect>(*this));
    }
    if (name == "force") {
      effectNames_.push_back(name);
      effects_.push_back(std::make_unique<ForceEffect>(*this));
      pushing_ = true;
    }
  }
  computeSurface();  // the water as seeded, for the displays and stats before the first step
  measureLimits();
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= timeStepLimit(dx(), params_.number("gravity"), maxHeight_, maxSpeed_);
  buildStep();
}

ShallowWater::~ShallowWater() = default;

// The step: one line a pass, the particles variant's (the paper's) and the eulerian one's (only
// the passes the variant and its schemes need are built). Built again when the splat method
// switches live.
void ShallowWater::buildStep() {
  const Impl& m = *impl_;
  const bool particles = variant_ == Variant::Particles;
  const bool advective = m.continuity == density_pressure::Continuity::Advective;
  using sf::gl::Reads;  // each pass's read budget (gl/pass.h), counted in tests/06_shallow_water/read_count_test.cpp
  // [listing step]
  sf::app::Step step(passes_, effectNames_, effects_);
  step.pass("dt limits", [this] { limitDt(); }, Reads{0});  // from the last step's max h and max|u|
  if (particles) {  // chapter 04's splat, each particle's mass m h_p: the grid (h_raw, u^n, v^n, weight)
    step.pass(std::string("splat ") + splatting::name(m.method), [this] { impl_->splatter.accumulate(particles_, splatOptions()); },
              impl_->splatter.reads([this] { return splatOptions(); }));
    step.pass("normalise", [this] { impl_->splatter.normalise(); }, Reads{1});
  } else if (m.scheme == density_pressure::VelocityScheme::SemiLagrangian) {  // chapter 02's gas read as water
    step.pass("advect velocity", [this] { advectVelocity(); }, Reads{9});
  } else {
    step.pass("advect velocity: forward", [this] { advectForward(); }, Reads{9});
    step.pass("advect velocity: backward", [this] { advectBackward(); }, Reads{9});
    step.pass("advect velocity: correct", [this] { correctVelocity(); }, Reads{[this] { return params_.b("limiter") ? 11 : 3; }});
  }
  if (!particles) {  // the height carried by the new velocity
    if (advective) step.pass("continuity: transport", [this] { transportHeight(); }, Reads{9});
    step.pass("continuity", [this] { applyContinuity(); }, Reads{advective ? 5 : 10});
    step.pass("dry cells", [this] { dryCells(); }, Reads{1});
  }
  step.pass("surface", [this] { computeSurface(); }, Reads{m.corrected ? 3 : 2});  // (s, h): h_raw x the correction + h_ground
  step.pass("forces", [this] { applyForces(); }, Reads{5});  // u - dt g grad(h + h_ground): u, four surfaces
  step.effects(Push);  // force: u + dt f
  step.pass("walls", [this] { applyWalls(); }, Reads{1});
  if (particles) {  // chapter 05's passes; the particles' heights ride along unchanged
    step.pass("blend", [this] { blendGridIntoParticles(); },
              Reads{8, Reads::Particle}.plus(Reads{4, Reads::Particle, Reads::BufferValues}));  // u^n and u^{n+1} sampled; x_p, u_p
    step.pass("move", [this] { moveThroughGrid(); },
              Reads{[this] { return params_.choice("integrator") == "euler" ? 4 : 8; }, Reads::Particle}.plus(
                  Reads{4, Reads::Particle, Reads::BufferValues}));  // one or two samples of u^{n+1}; x_p, u_p
  }
  // [/listing]
}

void ShallowWater::beforeStep() {
  if (variant_ != Variant::Particles) return;
  updateCorrection();  // the kernel or the radius may have changed since the last step
  // The splat method switches live, as in chapter 05 (one the context lacks stays refused).
  const splatting::Method wanted = splatting::chosenMethod(params_, impl_->atomics);
  if (wanted != impl_->method && (wanted == splatting::Method::Rasterizer || impl_->atomics.compute)) {
    impl_->method = wanted;
    buildStep();
  }
}

void ShallowWater::step() {
  GridSolver::step();
  dragHeld_ = false;  // the window calls paint() again before the next step while the button is held
}

// ---- the passes -------------------------------------------------------------------------------

void ShallowWater::limitDt() {
  if (params_.choice("timestep") == "auto") measureLimits();
  stepDt_ = chooseDt();
  // Under a manual dt the limit is the one measured last (at start-up, or under dt = auto).
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= timeStepLimit(dx(), params_.number("gravity"), maxHeight_, maxSpeed_);
}

// Live, a change that takes a manual dt the water ran within its gravity-wave limit
// dx / (max|u| + sqrt(g max h)) beyond it (gravity raised, dt itself): the waves would outrun a
// cell a step. The limit is the water's now (read back here, once a change). A run started
// beyond it (a blow-up shown on purpose) is the learner's choice, and its changes are not refused.
std::string ShallowWater::refuseLive(const sf::app::Registry& params) const {
  if (params.choice("timestep") != "manual" || !withinLimits_) return "";
  double height = 0, speed = 0;
  if (variant_ == Variant::Particles) {
    const GridState g = impl_->splatter.readGrid();
    speed = sf::cpu::maxSpeed(g.u, g.v);
    height = (g.density.array() * correctionGrid_.array()).maxCoeff();
  } else {
    const auto c = sf::cpu::splitChannels(impl_->velocity.read().download(), n_, n_, 2);
    speed = sf::cpu::maxSpeed(c[0], c[1]);
    height = impl_->height.read().downloadChannel(0).maxCoeff();
  }
  const double dt = params.number("dt"), limit = timeStepLimit(dx(), params.number("gravity"), height, speed);
  if (dt <= limit) return "";
  return sf::app::format("timestep = manual, dt = %.3g s: with this value dt is above the water's gravity-wave limit "
                         "dx/(max|u| + sqrt(g h)), %.3g s, beyond which its waves outrun a cell a step; lower dt first, or "
                         "timestep = auto",
                         dt, limit);
}

namespace {
// Chapter 02's advection of `what` by `velocity` into `out`, `ratio` = dt / dx (negative: backward).
void carry(const Program& advect, const Field& what, const Field& velocity, Field& out, float ratio) {
  advect.use();
  advect.texture("u_field", 0, what.texture());
  advect.texture("u_velocity", 1, velocity.texture());
  advect.set("u_h", ratio);
  sf::gl::drawFullscreen(out);
}
}  // namespace

void ShallowWater::advectVelocity() {
  Impl& m = *impl_;
  carry(m.advect, m.velocity.read(), m.velocity.read(), m.velocity.write(), float(stepDt_ / dx()));
  m.velocity.swap();
}

void ShallowWater::advectForward() {
  Impl& m = *impl_;
  carry(m.advect, m.velocity.read(), m.velocity.read(), m.forward, float(stepDt_ / dx()));
}

void ShallowWater::advectBackward() {
  Impl& m = *impl_;
  carry(m.advect, m.forward, m.velocity.read(), m.backward, -float(stepDt_ / dx()));
}

void ShallowWater::correctVelocity() {  // chapter 02's MacCormack correction, on the water's velocity
  Impl& m = *impl_;
  density_pressure::correctMacCormack(m.correct, m.velocity, m.forward, m.backward, float(stepDt_ / dx()), params_.b("limiter"));
}

void ShallowWater::transportHeight() {
  Impl& m = *impl_;
  m.transport.use();
  m.transport.texture("u_field", 0, m.height.read().texture());
  m.transport.texture("u_velocity", 1, m.velocity.read().texture());
  m.transport.set("u_h", float(stepDt_ / dx()));
  sf::gl::drawFullscreen(m.transported);
}

void ShallowWater::applyContinuity() {
  Impl& m = *impl_;
  const bool advective = m.continuity == density_pressure::Continuity::Advective;
  m.continuityPass.use();
  m.continuityPass.texture("u_density", 0, (advective ? m.transported : m.height.read()).texture());
  m.continuityPass.texture("u_velocity", 1, m.velocity.read().texture());
  m.continuityPass.set("u_dt", float(stepDt_));
  m.continuityPass.set("u_dx", float(dx()));
  m.continuityPass.set("u_conservative", int(!advective));
  m.continuityPass.set("u_clamp", 0);  // water has no rest density to clamp around
  m.continuityPass.set("u_rho0", 1.0f);
  sf::gl::drawFullscreen(m.height.write());
  m.height.swap();
}

void ShallowWater::dryCells() {
  Impl& m = *impl_;
  m.dry.use();
  m.dry.texture("u_height", 0, m.height.read().texture());
  sf::gl::drawFullscreen(m.height.write());
  m.height.swap();
}

void ShallowWater::applyForces() {
  Impl& m = *impl_;
  const bool particles = variant_ == Variant::Particles;
  m.forces.use();
  m.forces.texture("u_velocity", 0, (particles ? m.splatter.gridField() : m.velocity.read()).texture());
  m.forces.set("u_fromGrid", int(particles));
  m.forces.texture("u_surface", 1, m.surface.texture());
  m.forces.set("u_gravity", params_.f("gravity"));
  m.forces.set("u_dt", float(stepDt_));
  m.forces.set("u_dx", float(dx()));
  sf::gl::drawFullscreen(m.velocity.write());
  m.velocity.swap();
}

void ShallowWater::applyWalls() {  // chapter 02's pass: no velocity into a wall in the edge cells
  density_pressure::applyWalls(impl_->walls, impl_->velocity);
}

void ShallowWater::blendGridIntoParticles() {
  Impl& m = *impl_;
  pic_flip::blendParticles(m.blend, particles_, m.splatter.gridField(), m.velocity.read(), float(n_), params_.f("r"));
}

void ShallowWater::moveThroughGrid() {
  Impl& m = *impl_;
  pic_flip::moveParticles(m.move, particles_, m.velocity.read(), float(stepDt_), float(n_), params_.i("integrator"));
}

void ShallowWater::updateCorrection() {
  Impl& m = *impl_;
  const Kernel kernel = Kernel(params_.i("kernel"));
  const float radius = params_.f("radius");
  if (!m.corrected || (kernel == m.correctionKernel && radius == m.correctionRadius)) return;
  correctionGrid_ = wallCorrection(n_, kernel, radius);
  m.correction.upload(correctionGrid_);
  m.correctionKernel = kernel, m.correctionRadius = radius;
}

void ShallowWater::computeSurface() {
  Impl& m = *impl_;
  m.surfacePass.use();
  m.surfacePass.texture("u_height", 0, (variant_ == Variant::Particles ? m.splatter.gridField() : m.height.read()).texture());
  m.surfacePass.texture("u_correction", 1, (m.corrected ? m.correction : m.ground).texture());
  m.surfacePass.set("u_corrected", int(m.corrected));
  m.surfacePass.texture("u_ground", 2, m.ground.texture());
  sf::gl::drawFullscreen(m.surface);
}

splatting::SplatOptions ShallowWater::splatOptions() const {
  splatting::SplatOptions o = splatting::splatOptions(params_, impl_->atomics, mass());
  o.method = impl_->method;
  o.massQuantity = kHeightQuantity;  // each particle's mass is m h_p
  return o;
}

float ShallowWater::mass() const {
  const double across = params_.number("particles_across");
  const double perCell = (across / n_) * (across / n_);  // particles a cell: the lattice cell is (n / across)^2 cells
  return pic_flip::liquidMass(Kernel(params_.i("kernel")), params_.f("radius"), perCell);
}

void ShallowWater::measureLimits() {
  Impl& m = *impl_;
  if (variant_ == Variant::Particles) {
    const GridState g = m.splatter.readGrid();
    maxSpeed_ = sf::cpu::maxSpeed(g.u, g.v);
    maxHeight_ = (g.density.array() * correctionGrid_.array()).maxCoeff();
  } else {
    const auto c = sf::cpu::splitChannels(m.velocity.read().download(), n_, n_, 2);
    maxSpeed_ = sf::cpu::maxSpeed(c[0], c[1]);
    maxHeight_ = m.height.read().downloadChannel(0).maxCoeff();
  }
}

double ShallowWater::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  const double limit = timeStepLimit(dx(), params_.number("gravity"), maxHeight_, maxSpeed_);
  // A box with no water and no flow has no limit: one step of a frame at 60 Hz.
  return std::isfinite(limit) ? params_.number("safety") * limit : 1.0 / 60;
}

Vec2 ShallowWater::force() const {
  if (!pushing_) return {0, 0};
  const double period = params_.number("force_period");
  const float schedule = period > 0 ? float(std::sin(2 * M_PI * time_ / period)) : 1.0f;
  Vec2 f{params_.f("force_x") * schedule, params_.f("force_y") * schedule};
  if (dragHeld_) f = {f.x + drag_.x, f.y + drag_.y};
  return f;
}

// ---- for the tests ----------------------------------------------------------------------------

ParticleState ShallowWater::readParticles() const {
  return {particles_.positions(), particles_.velocities(), particles_.download(kHeightQuantity)};
}

void ShallowWater::setParticles(const ParticleState& state) {
  if (variant_ != Variant::Particles) throw std::logic_error("setParticles: solver = eulerian has no particles");
  particles_.upload(state.positions, state.velocities, {&state.heights});
}

GridState ShallowWater::readGrid() const {
  if (variant_ == Variant::Particles) return impl_->splatter.readGrid();
  GridState g;
  g.density = impl_->height.read().downloadChannel(0);
  const auto c = sf::cpu::splitChannels(impl_->velocity.read().download(), n_, n_, 2);
  g.u = c[0], g.v = c[1];
  g.weight = Grid::Ones(n_, n_);
  return g;
}

Grid ShallowWater::readHeight() const { return impl_->surface.downloadChannel(1); }

Velocity ShallowWater::readNewVelocity() const {
  const auto c = sf::cpu::splitChannels(impl_->velocity.read().download(), n_, n_, 2);
  return {c[0], c[1]};
}

void ShallowWater::setGridWater(const GridWater& water) {
  if (variant_ != Variant::Eulerian) throw std::logic_error("setGridWater: solver = particles has no height field");
  impl_->height.read().upload(water.h);
  impl_->velocity.read().upload(std::vector<const Grid*>{&water.u.u, &water.u.v});
}

StepOptions ShallowWater::options() const {
  StepOptions o;
  o.variant = variant_;
  o.kernel = Kernel(params_.i("kernel"));
  o.radius = params_.f("radius");
  o.mass = mass();
  o.gravity = params_.f("gravity");
  o.force = force();
  o.r = params_.f("r");
  o.integrator = pic_flip::Integrator(params_.i("integrator"));
  o.wallCorrection = impl_->corrected;
  o.velocityScheme = density_pressure::VelocityScheme(params_.i("velocity_scheme"));
  o.limiter = params_.b("limiter");
  o.continuity = density_pressure::Continuity(params_.i("continuity"));
  o.dt = float(stepDt_);
  return o;
}

size_t ShallowWater::textureBytes() const {
  const Impl& m = *impl_;
  size_t b = m.splatter.bytes() + m.ground.bytes() + m.correction.bytes() + m.surface.bytes() + m.transported.bytes() +
             m.forward.bytes() + m.backward.bytes() + m.speed.bytes();
  b += 2 * (m.height.read().bytes() + m.velocity.read().bytes());
  return b;
}

// ---- what the user sees -----------------------------------------------------------------------

Program& ShallowWater::program(Program& p, const sf::gl::ProgramSources& sources) {
  if (!p.id()) keep(p = Program(shaders_, sources));
  return p;
}

void ShallowWater::paint(const sf::app::Brush& b) {
  if (b.erase) {  // right-drag: orbit the camera, half a turn across the box
    yawTurn_ -= 180 * b.dx;
    pitchTurn_ = std::clamp(pitchTurn_ - 90 * b.dy, 5 - params_.f("camera_pitch"), 89 - params_.f("camera_pitch"));
    return;
  }
  // Left-drag: the whole water pushed along the drag at force_max while the button is held (the
  // force effect's push: without it the drag does nothing); a drag that pauses keeps its last direction.
  if (!pushing_) return;
  const float length = std::hypot(b.dx, b.dy);
  if (length > 0) drag_ = {params_.f("force_max") * b.dx / length, params_.f("force_max") * b.dy / length};
  dragHeld_ = true;
}

sf::gl::ColormapUse ShallowWater::drawHeight() {
  const int colormap = int(params_.number("colormap"));
  return sf::gl::drawColormap(impl_->display, impl_->surface, 1, 0.0f, params_.f("display_max"), colormap).labelled("depth h (domain)");
}

namespace {
// Draws the grid's (n - 1)^2 squares as triangles with `mesh` (its vertices from gl_VertexID),
// offscreen with a depth buffer so that near waves hide far ones, cleared to `background` first,
// then copies the picture into the framebuffer that was bound (the window's, or a PNG canvas,
// which have none), where its viewport was. `uniforms(aspect)` sets the program's uniforms.
void drawGridMesh(std::unique_ptr<sf::gl::Canvas>& canvas, const Program& mesh, int n, const Eigen::Vector3f& background,
                  const std::function<void(float)>& uniforms) {
  GLint framebuffer = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  const int width = std::max(1, viewport[2]), height = std::max(1, viewport[3]);
  if (!canvas || canvas->width() != width || canvas->height() != height)
    canvas = std::make_unique<sf::gl::Canvas>(width, height, /*depth=*/true);
  canvas->bind();
  glClearColor(background.x(), background.y(), background.z(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  mesh.use();
  uniforms(float(width) / float(height));
  glBindVertexArray(sf::gl::Context::current()->emptyVertexArray());  // the vertices come from gl_VertexID
  glDrawArrays(GL_TRIANGLES, 0, 6 * (n - 1) * (n - 1));
  glBindVertexArray(0);
  glDisable(GL_DEPTH_TEST);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, canvas->framebuffer());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(framebuffer));
  glBlitFramebuffer(0, 0, width, height, viewport[0], viewport[1], viewport[0] + width, viewport[1] + height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

const Eigen::Vector3f kLight = Eigen::Vector3f(-0.5f, -0.4f, 0.75f).normalized();  // towards the light: from the south-west, above
}  // namespace

void ShallowWater::drawMesh() {
  Impl& m = *impl_;
  Program& mesh = program(m.meshPass, {"06_shallow_water/mesh.vert", "06_shallow_water/mesh.frag", "", "", {}, {}});
  drawGridMesh(m.meshCanvas, mesh, n_, {0.08f, 0.08f, 0.09f}, [&](float aspect) {
    const Eigen::Matrix4f vp =
        viewProjection(params_.f("camera_yaw") + yawTurn_, params_.f("camera_pitch") + pitchTurn_, params_.f("camera_distance"), aspect);
    glUniformMatrix4fv(glGetUniformLocation(mesh.id(), "u_viewProjection"), 1, GL_FALSE, vp.data());
    mesh.texture("u_surface", 0, m.surface.texture());
    mesh.set("u_heightScale", params_.f("height_scale"));
    mesh.set("u_dx", float(dx()));
    mesh.set("u_cells", n_);
    mesh.set("u_light", kLight.x(), kLight.y(), kLight.z());
    mesh.set("u_depthMax", params_.f("display_max"));
    mesh.set("u_groundMin", float(groundGrid_.minCoeff()));
    mesh.set("u_groundMax", float(groundGrid_.maxCoeff()));
    mesh.set("u_wet", float(kWet));
  });
}

// ---- the look ---------------------------------------------------------------------------------

// The look's passes, the picture's own (picturePasses): the depth h smoothed for display along x,
// then along y (look_smooth.frag: a Gaussian of radius look_smoothing), then the mesh displaced
// by the smoothed surface and shaded (look.vert, look.frag: Fresnel's blend of the sky and the
// ground seen through the water). They read the surface pass's (s, h) and write only their own
// fields: the step never reads them.
void ShallowWater::buildLook() {
  Impl& m = *impl_;
  fullscreen(m.lookSmooth, "06_shallow_water/look_smooth.frag");
  program(m.lookPass, {"06_shallow_water/look.vert", "06_shallow_water/look.frag", "", "", {}, {}});
  m.lookAlongX = Field({n_, n_, 1, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "look: depth smoothed along x"});
  m.lookSmoothed = Field({n_, n_, 1, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "look: smoothed surface"});
  const auto smoothing = [this] { return 2 * params_.i("look_smoothing") + 1; };
  m.look.clear();
  m.look.add("look: smooth along x", [this] { smoothForLook(impl_->surface, impl_->lookAlongX, 0); }, sf::gl::Reads{smoothing});
  m.look.add("look: smooth along y", [this] { smoothForLook(impl_->lookAlongX, impl_->lookSmoothed, 1); },
             sf::gl::Reads{[smoothing] { return smoothing() + 1; }});  // and the ground
  m.look.add("look: surface", [this] { shadeLook(); });
}

void ShallowWater::smoothForLook(const Field& from, Field& to, int axis) {
  Impl& m = *impl_;
  GLint framebuffer = 0, viewport[4];
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  m.lookSmooth.use();
  m.lookSmooth.texture("u_field", 0, from.texture());
  m.lookSmooth.set("u_channel", 1);  // h: the surface pass's second channel, and the x pass's
  m.lookSmooth.set("u_axis", axis);
  m.lookSmooth.set("u_radius", params_.i("look_smoothing"));
  m.lookSmooth.set("u_withGround", int(axis == 1));
  m.lookSmooth.texture("u_ground", 1, m.ground.texture());
  sf::gl::drawFullscreen(to);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void ShallowWater::shadeLook() {
  Impl& m = *impl_;
  const float yaw = params_.f("camera_yaw") + yawTurn_, pitch = params_.f("camera_pitch") + pitchTurn_, distance = params_.f("camera_distance");
  const Eigen::Vector3f eye = eyeOf(yaw, pitch, distance);
  const Eigen::Vector3f background(0.62f, 0.70f, 0.78f);  // a hazy sky behind the box
  drawGridMesh(m.meshCanvas, m.lookPass, n_, background, [&](float aspect) {
    const Program& look = m.lookPass;
    const Eigen::Matrix4f vp = viewProjection(yaw, pitch, distance, aspect);
    glUniformMatrix4fv(glGetUniformLocation(look.id(), "u_viewProjection"), 1, GL_FALSE, vp.data());
    look.texture("u_smoothed", 0, m.lookSmoothed.texture());
    look.texture("u_ground", 1, m.ground.texture());
    look.set("u_heightScale", params_.f("height_scale"));
    look.set("u_dx", float(dx()));
    look.set("u_cells", n_);
    look.set("u_eye", eye.x(), eye.y(), eye.z());
    look.set("u_light", kLight.x(), kLight.y(), kLight.z());
    look.set("u_absorption", params_.f("look_absorption"));
    look.set("u_groundMin", float(groundGrid_.minCoeff()));
    look.set("u_groundMax", float(groundGrid_.maxCoeff()));
    look.set("u_wet", float(kWet));
  });
}

sf::gl::ColormapUse ShallowWater::drawLook() {
  Impl& m = *impl_;
  if (!m.lookSmoothed.texture()) buildLook();
  m.look.run();
  m.look.collect(false);
  return sf::gl::noColormap(sf::app::format(
      "display = look: the water's surface (its depth smoothed over %d cells for display, drawn %g times taller), the sky "
      "reflected by Fresnel's law, the ground seen through the water and fading with depth: no colour scale",
      params_.i("look_smoothing"), params_.number("height_scale")));
}

sf::gl::PassList* ShallowWater::picturePasses() {
  return params_.choice("display") == "look" && impl_->lookSmoothed.texture() ? &impl_->look : nullptr;
}

Grid ShallowWater::readLookDepth() const {
  return impl_->lookSmoothed.texture() ? impl_->lookSmoothed.downloadChannel(1) : Grid();
}

// Chapter 04's particle points (points.vert: coloured by speed), on a light background that the
// whole colormap reads against: its dark end (a particle at rest) most, its bright end still by its hue.
sf::gl::ColormapUse ShallowWater::drawParticles(float speedMax, int colormap) {
  Program& points = program(impl_->points, {"04_splatting/points.vert", "04_splatting/points.frag", "", "", {}, {}});
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  glClearColor(0.93f, 0.93f, 0.91f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_PROGRAM_POINT_SIZE);
  points.use();
  points.set("u_pointSize", std::max(1.0f, 0.8f * float(viewport[2]) / float(n_)));  // about a cell across
  points.set("u_speedMax", speedMax);
  points.set("u_colormap", colormap);
  points.set("u_mapFrom", 0.0f);  // the whole map
  particles_.drawPoints();
  glDisable(GL_PROGRAM_POINT_SIZE);
  return sf::gl::ColormapUse{true, 0.0f, speedMax, colormap}.labelled("particle speed |u| (domain/s)");
}

int ShallowWater::pictureWidth() const { return params_.choice("display") == "split" ? 2 * n_ : n_; }

sf::gl::ColormapUse ShallowWater::draw() {
  Impl& m = *impl_;
  std::string what = params_.choice("display");
  if (what == "particles" && variant_ != Variant::Particles) what = "height";  // eulerian: none to draw
  const int colormap = int(params_.number("colormap"));
  const float top = params_.f("display_max");
  if (what == "look") return drawLook();
  if (what == "particles") return drawParticles(top, colormap);
  if (what == "speed") {
    Program& speed = program(m.speedPass, {"lib/fullscreen.vert", "06_shallow_water/speed.frag", "", "", {}, {}});
    if (!m.speed.texture()) m.speed = Field({n_, n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "speed"});
    return splatting::drawGridSpeed(speed, m.speed, m.velocity.read(), m.display, top, colormap);  // chapter 04's
  }
  if (what == "mesh") {
    drawMesh();
    return sf::gl::noColormap("display = mesh (a lit surface: its shades are light and depth together)");
  }
  if (what == "split") {
    // The picture is two squares side by side (pictureWidth): the mesh on the left, the depth's
    // colormap on the right, each filling its half. The bar is the depth's, under the right half.
    GLint v[4];
    glGetIntegerv(GL_VIEWPORT, v);
    const int half = v[2] / 2;
    glViewport(v[0], v[1], half, v[3]);
    drawMesh();
    glViewport(v[0] + half, v[1], v[2] - half, v[3]);
    const sf::gl::ColormapUse used = drawHeight().covering(0.5f, 1.0f);
    glViewport(v[0], v[1], v[2], v[3]);
    return used;
  }
  return drawHeight();
}

std::vector<sf::cpu::NamedArray> ShallowWater::fields() {
  const Grid surface = impl_->surface.downloadChannel(0), h = impl_->surface.downloadChannel(1);
  const Velocity u = readNewVelocity();
  std::vector<sf::cpu::NamedArray> out = {
      sf::cpu::NamedArray::fromGrid("height", h),   sf::cpu::NamedArray::fromGrid("ground", groundGrid_),
      sf::cpu::NamedArray::fromGrid("surface", surface), sf::cpu::NamedArray::fromGrid("u", u.u),
      sf::cpu::NamedArray::fromGrid("v", u.v)};
  if (variant_ == Variant::Particles) {
    const ParticleState p = readParticles();
    out.push_back(sf::cpu::namedPoints("particles_x", p.positions));
    out.push_back(sf::cpu::namedPoints("particles_u", p.velocities));
    out.push_back(sf::cpu::namedPoints("particles_h", p.heights));
  }
  return out;
}

sf::cpu::Diagnostics ShallowWater::diagnose() {
  const Grid h = readHeight();
  const Velocity u = readNewVelocity();
  const float dxf = float(dx());
  const float g = params_.f("gravity");
  sf::cpu::Diagnostics d = sf::cpu::diagnose(h, &u.u, &u.v, dx());
  d.kinetic_energy = kineticEnergy(h, u, dxf);
  double particleVol = 0;
  if (variant_ == Variant::Particles) {
    const ParticleState p = readParticles();
    d.nan_count += long((!p.positions.isFinite()).count() + (!p.velocities.isFinite()).count());
    particleVol = particleVolume(p.heights, params_.i("particles_across"));
  }
  const double hMax = h.maxCoeff();
  d.extra = {{"particles", double(variant_ == Variant::Particles ? particles_.size() : 0)},
             {"volume", volume(h, dxf)},
             {"particle_volume", particleVol},
             {"h_max", hMax},
             {"wave_speed", std::sqrt(g * std::max(hMax, 0.0))},
             {"dt_cfl", timeStepLimit(dx(), g, maxHeight_, maxSpeed_)},
             {"potential_energy", potentialEnergy(h, groundGrid_, g, dxf)},
             {"surface_deviation", level_ > 0 ? surfaceDeviation(h, groundGrid_, level_, kWet) : 0.0},
             {"front_x", frontX(h, kWet)}};
  // The shallow water's Mach number: max |u| / sqrt(g h) over the wet cells, the Froude number
  // (its waves play the part of sound). It has no density_error: the height is the unknown
  // itself, nothing is compressed to gain a cheaper step.
  double froude = 0;
  for (Eigen::Index j = 0; j < h.rows(); ++j)
    for (Eigen::Index i = 0; i < h.cols(); ++i)
      if (h(j, i) > kWet) froude = std::max(froude, std::hypot(double(u.u(j, i)), double(u.v(j, i))) / std::sqrt(double(g) * h(j, i)));
  d.extra.emplace_back("froude", froude);
  return d;
}

std::vector<Program*> ShallowWater::morePrograms() {
  std::vector<Program*> all;
  if (variant_ == Variant::Particles) all = impl_->splatter.programs();
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  return all;
}

std::string ShallowWater::status() const {
  const double c = std::sqrt(params_.number("gravity") * std::max(maxHeight_, 0.0));
  const bool particles = variant_ == Variant::Particles;
  const std::string what = particles ? std::to_string(particles_.size()) + " particles" : "eulerian";
  const std::string splat = particles ? ", splat " + splatting::methodLabel(params_, impl_->method) : "";
  return sf::app::format("%s on %d^2%s, c = %.3g domain/s, dt = %s %.2g s", what.c_str(), n_, splat.c_str(), c,
                         params_.choice("timestep").c_str(), chooseDt());
}

sf::app::Chapter chapter() {
  return {"06_shallow_water",
          "shallow water: particles carrying the water's height, gravity on its surface (Saint-Venant), drawn as water that shines",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<ShallowWater>(s); },
          {"ground", "water", "shape"},
          effects(),
          kMainScene,
          kSmallScene};
}

}  // namespace shallow_water
