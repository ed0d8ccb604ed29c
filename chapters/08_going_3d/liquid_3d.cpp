// Chapter 08's 3D liquid (liquid_3d.h): its parameters, its step, its effects and what it shows.
//
//   effect        fields (FieldSpec::name)               passes (stage)
//   wall_density  "wall density" (n^3, R32F, made once)   none: the forces read it
//   obstacles     "obstacle density" (n^3, R32F)          obstacle density (LiquidLimits),
//                                                         obstacle boundary (LiquidBoundaries),
//                                                         push out (LiquidCorrection)
//   emitter       none                                   emit (LiquidEmit), with an [[emitter]]
// The core: the Splatter3d's "splat" and "grid", "velocity new" (ping-pong, n^3, RGBA: u^{n+1}),
// the particle set "particles" (dimension 3).
#include "liquid_3d.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "app/effects.h"
#include "app/errors.h"
#include "app/text.h"
#include "density_pressure_cpu.h"
#include "gas_scene.h"  // chapter 02's readList
#include "gl/volume.h"
#include "pic_flip.h"  // chapter 05: the forces pass's uniforms

namespace going3d {

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::PingPong;
using sf::gl::Program;

void declareLiquidParameters(sf::app::Registry& p) {
  p.addInt("resolution", 32, 8, 256, "cells", "grid cells along each axis of the unit cube (the paper's liquid: 96)").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "the grids' storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addInt("particles", 8192, 0, 2000000, "particles", "the liquid seeded in the scene's [[liquid]] regions, on a lattice (the paper's: 125,000)")
      .rebuilds();
  p.addInt("max_particles", 131072, 1, 1 << 22, "particles", "the particle buffer an [[emitter]] fills before it stops").rebuilds();
  // chapter 04's splat parameters, as chapter 08's splat reads them (splat3dOptions)
  p.addChoice("method", "auto", {"rasterizer", "atomics", "auto"},
              "the 3D splat: rasterizer (layered quads, GL 4.1, the paper's), atomics (compute, GL 4.3), auto: atomics where compute is");
  p.addChoice("atomics", "auto", {"auto", "float", "fixed"}, "the atomics' adds: float (GL_NV_shader_atomic_float), fixed (int32); auto: float where there");
  p.addFloat("radius", 3, 1, 6, "cells", "l: the splat radius (each particle reaches the cells whose centres are nearer than l)").rebuilds();
  p.addChoice("kernel", "exponential", {"exponential", "cubic"}, "W3: the paper's shape or the cubic B-spline, normalised over the ball").rebuilds();
  // chapter 05's forces, blend and move
  p.addChoice("pressure", "eos", {"paper", "eos"},
              "paper: a = -k grad(rho_t) (a heavy gas: its surface flies off); eos: chapter 02's -grad(P)/rho, P = k((rho/rho0)^gamma - 1)");
  p.addFloat("k", 50, 1e-3, 1e5, "(domain/s)^2", "stiffness: c = sqrt(k gamma / rho0) (eos) or sqrt(k rho) (paper); 50: c ~ 7 domain/s");
  p.addChoice("gamma", "1", {"1", "3", "5", "7"}, "eos only: the exponent of P = k((rho/rho0)^gamma - 1)");
  p.addBool("pressure_clamp", true, "eos only: P = max(P, 0): the thin liquid at the surface does not pull");
  p.addChoice("rest_density", "initial", {"initial", "manual"}, "rho0: initial measures it from the first splat, manual takes rho0").rebuilds();
  p.addFloat("rho0", 1, 1e-3, 1e3, "density", "the rest density when rest_density = manual (the liquid as seeded splats 1)");
  p.addFloat("gravity", 4, -100, 100, "domain/s^2", "downward acceleration along -y (the paper's 3D liquid: 4)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x min(dx/c, dx/max|u|), chapter 05's limits");
  p.addFloat("dt", 0.01, 0, 1, "s", "the time step when timestep = manual (the paper's: 0.01; must be > 0)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the smallest limit");
  p.addFloat("r", 0.5, 0, 1, "", "PIC share of the blend: 1 pure PIC, 0 pure FLIP; the paper's 3D liquid 0.5");
  p.addChoice("integrator", "rk2", {"rk2", "euler"}, "the particles' move through u^{n+1}: the midpoint rule or one Euler step");
  p.addFloat("surface_threshold", 0.5, 0.01, 10, "", "the density (1: the liquid as seeded) above which a cell is liquid (stats)");
  p.addChoice("view", "3d", {"3d", "slice"},
              "3d: the liquid's surface ray cast from the orbit camera (drag to turn it); slice: one z layer of `show` (drag the stone)");
  declareViewParameters(p);
  p.addChoice("show", "density", {"density", "speed"}, "the field of the z slice shown: the splat's density or the speed of u^{n+1}");
  p.addFloat("slice", 0.5, 0, 1, "domain", "the z of the layer shown");
  p.addFloat("display_max", 1.5, 1e-3, 100, "", "the top of the colormap: density (1: as seeded) or speed in domain/s");
  p.addBool("show_particles", false, "draw the particles as points over the picture");
  p.addFloat("particle_brightness", 0.1, 0, 1, "", "what one particle's point adds to the picture");
  p.addFloat("brush_radius", 0.08, 0.005, 0.5, "domain", "radius of the mouse brush that pushes the liquid");
}

namespace {
void declareObstacles(sf::app::Registry& p) {
  p.addFloat("drag_speed_max", 2, 0, 100, "domain/s", "the dragged stone's velocity is clamped to this");
}
}  // namespace

std::vector<sf::app::EffectSpec> liquidEffectSpecs() {
  return {{"wall_density", "rho_walls: the density the walls stand in for (a texture made once, no pass)", {}, true, nullptr},
          {"obstacles", "the scene's [terrain] and [stone] by signed distances: their density, the boundary, the push out (3 passes)", {},
           false, declareObstacles},
          {"emitter", "the scene's [[emitter]] discs pour particles until max_particles (builds nothing without one)", {}, true, nullptr}};
}

// ---- the step -----------------------------------------------------------------------------------

// [listing liquid-step-3d]
// One step, in chapter 05's order: the solver's own passes and, at each stage, the effects'.
void Liquid3D::buildStep() {
  using sf::gl::Reads;  // each pass's read budget (gl/pass.h), counted in tests/08_going_3d/read_budget_test.cpp
  sf::app::Step step(passes_, effectNames_, effects_);
  step.pass("dt limits", [this] { limitDt(); }, Reads{0});  // from the last splat's grid: the step's dt
  step.effects(LiquidLimits);                                // obstacles: obstacle density (the shapes at t + dt)
  step.pass(std::string("splat ") + splatting::name(method_), [this] { splatter_.accumulate(particles_, splatOptions()); },
            splatReads3d(method_));  // x_p, u_p a particle (and the atomics' four sums a cell)
  step.pass("normalise", [this] { splatter_.normalise(); }, Reads{1});  // the grid: u^n, rho
  // u^{n+1} = u^n + dt (-grad(P)/rho + g) from the cell and its six neighbours, walls applied: the
  // grid at all seven, each added density at the six and, with eos, at the cell
  step.pass("forces", [this] { applyForces(); }, Reads{[this] {
              const int added = (walls_.texture() ? 1 : 0) + (obstacles_ ? 1 : 0);
              return 7 + 6 * added + (params_.choice("pressure") == "eos" ? added : 0);
            }});
  step.effects(LiquidBoundaries);  // obstacles: obstacle boundary
  step.pass("blend", [this] { blendGridIntoParticles(); },   // PIC/FLIP: u_p from u^n and u^{n+1}
            Reads{16, Reads::Particle}.plus(Reads{6, Reads::Particle, Reads::BufferValues}));  // both sampled; x_p, u_p
  step.pass("move", [this] { moveThroughGrid(); },           // RK2 through u^{n+1}, kept inside the box
            Reads{[this] { return params_.choice("integrator") == "euler" ? 8 : 16; }, Reads::Particle}.plus(
                Reads{6, Reads::Particle, Reads::BufferValues}));  // one or two samples of u^{n+1}; x_p, u_p
  step.effects(LiquidCorrection);  // obstacles: push out
  step.effects(LiquidEmit);        // emitter: emit
}
// [/listing]

void Liquid3D::limitDt() {
  if (params_.choice("timestep") == "auto") {
    const Grid3d g = splatter_.readGrid();
    double top = 0;
    for (Eigen::Index c = 0; c < g.u.values.size(); ++c)
      top = std::max(top, double(g.u.values[c]) * g.u.values[c] + double(g.v.values[c]) * g.v.values[c] + double(g.w.values[c]) * g.w.values[c]);
    maxSpeed_ = std::sqrt(top);
    maxDensity_ = acousticDensity3d(g.density, wallGrid_, obstacles_ ? rho0_ : 0.0);
  }
  stepDt_ = chooseDt();
}

void Liquid3D::applyForces() {
  const Forces f = forces();
  Program& p = forces_;
  p.use();
  const Field& grid = splatter_.gridField();
  p.texture("u_grid", 0, grid.texture(), GL_TEXTURE_3D);
  p.texture("u_walls", 1, (walls_.texture() ? walls_ : grid).texture(), GL_TEXTURE_3D);
  p.set("u_wallDensity", int(walls_.texture() != 0));
  p.texture("u_obstacle", 2, (obstacles_ ? obstacles_->density() : grid).texture(), GL_TEXTURE_3D);
  p.set("u_obstacleDensity", int(obstacles_ != nullptr));
  pic_flip::setForceLaw(p, f, float(stepDt_), float(dx()));
  sf::gl::drawVolume(velocityNew_.write());
  velocityNew_.swap();
}

void Liquid3D::blendGridIntoParticles() { transfer_.blend(particles_, splatter_.gridField(), velocityNew_.read(), params_.f("r")); }

void Liquid3D::moveThroughGrid() {
  move_.use();
  move_.texture("u_velocity", 0, velocityNew_.read().texture(), GL_TEXTURE_3D);
  move_.set("u_dt", float(stepDt_));
  move_.set("u_cells", float(n_));
  move_.set("u_integrator", params_.i("integrator"));
  particles_.update(move_);
}

// ---- the scene ----------------------------------------------------------------------------------

std::vector<LiquidRegion3> readLiquid3(const sf::app::Scene& scene) {
  if (scene.empty()) return {};
  return density_pressure::readList<LiquidRegion3>(scene, "liquid", [&](const toml::table& t) {
    LiquidRegion3 r;
    const std::string kind = scene.string(t, "kind", "box");
    if (kind != "box" && kind != "ball") scene.fail(*t.get("kind"), "liquid kind = '" + kind + "': \"box\" or \"ball\"");
    r.ball = kind == "ball";
    if (r.ball) scene.checkKeys(t, {"kind", "x", "y", "z", "radius", "u", "v", "w"});
    else scene.checkKeys(t, {"kind", "x0", "y0", "z0", "x1", "y1", "z1", "u", "v", "w"});
    auto inCube = [&](const char* key, float* value) {
      *value = float(scene.number(t, key, *value));
      if (*value < 0 || *value > 1)
        scene.fail(*t.get(key), std::string("liquid ") + key + " = " + sf::app::format("%g", double(*value)) + " lies outside the unit cube [0, 1]");
    };
    if (r.ball) {
      for (auto [key, v] : {std::pair{"x", &r.x}, {"y", &r.y}, {"z", &r.z}}) inCube(key, v);
      r.radius = float(scene.positive(t, "radius", r.radius));
    } else {
      for (auto [key, v] : {std::pair{"x0", &r.x0}, {"y0", &r.y0}, {"z0", &r.z0}, {"x1", &r.x1}, {"y1", &r.y1}, {"z1", &r.z1}}) inCube(key, v);
      if (!(r.x1 > r.x0 && r.y1 > r.y0 && r.z1 > r.z0))
        scene.fail(t, "a liquid box needs x1 > x0, y1 > y0 and z1 > z0");
    }
    r.u = float(scene.number(t, "u", 0)), r.v = float(scene.number(t, "v", 0)), r.w = float(scene.number(t, "w", 0));
    return r;
  });
}

std::vector<JetEmitter3> readJets3(const sf::app::Scene& scene) {
  if (scene.empty()) return {};
  return density_pressure::readList<JetEmitter3>(scene, "emitter", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "z", "radius", "u", "v", "w", "rate"});
    JetEmitter3 e;
    for (auto [key, v] : {std::pair{"x", &e.x}, {"y", &e.y}, {"z", &e.z}}) {
      *v = float(scene.number(t, key, *v));
      if (*v < 0 || *v > 1) scene.fail(*t.get(key), std::string("emitter ") + key + " = " + sf::app::format("%g", double(*v)) + " lies outside the unit cube [0, 1]");
    }
    e.radius = float(scene.positive(t, "radius", e.radius));
    e.u = float(scene.number(t, "u", e.u)), e.v = float(scene.number(t, "v", e.v)), e.w = float(scene.number(t, "w", e.w));
    if (e.u == 0 && e.v == 0 && e.w == 0) scene.fail(t, "an emitter needs a velocity (u, v, w) not zero: its disc faces it");
    e.rate = float(scene.positive(t, "rate", e.rate));
    return e;
  });
}

// ---- the effects --------------------------------------------------------------------------------

// rho_walls: made once and lent to the forces pass; no pass of its own.
class Liquid3D::WallDensityEffect final : public sf::app::Effect {
 public:
  explicit WallDensityEffect(Liquid3D& s) : s_(s) {
    s.wallGrid_ = wallDensity3d(s.n_, Kernel(s.params_.i("kernel")), s.params_.f("radius"), s.rho0_);
    s.walls_ = Field({s.n_, s.n_, s.n_, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "wall density"});
    s.walls_.upload(std::vector<float>(s.wallGrid_.values.data(), s.wallGrid_.values.data() + s.wallGrid_.values.size()));
  }
  ~WallDensityEffect() override { s_.walls_ = Field(), s_.wallGrid_ = Volume(); }
  void addPasses(int, sf::gl::PassList&) override {}

 private:
  Liquid3D& s_;
};

// The scene's shapes as a field of rho_obstacle ("obstacle density", made here: a scene with
// shapes but without this effect allocates none) and its passes.
class Liquid3D::ObstaclesEffect final : public sf::app::Effect {
 public:
  ObstaclesEffect(Liquid3D& s, const Obstacles3& shapes) : s_(s) {
    if (shapes.any()) s.obstacles_ = std::make_unique<ObstacleField3d>(s.shaders_, shapes, s.n_, s.rho0_, s.params_.f("radius"));
  }
  ~ObstaclesEffect() override { s_.obstacles_.reset(); }  // obstacles_ outlives the effects
  void addPasses(int stage, sf::gl::PassList& passes) override {
    ObstacleField3d* o = s_.obstacles_.get();
    if (!o) return;
    if (stage == LiquidLimits) passes.add("obstacle density", [this, o] { o->update(s_.time_ + s_.stepDt_); }, sf::gl::Reads{0});
    if (stage == LiquidBoundaries) passes.add("obstacle boundary", [this, o] { o->boundary(s_.velocityNew_); }, sf::gl::Reads{1});
    if (stage == LiquidCorrection) passes.add("push out", [this, o] {
      o->pushOut(s_.particles_);
      o->endStep();
    }, sf::gl::Reads{0, sf::gl::Reads::Particle}.plus(sf::gl::Reads{6, sf::gl::Reads::Particle, sf::gl::Reads::BufferValues}));  // x_p, u_p: the shapes are analytic
  }
  bool paint(const sf::app::Brush& b) override {
    return s_.obstacles_ && s_.obstacles_->drag(b.x, b.y, b.dx, b.dy, s_.stepDt_, s_.params_.f("drag_speed_max"));
  }
  std::vector<Program*> programs() override { return s_.obstacles_ ? s_.obstacles_->programs() : std::vector<Program*>{}; }

 private:
  Liquid3D& s_;
};

class Liquid3D::EmitterEffect final : public sf::app::Effect {
 public:
  explicit EmitterEffect(Liquid3D& s) : s_(s) { s.owed_.assign(s.jets_.size(), 0.0); }
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage != LiquidEmit || s_.jets_.empty()) return;
    passes.add("emit", [this] {  // on the CPU: appends to the particle buffer, reads nothing on the GPU
      if (s_.fullAtStep_ >= 0) return;
      const size_t room = s_.particles_.capacity() - s_.particles_.size();
      const Emission3 e = emit3d(s_.jets_, s_.owed_, s_.stepDt_, room, s_.rng_);
      if (e.positions.rows() > 0) s_.particles_.append(e.positions, e.velocities);
      if (e.full) {
        s_.fullAtStep_ = s_.steps_ + 1;
        std::fprintf(stderr, "emitter stopped at step %ld: the particle buffer (max_particles %zu) is full\n", s_.fullAtStep_,
                     s_.particles_.capacity());
      }
    }, sf::gl::Reads{0});
  }

 private:
  Liquid3D& s_;
};

// ---- the solver ---------------------------------------------------------------------------------

namespace {
std::string literal(float v) {
  const std::string s = sf::app::format("%.9g", double(v));
  return s.find('.') == std::string::npos && s.find('e') == std::string::npos ? s + ".0" : s;
}
sf::gl::ProgramSources particlePass3(const char* vertex) {
  sf::gl::ProgramSources src;
  src.vertex = vertex;
  src.feedback = {"newPosition", "newVelocity"};
  src.defines = {{"WALL_GAP", literal(pic_flip::kWallGap)}};
  return src;
}
}  // namespace

Liquid3D::Liquid3D(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution"), s.params.i("resolution")),
      atomics_(splatting::atomicsSupport(s.gl)),
      method_(chosenMethod3d(s.params, atomics_)),
      jets_(readJets3(s.scene)),
      rng_(s.seed) {
  if (method_ == Method::Atomics && !atomics_.compute)
    throw UsageError(std::string("method=atomics: ") + atomics_.why + "; use method=rasterizer");
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s (or timestep=auto)");

  effectNames_ = sf::app::activeEffects(liquidEffectSpecs(), params_);
  const auto running = [&](const char* e) { return std::find(effectNames_.begin(), effectNames_.end(), e) != effectNames_.end(); };
  Obstacles3 shapes = readObstacles3(s.scene);
  if (!running("obstacles")) shapes = Obstacles3{};
  if (!running("emitter")) jets_.clear();

  // The liquid: the scene's regions on a lattice, less what lies in an obstacle.
  Seeding3 seeds = seedLiquid3d(readLiquid3(s.scene), n_, params_.i("particles"), s.seed);
  mass_ = seeds.positions.rows() > 0 ? seeds.mass : (jets_.empty() ? 1.0f : jetMass(jets_[0], n_));
  if (shapes.any()) {
    std::vector<Eigen::Index> keep;
    const float margin = kPushMargin3 / float(n_);
    for (Eigen::Index p = 0; p < seeds.positions.rows(); ++p)
      if (sampleObstacles3(shapes, {seeds.positions(p, 0), seeds.positions(p, 1), seeds.positions(p, 2)}, 0).phi >= margin) keep.push_back(p);
    Points x(Eigen::Index(keep.size()), 3), u(Eigen::Index(keep.size()), 3);
    for (size_t q = 0; q < keep.size(); ++q) x.row(Eigen::Index(q)) = seeds.positions.row(keep[q]), u.row(Eigen::Index(q)) = seeds.velocities.row(keep[q]);
    seeds.positions = x, seeds.velocities = u;
  }
  const size_t limit = size_t(params_.i("max_particles"));
  if (!jets_.empty() && size_t(seeds.positions.rows()) > limit)
    throw UsageError(sf::app::format("%ld particles seeded: more than max_particles %zu", long(seeds.positions.rows()), limit));
  const size_t capacity = jets_.empty() ? std::max<size_t>(1, size_t(seeds.positions.rows())) : limit;
  particles_ = sf::gl::ParticleSet({capacity, 3, {}, "particles"});
  particles_.upload(seeds.positions, seeds.velocities);

  const sf::gl::Precision precision = sf::gl::parsePrecision(params_.choice("precision"));
  splatter_ = Splatter3d(shaders_, n_, precision, atomics_);
  transfer_ = Transfer3d(shaders_);
  velocityNew_ = PingPong({n_, n_, n_, 4, precision, sf::gl::Filter::Nearest, "velocity new"});
  velocityNew_.read().fill(0);
  keep(forces_ = sf::gl::volumeProgram(shaders_, "08_going_3d/liquid3d_forces.frag"));
  keep(move_ = Program(shaders_, particlePass3("08_going_3d/liquid3d_move.vert")));
  fullscreen(slice_, "08_going_3d/slice.frag");
  view_ = std::make_unique<VolumeView>(shaders_, Look::Liquid);

  // The first splat, the liquid as seeded: its rest density, and the first step's limits.
  splatter_.splat(particles_, splatOptions());
  if (params_.choice("rest_density") == "manual") {
    rho0_ = params_.f("rho0");
  } else if (particles_.size() > 0) {
    const Volume walls = running("wall_density") ? wallDensity3d(n_, Kernel(params_.i("kernel")), params_.f("radius"), 1.0f) : Volume();
    rho0_ = restDensity3d(splatter_.readGrid().density, walls);
  }
  if (!(rho0_ > 0)) rho0_ = 1;

  for (const std::string& name : effectNames_) {
    if (name == "wall_density") effects_.push_back(std::make_unique<WallDensityEffect>(*this));
    else if (name == "obstacles") effects_.push_back(std::make_unique<ObstaclesEffect>(*this, shapes));
    else effects_.push_back(std::make_unique<EmitterEffect>(*this));
  }
  if (obstacles_) obstacles_->update(0);
  limitDt();
  buildStep();
}

Liquid3D::~Liquid3D() = default;

Splat3dOptions Liquid3D::splatOptions() const {
  Splat3dOptions o = splat3dOptions(params_, atomics_, mass_);
  o.method = method_;
  return o;
}

Forces Liquid3D::forces() const {
  Forces f;
  f.pressure = Pressure(params_.i("pressure"));
  f.k = params_.f("k");
  f.gravity = params_.f("gravity");
  f.eos = {f.k, rho0_, std::stoi(params_.choice("gamma")), params_.b("pressure_clamp")};
  return f;
}

double Liquid3D::soundSpeed() const { return pic_flip::soundSpeed(forces(), rho0_); }

double Liquid3D::limitSpeed() const { return std::max(maxSpeed_, obstacles_ ? double(obstacles_->stoneSpeed()) : 0.0); }

double Liquid3D::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  const double c = pic_flip::soundSpeed(forces(), std::max(maxDensity_, double(rho0_)));
  return params_.number("safety") * density_pressure::timeStepLimits(dx(), c, limitSpeed(), 0).smallest();
}

void Liquid3D::beforeStep() {
  const Method wanted = chosenMethod3d(params_, atomics_);
  if (wanted != method_ && (wanted == Method::Rasterizer || atomics_.compute)) {
    method_ = wanted;
    buildStep();
  }
}

std::vector<Program*> Liquid3D::morePrograms() {
  std::vector<Program*> all = splatter_.programs();
  for (Program* p : view_->programs()) all.push_back(p);
  all.push_back(transfer_.program());
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  if (push_.id()) all.push_back(&push_);
  return all;
}

void Liquid3D::setParticles(const Points& positions, const Points& velocities) {
  if (size_t(positions.rows()) > particles_.capacity()) particles_ = sf::gl::ParticleSet({size_t(positions.rows()), 3, {}, "particles"});
  particles_.upload(positions, velocities);
}

Grid3d Liquid3D::readGrid() const { return splatter_.readGrid(); }

Velocity3d Liquid3D::readNewVelocity() const {
  const auto c = sf::cpu::splitVolumeChannels(velocityNew_.read().download(), n_, n_, n_, 4);
  return {c[0], c[1], c[2]};
}

// ---- what the user sees -------------------------------------------------------------------------

void Liquid3D::paint(const sf::app::Brush& b) {
  for (auto e = effects_.rbegin(); e != effects_.rend(); ++e)
    if ((*e)->paint(b)) return;  // the stone, dragged
  if (b.dx == 0 && b.dy == 0) return;
  if (!push_.id()) keep(push_ = Program(shaders_, particlePass3("08_going_3d/liquid3d_push.vert")));
  push_.use();
  push_.set("u_brush", b.x, b.y);
  push_.set("u_motion", b.dx, b.dy);
  push_.set("u_brushRadius", params_.f("brush_radius"));
  push_.set("u_dt", float(std::max(stepDt_, 1e-6)));
  push_.set("u_cells", float(n_));
  particles_.update(push_);
}

std::string Liquid3D::mouseHelp() const {
  if (params_.choice("view") == "3d")
    return "left-drag from the stone moves it in the horizontal plane under the mouse; from elsewhere it turns the camera about the cube (the press decides the stroke), right-drag zooms (view = slice: push the liquid)";
  return obstacles_ && obstacles_->obstacles().stone ? "left-drag on the stone moves it in the horizontal plane (up: +z); elsewhere it pushes the liquid"
                                                     : "left-drag pushes the liquid (seen along z)";
}

// [listing stroke]
// What the press lands on decides the stroke until the release: a left press on the stone drags
// it (volume_view.h's dragStoneInView) for the whole stroke, even where the mouse runs ahead of it;
// any other press turns the camera for the whole stroke, even across the stone. A brush that
// begins no stroke (Brush::begins false, before any press) decides for itself.
void Liquid3D::mouse(sf::app::Registry& params, const sf::app::Brush& brush) {
  if (params.choice("view") != "3d") return paint(brush);
  const OrbitCamera camera = cameraFrom(params);
  if (brush.begins || stroke_ == Stroke::None)
    stroke_ = !brush.erase && obstacles_ && stoneUnderBrush(*obstacles_, camera, pictureWidth(), pictureHeight(), brush) ? Stroke::Stone
                                                                                                                       : Stroke::Camera;
  if (stroke_ == Stroke::Stone && !brush.erase) {
    dragStoneInView(*obstacles_, camera, pictureWidth(), pictureHeight(), brush, stepDt_, params.f("drag_speed_max"), true);
    return;
  }
  VolumeView::turnCamera(params, brush);
}
// [/listing]

int Liquid3D::pictureWidth() const { return params_.choice("view") == "3d" ? params_.i("picture_width") : n_; }
int Liquid3D::pictureHeight() const { return params_.choice("view") == "3d" ? params_.i("picture_height") : n_; }
sf::gl::PassList* Liquid3D::picturePasses() { return params_.choice("view") == "3d" ? &view_->passes() : nullptr; }

sf::gl::ColormapUse Liquid3D::draw() {
  if (params_.choice("view") == "3d") {
    // The splat's density (channel 3 of its grid: 1 where the liquid is as seeded), its surface at iso_level.
    const sf::gl::ColormapUse used = view_->draw(splatter_.gridField(), 3, params_, obstacles_.get());
    if (params_.b("show_particles")) view_->drawParticles(particles_, params_, params_.f("particle_brightness"));
    return used;
  }
  const int layer = std::clamp(int(params_.number("slice") * n_), 0, n_ - 1);
  const bool speed = params_.choice("show") == "speed";
  const float top = params_.f("display_max");
  slice_.use();
  slice_.texture("u_field", 0, (speed ? velocityNew_.read() : splatter_.gridField()).texture(), GL_TEXTURE_3D);
  slice_.set("u_layer", layer);
  slice_.set("u_channel", speed ? -1 : 3), slice_.set("u_min", 0.0f), slice_.set("u_max", top);
  slice_.set("u_colormap", 0);
  sf::gl::drawFullscreenBound();
  if (params_.b("show_particles")) view_->drawParticlesAlongZ(particles_, params_.f("particle_brightness"));
  const std::string where = sf::app::format(", z slice %d of %d", layer, n_);
  return sf::gl::ColormapUse{true, 0.0f, top, 0}.labelled(speed ? "speed |u^{n+1}| (domain/s)" + where : "density (1: the liquid as seeded)" + where);
}

std::string Liquid3D::status() const {
  std::string effects;
  for (const std::string& e : effectNames_) effects += (effects.empty() ? "" : ", ") + e;
  std::string s = sf::app::format("liquid_3d: %zu particles on %d^3, splat %s, r = %g, c = %.3g domain/s, dt = %s %.3g s; effects: %s",
                                  particles_.size(), n_, splatting::name(method_), params_.number("r"), soundSpeed(),
                                  params_.choice("timestep").c_str(), chooseDt(), effects.empty() ? "none" : effects.c_str());
  if (fullAtStep_ >= 0) s += sf::app::format("; the emitter stopped at step %ld: max_particles %zu is full", fullAtStep_, particles_.capacity());
  return s;
}

// The dumps ([z, y, x], float32): "density", "u", "v", "w" (the splat's grid, u^n), "u_new",
// "v_new", "w_new" (u^{n+1}), "wall_density" and "obstacle_density" when their effects run, and
// "particles_x", "particles_u" ([N, 3]: domain units, domain/s).
std::vector<sf::cpu::NamedArray> Liquid3D::fields() {
  const Grid3d g = readGrid();
  const Velocity3d u = readNewVelocity();
  std::vector<sf::cpu::NamedArray> out = {g.density.named("density"), g.u.named("u"), g.v.named("v"), g.w.named("w"),
                                          u.u.named("u_new"), u.v.named("v_new"), u.w.named("w_new")};
  if (wallGrid_.size()) out.push_back(wallGrid_.named("wall_density"));
  if (obstacles_) out.push_back(sf::cpu::splitVolumeChannels(obstacles_->density().download(), n_, n_, n_, 1)[0].named("obstacle_density"));
  out.push_back(sf::cpu::namedPoints("particles_x", particles_.positions()));
  out.push_back(sf::cpu::namedPoints("particles_u", particles_.velocities()));
  return out;
}

// The stats: mass sum rho dx^3 of the splat (rho_walls not counted), max_speed and kinetic_energy
// (sum 1/2 rho |u|^2 dx^3) of the splat's grid, divergence_l2 of u^{n+1} (centred, edge cells
// clamped), nan_count (grids and particles); then particles, particles_in_domain,
// particles_per_cell_max, rho0, sound_speed (c at rho0), dt_acoustic, dt_advective,
// particle_kinetic_energy (1/2 m dx^3 sum |u_p|^2), potential_energy (m dx^3 gravity sum y_p),
// density_error (max (rho + rho_walls)/rho0 - 1 above 0 over the liquid: the cells at
// surface_threshold or more), mach (max |u|/c(rho) there) and, with obstacles,
// particles_inside_obstacles (phi < 0 by the shapes' own distances).
sf::cpu::Diagnostics Liquid3D::diagnose() {
  const Grid3d g = readGrid();
  const Velocity3d un = readNewVelocity();
  const double h = dx(), cell = h * h * h;
  const Forces f = forces();
  const float threshold = params_.f("surface_threshold");
  sf::cpu::Diagnostics d;
  double divergence2 = 0, error = 0, mach = 0;
  for (int k = 0; k < n_; ++k)
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < n_; ++i) {
        const double rho = g.density(i, j, k), u = g.u(i, j, k), v = g.v(i, j, k), w = g.w(i, j, k);
        for (double x : {rho, u, v, w, double(un.u(i, j, k)), double(un.v(i, j, k)), double(un.w(i, j, k))}) d.nan_count += std::isfinite(x) ? 0 : 1;
        const double speed = std::sqrt(u * u + v * v + w * w);
        d.mass += rho * cell;
        d.kinetic_energy += 0.5 * rho * speed * speed * cell;
        d.max_speed = std::max(d.max_speed, speed);
        const double div = (un.u.clamped(i + 1, j, k) - un.u.clamped(i - 1, j, k) + un.v.clamped(i, j + 1, k) - un.v.clamped(i, j - 1, k) +
                            un.w.clamped(i, j, k + 1) - un.w.clamped(i, j, k - 1)) / (2 * h);
        divergence2 += div * div * cell;
        const double seen = rho + (wallGrid_.size() ? wallGrid_(i, j, k) : 0.0f);
        if (seen >= threshold) {
          error = std::max(error, seen / rho0_ - 1);
          const double c = pic_flip::soundSpeed(f, seen);
          mach = std::max(mach, speed / (c > 0 ? c : soundSpeed()));
        }
      }
  d.divergence_l2 = std::sqrt(divergence2);
  const Points x = particles_.positions(), u = particles_.velocities();
  d.nan_count += long((!x.isFinite()).count() + (!u.isFinite()).count());
  long inside = 0;
  std::vector<int> perCell(size_t(n_) * n_ * n_, 0);
  double kinetic = 0, height = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    bool in = true;
    int at[3];
    for (int a = 0; a < 3; ++a) in = in && x(p, a) >= 0 && x(p, a) <= 1, at[a] = std::clamp(int(x(p, a) * n_), 0, n_ - 1);
    inside += in;
    if (x.row(p).isFinite().all()) ++perCell[(size_t(at[2]) * n_ + at[1]) * n_ + at[0]];
    kinetic += double(u.row(p).matrix().squaredNorm());
    height += x(p, 1);
  }
  const double particleMass = mass_ * cell;
  const density_pressure::TimeStepLimits l =
      density_pressure::timeStepLimits(h, pic_flip::soundSpeed(f, std::max(maxDensity_, double(rho0_))), limitSpeed(), 0);
  d.extra = {{"particles", double(x.rows())},
             {"particles_in_domain", double(inside)},
             {"particles_per_cell_max", double(perCell.empty() ? 0 : *std::max_element(perCell.begin(), perCell.end()))},
             {"rho0", rho0_},
             {"sound_speed", soundSpeed()},
             {"dt_acoustic", l.acoustic},
             {"dt_advective", l.advective},
             {"particle_kinetic_energy", 0.5 * particleMass * kinetic},
             {"potential_energy", particleMass * f.gravity * height},
             {"density_error", std::max(error, 0.0)},
             {"mach", mach}};
  if (obstacles_) d.extra.emplace_back("particles_inside_obstacles", double(particlesInside3d(x, obstacles_->obstacles(), obstacles_->time())));
  return d;
}

std::unique_ptr<sf::app::Simulation> makeLiquid3D(const sf::app::Setup& setup) { return std::make_unique<Liquid3D>(setup); }

}  // namespace going3d
