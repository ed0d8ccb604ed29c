#include "pic_flip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/effects.h"
#include "app/errors.h"
#include "app/text.h"
#include "density_pressure.h"  // chapter 02: readList, checkInside
#include "gl/paths.h"
#include "shapes.h"            // chapter 01: the scene's shapes
#include "splatting.h"         // chapter 04: its particle and speed displays

namespace pic_flip {

// What `./course run 05` runs without --scene: the paper's 65k dam break, its [params] included;
// on a software renderer (llvmpipe, no GPU) its 64^2 variant, which moves within seconds there.
const char* const kMainScene = "chapters/05_pic_flip_liquid/scenes/dam_break.toml";
const char* const kSmallScene = "chapters/05_pic_flip_liquid/scenes/dam_break_small.toml";

using sf::app::UsageError;
using sf::gl::Field;
using sf::gl::Program;

// The step, in the paper's order: one line a pass, and the places where the running effects add
// theirs (Stage, pic_flip.h), each with the effects whose passes land there. Built again when the
// splat method switches live.
void PicFlip::buildStep() {
  using sf::gl::Reads;  // each pass's read budget (gl/pass.h), counted in tests/05_pic_flip_liquid/read_count_test.cpp
  // [listing step]
  sf::app::Step step(passes_, effectNames_, effects_);
  step.effects(Prepare);     // obstacles: mask distance (the first step only)
  step.pass("dt limits", [this] { limitDt(); }, Reads{0});  // from the last splat's grid: the step's dt
  step.effects(Limits);      // obstacles: obstacle field, obstacle gradient (the shapes at t + dt)
  step.pass(std::string("splat ") + splatting::name(method_), [this] { splatter_.accumulate(particles_, splatOptions()); },
            splatter_.reads([this] { return splatOptions(); }));
  step.pass("normalise", [this] { splatter_.normalise(); }, Reads{1});  // the grid: rho, u^n
  step.effects(Splat);       // (none of the course's effects)
  step.pass("forces", [this] { applyForces(); }, Reads{[this] {  // u^{n+1} = u^n + dt (-grad(P)/rho + g)
    const int density = 1 + (walls_ ? 1 : 0) + (extra_ ? 1 : 0);  // rho_t: rho (+ rho_walls) (+ rho_extra)
    return 4 * density + (forces().pressure == Pressure::EquationOfState ? density : 0) + 1;  // four neighbours, (eos) the cell, u
  }});
  step.pass("walls", [this] { applyWalls(); }, Reads{1});
  step.effects(ForceStage);  // (none: wall_density lends the forces its texture, it has no pass)
  step.effects(Boundaries);  // obstacles: obstacle boundary
  step.effects(Projection);  // projection: divergence, jacobi, project
  step.pass("blend", [this] { blendGridIntoParticles(); },  // PIC/FLIP: u_p from u^n and u^{n+1}
            Reads{8, Reads::Particle}.plus(Reads{4, Reads::Particle, Reads::BufferValues}));  // u^n and u^{n+1} sampled; x_p, u_p
  step.pass("move", [this] { moveThroughGrid(); },  // RK2 through u^{n+1}, kept inside the box
            Reads{[this] { return params_.choice("integrator") == "euler" ? 4 : 8; }, Reads::Particle}.plus(
                Reads{4, Reads::Particle, Reads::BufferValues}));  // one or two samples of u^{n+1}; x_p, u_p
  step.effects(Particles);   // (none of the course's effects)
  step.effects(Correction);  // obstacles: push out
  step.effects(EmitStage);   // emitter: emit
  // [/listing]
}

void PicFlip::limitDt() {
  // max|u| and the liquid's largest density (acousticDensity) of the last splat: the advective
  // and acoustic limits, and dt from them.
  if (params_.choice("timestep") == "auto") measureLimits();
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= manualLimit(params_);
}

void setForceLaw(const Program& p, const Forces& f, float dt, float dx) {
  p.set("u_pressure", int(f.pressure));
  p.set("u_k", f.k);
  p.set("u_rho0", f.eos.rho0);
  p.set("u_gamma", f.eos.gamma);
  p.set("u_pressureClamp", int(f.eos.clamp));
  p.set("u_gravity", f.gravity);
  p.set("u_dt", dt);
  p.set("u_dx", dx);
}

void PicFlip::applyForces() {
  const Forces f = forces();
  Program& p = forces_;
  p.use();
  p.texture("u_grid", 0, splatter_.gridField().texture());
  p.texture("u_walls", 1, (walls_ ? *walls_ : splatter_.gridField()).texture());
  p.set("u_wallDensity", int(walls_ != nullptr));
  p.texture("u_extra", 2, (extra_ ? *extra_ : splatter_.gridField()).texture());
  p.set("u_extraDensity", int(extra_ != nullptr));
  p.set("u_extraChannel", extraChannel_);
  setForceLaw(p, f, float(stepDt_), float(dx()));
  sf::gl::drawFullscreen(velocityNew_.write());
  velocityNew_.swap();
}

void PicFlip::applyWalls() {  // chapter 02's pass: no velocity into a wall in the edge cells
  density_pressure::applyWalls(wallsPass_, velocityNew_);
}

void PicFlip::blendGridIntoParticles() {
  blendParticles(blend_, particles_, splatter_.gridField(), velocityNew_.read(), float(n_), params_.f("r"));
}

void PicFlip::moveThroughGrid() {
  moveParticles(move_, particles_, velocityNew_.read(), float(stepDt_), float(n_), params_.i("integrator"));
}

void declareParameters(sf::app::Registry& p) {
  splatting::declareSplatParameters(p, "auto");
  p.addInt("resolution", 256, 16, 1024, "cells", "grid cells across the unit square (the paper's liquid: 256)").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "the grids' storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  // The default is chapter 02's clamped equation of state, not the paper's literal form: with
  // a = -k grad(rho) nothing marks a rest density, so the thin free surface is pushed out at
  // about the sound speed and the liquid spreads through the box as a heavy gas (pool.toml's
  // comment has the figures; the book's page 05 shows it). The clamp lets the surface, where the
  // splat is thinner than rho0, feel no pressure, so gravity holds it.
  p.addChoice("pressure", "eos", {"paper", "eos"},
              "paper: a = -k grad(rho + rho_walls), the paper's form as written (a heavy gas: its surface flies off); "
              "eos: chapter 02's -grad(P)/rho, P = k((rho/rho0)^gamma - 1) (with pressure_clamp: a liquid)");
  p.addFloat("k", 200, 1e-3, 1e5, "(domain/s)^2",
             "stiffness: the sound speed is c = sqrt(k gamma / rho0) (eos) or sqrt(k rho) (paper); 200: c ~ 14 domain/s");
  sf::app::declareStiffness(p);  // k chosen from the budget (app/stiffness.h)
  p.addChoice("gamma", "1", {"1", "3", "5", "7"}, "eos only: the exponent of P = k((rho/rho0)^gamma - 1)");
  p.addBool("pressure_clamp", true, "eos only: P = max(P, 0), so the thin liquid at the surface does not pull (off: it does, and the 1/rho blows up there)");
  p.addChoice("rest_density", "initial", {"initial", "manual"},
              "rho0: initial measures it from the first splat (the liquid as seeded), manual takes the rho0 parameter")
      .rebuilds();
  p.addFloat("rho0", 1, 1e-3, 1e3, "density", "the rest density when rest_density = manual (a uniform fill splats 1)");
  p.addFloat("gravity", 9.81, -100, 100, "domain/s^2", "downward acceleration (the domain is 1 m across: 9.81 is Earth's)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x min(dx/c, dx/max|u|), chapter 02's limits");
  p.addFloat("dt", 1e-4, 0, 1, "s", "the time step when timestep = manual (must be > 0)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the smallest limit");
  p.addFloat("r", 0.05, 0, 1, "", "PIC share of the blend: 1 pure PIC (smooth, loses energy), 0 pure FLIP; the paper's liquid 0.05");
  p.addChoice("integrator", "rk2", {"rk2", "euler"}, "the particles' move through u^{n+1}: the midpoint rule or one Euler step");
  p.addInt("max_particles", 131072, 1, 1 << 21, "particles",
           "the particle buffer: the most a scene may seed, and what an emitter fills before it stops")
      .rebuilds();
  p.addChoice("display", "look", {"look", "particles", "density", "surface", "speed"},
              "what is drawn: look, the liquid's shaded surface (the window's picture); the diagnostic views: the particles "
              "coloured by speed, the splatted density, the surface in flat colours, the grid's speed");
  p.addFloat("surface_threshold", 0.5, 0.01, 10, "",
             "look and surface displays (and the stats' liquid): the density (units of a uniform fill) that is liquid");
  // The look's parameters (display = look): what it draws, never what the liquid does.
  p.addFloat("look_blur", 1.5, 0, 8, "cells",
             "look: the display-only Gaussian blur's sigma before the threshold (0: the splat as it is; the physics reads the splat)");
  p.addFloat("look_light", 135, 0, 360, "degrees",
             "look: where the light comes from in the picture's plane, anticlockwise from +x (90: above), 45 degrees up from it");
  p.addChoice("look_tint", "depth", {"depth", "speed"},
              "look: the water's blue, light to deep, by the depth below the surface (look_depth) or by the speed (display_max)");
  p.addInt("look_depth", 24, 1, 64, "cells", "look: the depth below the surface that look_tint = depth draws deepest");
  p.addFloat("look_foam", 0.8, 0, 1, "", "look: the foam's strength (0: none): white where the liquid is fast, spray where it is isolated");
  p.addFloat("foam_speed", 1.5, 0.01, 100, "domain/s", "look: the speed at which foam begins (full at twice it)");
  p.addChoice("colormap", "viridis", {"viridis", "gray", "diverging"}, "how values become colours");
  p.addFloat("display_max", 3, 1e-3, 100, "", "the top of the colormap: speed in domain/s, density in units of a uniform fill");
  p.addFloat("brush_radius", 0.05, 0.005, 0.5, "domain", "radius of the mouse brush that pushes the liquid");
}

namespace {

void declareProjection(sf::app::Registry& p) {
  p.addInt("jacobi", 20, 1, 200, "iterations", "Jacobi iterations of chapter 02's projection of u^{n+1}, air included").rebuilds();
}

// The scene's [[emitter]]s: a centre outside the box, or a disk reaching past a wall (its
// particles would start off the grid), fails at its line; so does a negative rate.
std::vector<Emitter> readEmitters(const sf::app::Scene& scene) {
  if (scene.empty()) return {};
  return density_pressure::readList<Emitter>(scene, "emitter", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "u", "v", "rate"});
    Emitter e;
    e.x = scene.number(t, "x", e.x), e.y = scene.number(t, "y", e.y);
    e.radius = scene.positive(t, "radius", e.radius);
    e.u = scene.number(t, "u", e.u), e.v = scene.number(t, "v", e.v);
    e.rate = scene.number(t, "rate", e.rate);
    density_pressure::checkInside(scene, t, "emitter", e.x, e.y);
    if (e.x - e.radius < 0 || e.x + e.radius > 1 || e.y - e.radius < 0 || e.y + e.radius > 1) {
      std::ostringstream m;
      m << "emitter disk (centre (" << e.x << ", " << e.y << "), radius " << e.radius
        << ") reaches outside the box [0, 1] x [0, 1]: its particles would start off the grid";
      scene.fail(t.get("radius") ? *t.get("radius") : static_cast<const toml::node&>(t), m.str());
    }
    if (e.rate < 0) scene.fail(*t.get("rate"), "emitter rate must be >= 0 particles per second");
    return e;
  });
}

// The liquid the scene's [[shape]]s seed (splatting::seedSceneParticles: a shape outside the box
// fails at its line), with each particle's velocity the optional u, v (domain/s) of the last
// shape it lies in: keys chapter 01's shape reader is told to let through, read here.
Points seedLiquid(const sf::app::Scene& scene, int n, int perCell, std::uint64_t seed, size_t limit, Points* velocities) {
  const std::vector<std::string> velocityKeys = {"u", "v"};
  const Points x = splatting::seedSceneParticles(scene, n, perCell, seed, limit, velocityKeys);
  *velocities = Points::Zero(x.rows(), 2);
  const toml::node* list = scene.table().get("shape");  // an array of tables: seedSceneParticles checked it
  if (!list) return x;
  std::vector<std::pair<double, double>> speeds;
  bool moving = false;
  for (const auto& item : *list->as_array()) {
    const toml::table& t = *item.as_table();
    speeds.emplace_back(scene.number(t, "u", 0), scene.number(t, "v", 0));
    moving = moving || t.get("u") || t.get("v");
  }
  if (!moving) return x;
  const std::vector<advection::Shape> shapes = advection::readShapes(scene, velocityKeys);
  for (Eigen::Index p = 0; p < x.rows(); ++p)
    for (size_t k = shapes.size(); k-- > 0;)
      if (advection::dyeAt({shapes[k]}, x(p, 0), x(p, 1)) > 0) {
        (*velocities)(p, 0) = float(speeds[k].first), (*velocities)(p, 1) = float(speeds[k].second);
        break;
      }
  return x;
}

std::string seconds(double s) { return std::isinf(s) ? "inf" : sf::app::format("%.3g s", s); }

}  // namespace

std::vector<sf::app::EffectSpec> effects() {
  return {
      {"wall_density", "rho_walls: the density the walls stand in for, so the liquid is not sucked into them (a texture, made once)",
       {}, true, nullptr},
      {"projection", "`jacobi` iterations of chapter 02's projection after the forces, air included (3 passes, jacobi draws)", {},
       false, declareProjection},
      {"emitter", "the scene's [[emitter]]s pour particles until the buffer (max_particles) is full (builds nothing without one)",
       {}, true, nullptr},
  };
}

// ---- the effects ------------------------------------------------------------------------------

// rho_walls: made once (it depends on the kernel and radius as built, and on rho0) and lent to
// the forces pass; it has no pass of its own.
class PicFlip::WallDensityEffect final : public LiquidEffect {
 public:
  explicit WallDensityEffect(PicFlip& s) : s_(s) {
    field_ = Field({s.n_, s.n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "wall density"});
    const Kernel kernel = Kernel(s.params_.i("kernel"));
    grid_ = pic_flip::wallDensity(s.n_, kernel, s.params_.f("radius"), s.rho0_);
    field_.upload(grid_);
    s.walls_ = &field_;
    s.wallGrid_ = &grid_;  // the same values on the CPU: the dt limits read them every step
  }
  ~WallDensityEffect() override { s_.walls_ = nullptr, s_.wallGrid_ = nullptr; }
  void addPasses(int, sf::gl::PassList&) override {}

 private:
  PicFlip& s_;
  Grid grid_;
  Field field_;
};

// Chapter 02's projection of u^{n+1}: its divergence, jacobi and project passes.
class PicFlip::ProjectionEffect final : public LiquidEffect {
 public:
  explicit ProjectionEffect(PicFlip& s)
      : s_(s), projection_(s.shaders_, s.n_, sf::gl::Precision::F32, s.params_.i("jacobi")) {}
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage == Projection) projection_.addPasses(passes, s_.velocityNew_, float(s_.dx()));
  }
  std::vector<Program*> programs() override { return projection_.programs(); }

 private:
  PicFlip& s_;
  density_pressure::JacobiProjection projection_;
};

// The scene's emitters: each step the particles they owe (pic_flip::emit on the CPU) are
// appended, up to the buffer's capacity and never past it; the first step that finds no room
// says so once and emitting stops.
class PicFlip::EmitterEffect final : public LiquidEffect {
 public:
  explicit EmitterEffect(PicFlip& s) : s_(s) { s.owed_.assign(s.emitters_.size(), 0.0); }
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage != EmitStage || s_.emitters_.empty()) return;
    passes.add("emit", [this] {  // (reads nothing on the GPU: the new particles are uploaded to it)
      if (s_.fullAtStep_ >= 0) return;  // stopped
      const size_t room = s_.particles_.capacity() - s_.particles_.size();
      const Emission e = emit(s_.emitters_, s_.owed_, s_.stepDt_, room, s_.rng_);
      if (e.positions.rows() > 0) s_.addParticles(e.positions, e.velocities);
      if (e.full) {
        s_.fullAtStep_ = s_.steps_ + 1;
        s_.fullAtTime_ = s_.time_ + s_.stepDt_;
        std::fprintf(stderr, "emitter stopped at step %ld (t = %.4g s): the particle buffer (max_particles %zu) is full\n",
                     s_.fullAtStep_, s_.fullAtTime_, s_.particles_.capacity());
      }
    }, sf::gl::Reads{0});
  }

 private:
  PicFlip& s_;
};

// ---- the solver -------------------------------------------------------------------------------

sf::gl::ProgramSources particlePass(const char* vertex) {
  sf::gl::ProgramSources src;
  src.vertex = vertex;
  src.feedback = {"newPosition", "newVelocity"};
  // The gap as the CPU twin has it: a float literal GLSL reads (kWallGap, cells).
  const std::string gap = sf::app::format("%.9g", double(kWallGap));
  src.defines = {{"WALL_GAP", gap.find('.') == std::string::npos ? gap + ".0" : gap}};
  return src;
}

// [listing particle-passes]
void blendParticles(const Program& blend, sf::gl::ParticleSet& particles, const Field& grid, const Field& velocityNew, float cells, float r) {
  blend.use();
  blend.texture("u_grid", 0, grid.texture());
  blend.texture("u_velocity", 1, velocityNew.texture());
  blend.set("u_cells", cells);
  blend.set("u_r", r);
  particles.update(blend);
}

void moveParticles(const Program& move, sf::gl::ParticleSet& particles, const Field& velocityNew, float dt, float cells, int integrator) {
  move.use();
  move.texture("u_velocity", 0, velocityNew.texture());
  move.set("u_dt", dt);
  move.set("u_cells", cells);
  move.set("u_integrator", integrator);
  particles.update(move);
}
// [/listing]

PicFlip::PicFlip(const sf::app::Setup& s, LiquidEffects extra)
    : GridSolver(s, s.params.i("resolution")),
      atomics_(splatting::atomicsSupport(s.gl)),
      method_(splatting::chosenMethod(s.params, atomics_)),
      emitters_(readEmitters(s.scene)),
      rng_(s.seed),
      attributes_(extra.attributes),
      extraEffects_(std::move(extra)) {
  if (method_ != splatting::Method::Rasterizer && !atomics_.compute)
    throw UsageError(std::string("method=") + splatting::name(method_) + ": " + atomics_.why + "; use method=rasterizer");
  if (method_ == splatting::Method::Atomics && params_.choice("atomics") == "float" && !atomics_.floatAdd)
    throw UsageError("atomics=float: this context lacks GL_NV_shader_atomic_float; use atomics=fixed or auto");
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s (or timestep=auto)");

  // The liquid: the scene's shapes seeded at particles_per_cell (a shape outside the box fails
  // at its line). Without a scene, the dam break's column.
  const size_t limit = size_t(params_.i("max_particles"));
  const int perCell = params_.i("particles_per_cell");
  // A scene without [[shape]]s (a pour into an empty box) seeds none: chapter 01's reader would
  // give it Zalesak's disk.
  Points x(0, 2), u(0, 2);
  if (s.scene.empty())  // a solver made without a scene (the program loads kMainScene itself)
    x = seedLiquid(sf::app::Scene::load((sf::sourceRoot() / kMainScene).string()), n_, perCell, s.seed, limit, &u);
  else if (s.scene.table().get("shape"))
    x = seedLiquid(s.scene, n_, perCell, s.seed, limit, &u);
  if (extraEffects_.filterSeeds) extraEffects_.filterSeeds(x, u);  // a later chapter's (07: none inside obstacles)
  const bool pours = !emitters_.empty() && params_.b("emitter");
  const size_t capacity = pours ? limit : std::max<size_t>(1, size_t(x.rows()));
  particles_ = sf::gl::ParticleSet({capacity, 2, attributes_, "particles"});
  particles_.upload(x, u);

  const sf::gl::Precision precision = sf::gl::parsePrecision(params_.choice("precision"));
  splatter_ = splatting::Splatter(shaders_, n_, precision, atomics_);
  velocityNew_ = sf::gl::PingPong({n_, n_, 1, 2, precision, sf::gl::Filter::Nearest, "velocity new"});
  velocityNew_.read().fill(0);

  fullscreen(forces_, "05_pic_flip_liquid/forces.frag");
  fullscreen(wallsPass_, "02_density_pressure/walls.frag");
  keep(blend_ = Program(shaders_, particlePass("05_pic_flip_liquid/blend.vert")));
  keep(move_ = Program(shaders_, particlePass("05_pic_flip_liquid/move.vert")));
  fullscreen(display_, "lib/display.frag");

  // The first splat: the grid of the liquid as seeded, from which the rest density is measured.
  splatter_.splat(particles_, splatOptions());
  if (params_.choice("rest_density") == "manual") {
    rho0_ = params_.f("rho0");
  } else if (particles_.size() > 0) {
    const Grid walls = params_.b("wall_density") ? pic_flip::wallDensity(n_, Kernel(params_.i("kernel")), params_.f("radius"), 1.0f)
                                                 : Grid::Zero(n_, n_);
    rho0_ = restDensityOf(splatter_.readGrid().density, walls);
  }
  if (!(rho0_ > 0)) rho0_ = 1;  // no liquid seeded (an emitter scene): a uniform fill's density

  std::vector<sf::app::EffectSpec> specs = effects();
  specs.insert(specs.end(), extraEffects_.specs.begin(), extraEffects_.specs.end());
  effectNames_ = sf::app::activeEffects(specs, params_);
  for (const std::string& name : effectNames_) {
    if (name == "wall_density") effects_.push_back(std::make_unique<WallDensityEffect>(*this));
    else if (name == "projection") effects_.push_back(std::make_unique<ProjectionEffect>(*this));
    else if (name == "emitter") effects_.push_back(std::make_unique<EmitterEffect>(*this));
    else effects_.push_back(extraEffects_.make(name, *this));  // a later chapter's
  }
  measureLimits();
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= manualLimit(params_);
  buildStep();
}

PicFlip::~PicFlip() = default;

splatting::SplatOptions PicFlip::splatOptions() const {
  splatting::SplatOptions o = splatting::splatOptions(params_, atomics_, mass());
  o.method = method_;
  return o;
}

float PicFlip::mass() const {
  return liquidMass(Kernel(params_.i("kernel")), params_.f("radius"), params_.i("particles_per_cell"));
}

Forces PicFlip::forces() const { return forcesOf(params_); }

Forces PicFlip::forcesOf(const sf::app::Registry& params) const {
  Forces f;
  f.pressure = Pressure(params.i("pressure"));
  f.k = params.f("k");
  f.gravity = params.f("gravity");
  f.eos = {f.k, rho0_, std::stoi(params.choice("gamma")), params.b("pressure_clamp")};
  return f;
}

// The acoustic limit dx/c at the densest liquid last measured (a manual dt measures nothing more).
double PicFlip::manualLimit(const sf::app::Registry& params) const {
  return density_pressure::timeStepLimits(dx(), soundSpeed(forcesOf(params), std::max(maxDensity_, double(rho0_))), 0, 0).acoustic;
}

std::string PicFlip::refuseLive(const sf::app::Registry& params) const {
  if (params.choice("timestep") != "manual" || !withinLimits_) return "";
  const double dt = params.number("dt"), limit = manualLimit(params);
  if (dt <= limit) return "";
  return sf::app::format("timestep = manual, dt = %.3g s: with this value dt is above the liquid's acoustic limit dx/c, %.3g s, "
                         "beyond which the explicit pressure is unstable (the liquid bursts); lower dt first, or timestep = auto",
                         dt, limit);
}

void PicFlip::measureLimits() {
  const GridState g = splatter_.readGrid();
  maxSpeed_ = sf::cpu::maxSpeed(g.u, g.v);
  if (extra_ && extraChanged_) {  // read back only after the effect redrew it, not every step
    extraGrid_ = extra_->downloadChannel(extraChannel_);
    extraChanged_ = false;
    ++extraReads_;
  }
  maxDensity_ = acousticDensity(g.density, wallGrid_ ? *wallGrid_ : Grid(), extra_ ? extraGrid_ : Grid());
}

void PicFlip::setExtraDensity(const Field* field, int channel) {
  extra_ = field;
  extraChannel_ = channel;
  extraChanged_ = true;
}

// The advective limit's speed: the grid's, or a faster boundary's (a moving obstacle).
double PicFlip::limitSpeed() const { return std::max(maxSpeed_, boundarySpeed_); }

double PicFlip::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  const double c = soundSpeed(forces(), std::max(maxDensity_, double(rho0_)));
  return params_.number("safety") * density_pressure::timeStepLimits(dx(), c, limitSpeed(), 0).smallest();
}

sf::app::StiffnessModel PicFlip::stiffness() const {
  sf::app::StiffnessModel m = sf::app::stiffnessModelOf(params_);
  const Forces f = forces();
  const double densest = std::max(maxDensity_, double(rho0_)), rest = rho0_, speed = limitSpeed(), h = dx(),
               safety = params_.number("safety");
  const auto with = [f](double stiffness) {
    Forces g = f;
    g.k = float(stiffness);
    return g;
  };
  m.dtAt = [=](double stiffness) {
    return safety * density_pressure::timeStepLimits(h, soundSpeed(with(stiffness), densest), speed, 0).smallest();
  };
  m.soundAt = [=](double stiffness) { return soundSpeed(with(stiffness), rest); };
  // The speed of a fall through the whole domain, sqrt(2 |g| H): as fast as gravity alone makes
  // the liquid go, so the floor holds before the flow has measured it.
  m.speedScale = std::sqrt(2 * std::abs(double(f.gravity)) * height() * dx());
  return m;
}

void PicFlip::beforeStep() {
  // The splat method switches live, as in chapter 04; one the context lacks is refused with a
  // notice and the one running goes on.
  splatting::Method wanted = splatting::chosenMethod(params_, atomics_);
  notice_.clear();
  if (wanted != splatting::Method::Rasterizer && !atomics_.compute) {
    notice_ = std::string("method=") + splatting::name(wanted) + " is off: " + atomics_.why;
    wanted = method_;
  }
  if (wanted != method_) {
    method_ = wanted;
    buildStep();
  }
}

void PicFlip::addParticles(const Points& x, const Points& u) {
  // Within capacity by construction (emit's `room`); append refuses more before it writes.
  particles_.append(x, u);
}

void PicFlip::setParticles(const Points& positions, const Points& velocities) {
  // A larger set than the scene seeded is given a larger buffer, up to max_particles.
  const size_t limit = size_t(params_.i("max_particles"));
  if (size_t(positions.rows()) > limit)
    throw std::invalid_argument(std::to_string(positions.rows()) + " particles: more than max_particles " + std::to_string(limit));
  if (size_t(positions.rows()) > particles_.capacity())
    particles_ = sf::gl::ParticleSet({size_t(positions.rows()), 2, attributes_, "particles"});
  particles_.upload(positions, velocities);
}

GridState PicFlip::readGrid() const { return splatter_.readGrid(); }

Velocity PicFlip::readNewVelocity() const {
  const Field& f = velocityNew_.read();
  const auto c = sf::cpu::splitChannels(f.download(), n_, n_, 2);
  return {c[0], c[1]};
}

Grid PicFlip::wallDensity() const { return wallGrid_ ? *wallGrid_ : Grid::Zero(n_, n_); }

size_t PicFlip::textureBytes() const {
  size_t b = splatter_.bytes() + 2 * velocityNew_.read().bytes() + speed_.bytes() + (walls_ ? walls_->bytes() : 0);
  for (const sf::gl::LiveField& f : sf::gl::liveFields())
    if (f.name == "divergence" || f.name == "phi") b += f.bytes;  // the projection's, when it runs
  return b;
}

// ---- what the user sees -----------------------------------------------------------------------

Program& PicFlip::program(Program& p, const sf::gl::ProgramSources& sources) {
  if (!p.id()) keep(p = Program(shaders_, sources));
  return p;
}

void PicFlip::paint(const sf::app::Brush& b) {
  // A later chapter's effect built last is asked first (chapter 07's obstacle, dragged); the
  // first that takes the stroke ends it.
  for (auto e = effects_.rbegin(); e != effects_.rend(); ++e)
    if ((*e)->paint(b)) return;
  if (b.dx == 0 && b.dy == 0) return;
  Program& push = program(push_, particlePass("05_pic_flip_liquid/push.vert"));
  push.use();
  push.set("u_brush", b.x, b.y);
  push.set("u_motion", b.dx, b.dy);
  push.set("u_brushRadius", params_.f("brush_radius"));
  push.set("u_dt", float(std::max(stepDt_, 1e-6)));
  push.set("u_cells", float(n_));
  particles_.update(push);
}

sf::gl::ColormapUse PicFlip::draw() {
  const sf::gl::ColormapUse used = drawPicture();
  for (auto& e : effects_) e->drawOver();  // what the effects show over any picture
  return used;
}

sf::gl::ColormapUse PicFlip::drawPicture() {
  const std::string& what = params_.choice("display");
  const int colormap = int(params_.number("colormap"));
  const float top = params_.f("display_max");
  if (what == "look") return drawLook();
  if (what == "particles") {
    Program& points = program(points_, {"04_splatting/points.vert", "04_splatting/points.frag", "", "", {}, {}});
    return splatting::drawParticles(points, particles_, n_, top, colormap);  // chapter 04's
  }
  if (what == "speed") {
    Program& speed = program(speedPass_, {"lib/fullscreen.vert", "04_splatting/speed.frag", "", "", {}, {}});
    if (!speed_.texture()) speed_ = Field({n_, n_, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "speed"});
    return splatting::drawGridSpeed(speed, speed_, splatter_.gridField(), display_, top, colormap);  // chapter 04's
  }
  if (what == "surface") {
    Program& surface = program(surface_, {"lib/fullscreen.vert", "05_pic_flip_liquid/surface.frag", "", "", {}, {}});
    surface.use();
    surface.texture("u_grid", 0, splatter_.gridField().texture());
    surface.set("u_threshold", params_.f("surface_threshold"));
    surface.set("u_densityMax", std::max(top, params_.f("surface_threshold")));
    sf::gl::drawFullscreenBound();
    return sf::gl::noColormap("display = surface (the liquid's look: air, water and its depth in fixed colours)");
  }
  return sf::gl::drawColormap(display_, splatter_.gridField(), 0, 0.0f, top, colormap)  // density: 1 is a uniform fill
      .labelled("density (1: a uniform fill)");
}

// ---- the look (display = look): three picture passes, timed apart from the step's -------------

// [listing look-passes]
// The display-only smoothing of the splat's density (two passes of a Gaussian, x then y), the
// depth below the surface on the grid, then the shading per pixel into the caller's framebuffer.
// The passes read the splat's grid and write fields of their own: no value the step uses changes.
void PicFlip::buildPicture() {
  using sf::gl::Reads;
  const auto taps = [this] { return 1 + 2 * std::min(int(std::ceil(3 * params_.number("look_blur"))), 24); };
  picture_.clear();
  picture_.add("look blur x", [this] { blurForLook(lookRough_, splatter_.gridField(), 1, 0); }, Reads{taps});
  picture_.add("look blur y", [this] { blurForLook(lookSmooth_, lookRough_, 0, 1); }, Reads{taps});
  picture_.add("look depth", [this] { measureLookDepth(); }, Reads{[this] { return 5 + params_.i("look_depth"); }});  // the cell, its four neighbours, the column above
  picture_.add("look shade", [this] { shadeLook(); }, Reads{3 * 4});  // a pixel: the surface, the speed and the raw splat, bilinearly
}
// [/listing]

void PicFlip::blurForLook(Field& out, const Field& source, int x, int y) {
  Program& blur = program(lookBlur_, {"lib/fullscreen.vert", "05_pic_flip_liquid/look_blur.frag", "", "", {}, {}});
  blur.use();
  blur.texture("u_source", 0, source.texture());
  blur.set("u_fromGrid", int(&source == &splatter_.gridField()));
  blur.set("u_axis", float(x), float(y));
  blur.set("u_sigma", params_.f("look_blur"));
  blur.texture("u_walls", 1, (walls_ ? *walls_ : source).texture());
  blur.set("u_hasWalls", int(walls_ != nullptr));
  blur.texture("u_extra", 2, (extra_ ? *extra_ : source).texture());
  blur.set("u_hasExtra", int(extra_ != nullptr));
  blur.set("u_extraChannel", extraChannel_);
  blur.set("u_rho0", rho0_);
  sf::gl::drawFullscreen(out);
}

void PicFlip::measureLookDepth() {
  Program& depth = program(lookDepth_, {"lib/fullscreen.vert", "05_pic_flip_liquid/look_depth.frag", "", "", {}, {}});
  depth.use();
  depth.texture("u_smoothed", 0, lookSmooth_.texture());
  depth.set("u_threshold", params_.f("surface_threshold"));
  depth.set("u_depthCells", params_.i("look_depth"));
  sf::gl::drawFullscreen(lookRough_);  // (rho, grad rho, depth): the x pass's field, free again
}

void PicFlip::shadeLook() {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(callerFramebuffer_));
  glViewport(callerViewport_[0], callerViewport_[1], callerViewport_[2], callerViewport_[3]);
  Program& look = program(look_, {"lib/fullscreen.vert", "05_pic_flip_liquid/look.frag", "", "", {}, {}});
  const double angle = params_.number("look_light") * M_PI / 180, up = M_PI / 4;
  look.use();
  look.texture("u_surface", 0, lookRough_.texture());
  look.texture("u_smoothed", 1, lookSmooth_.texture());
  look.texture("u_grid", 2, splatter_.gridField().texture());
  look.set("u_threshold", params_.f("surface_threshold"));
  look.set("u_light", float(std::cos(angle) * std::cos(up)), float(std::sin(angle) * std::cos(up)), float(std::sin(up)));
  look.set("u_tint", params_.choice("look_tint") == "speed" ? 1 : 0);
  look.set("u_depthCells", float(params_.i("look_depth")));
  look.set("u_speedMax", params_.f("display_max"));
  look.set("u_foam", params_.f("look_foam"));
  look.set("u_foamSpeed", params_.f("foam_speed"));
  look.set("u_particlePeak", mass() * splatting::kernelW(Kernel(params_.i("kernel")), 0, params_.f("radius")));
  sf::gl::drawFullscreenBound();
}

sf::gl::ColormapUse PicFlip::drawLook() {
  if (!lookRough_.texture()) {
    // Filtered: the shading pass reads them between cell centres through the texture unit.
    lookRough_ = Field({n_, n_, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Linear, "look surface"});
    lookSmooth_ = Field({n_, n_, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Linear, "look smoothed"});
    buildPicture();
  }
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &callerFramebuffer_);
  glGetIntegerv(GL_VIEWPORT, callerViewport_);
  picture_.run();
  picture_.collect(false);
  return sf::gl::noColormap(sf::app::format(
      "display = look: the liquid's surface (density %g after a %g-cell blur), lit from %g degrees, tinted by %s, foam white",
      params_.number("surface_threshold"), params_.number("look_blur"), params_.number("look_light"), params_.choice("look_tint").c_str()));
}

sf::gl::PassList* PicFlip::picturePasses() { return params_.choice("display") == "look" && lookRough_.texture() ? &picture_ : nullptr; }

const Field& PicFlip::pictureDensity() const {
  return params_.choice("display") == "look" && lookRough_.texture() ? lookRough_ : splatter_.gridField();
}

std::vector<sf::cpu::NamedArray> PicFlip::fields() {
  const GridState g = readGrid();
  const Velocity u = readNewVelocity();
  std::vector<sf::cpu::NamedArray> out = {
      sf::cpu::NamedArray::fromGrid("density", g.density), sf::cpu::NamedArray::fromGrid("u", g.u),
      sf::cpu::NamedArray::fromGrid("v", g.v), sf::cpu::NamedArray::fromGrid("weight", g.weight),
      sf::cpu::NamedArray::fromGrid("u_new", u.u), sf::cpu::NamedArray::fromGrid("v_new", u.v),
      sf::cpu::namedPoints("particles_x", particles_.positions()), sf::cpu::namedPoints("particles_u", particles_.velocities())};
  for (auto& e : effects_) e->fields(out);
  return out;
}

sf::cpu::Diagnostics PicFlip::diagnose() {
  const GridState g = readGrid();
  sf::cpu::Diagnostics d = sf::cpu::diagnose(g.density, &g.u, &g.v, dx());
  d.divergence_l2 = density_pressure::divergenceL2(readNewVelocity(), float(dx()));
  const Points x = particles_.positions(), u = particles_.velocities();
  d.nan_count += long((!x.isFinite()).count() + (!u.isFinite()).count());
  const Forces f = forces();
  const double c = soundSpeed(f, rho0_);
  const density_pressure::TimeStepLimits l =
      density_pressure::timeStepLimits(dx(), soundSpeed(f, std::max(maxDensity_, double(rho0_))), limitSpeed(), 0);
  d.extra = {{"particles", double(x.rows())},
             {"particles_in_domain", double(splatting::particlesInDomain(x))},
             {"particles_per_cell_max", double(splatting::particlesPerCellMax(x, n_))},
             {"rho0", rho0_},
             {"sound_speed", c},
             {"dt_acoustic", l.acoustic},
             {"dt_advective", l.advective},
             {"particle_kinetic_energy", particleKineticEnergy(u, mass())},
             {"potential_energy", potentialEnergy(x, mass(), f.gravity)},
             {"front_x", surgeFront(x, kFrontBand)}};
  // The liquid is where the splat (with the walls' share, as the pressure sees it) reaches
  // surface_threshold; only its compression counts, its thin cells being the surface.
  const Grid seen = g.density + wallDensity();
  const Grid liquid = (seen >= float(params_.number("surface_threshold"))).cast<float>();
  const density_pressure::Compressibility w =
      density_pressure::compressibility(seen, {g.u, g.v}, rho0_, [&](double r) { return soundSpeed(f, r); }, liquid, true);
  d.extra.emplace_back("density_error", w.densityError);  // max (rho + rho_walls)/rho0 - 1 above 0, over the liquid
  d.extra.emplace_back("mach", w.mach);                   // max |u| / c(rho) over the liquid
  for (auto& e : effects_) e->diagnose(d);
  return d;
}

std::vector<Program*> PicFlip::morePrograms() {
  std::vector<Program*> all = splatter_.programs();
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  return all;
}

std::string PicFlip::status() const {
  const double c = soundSpeed(forces(), rho0_);
  std::string s = sf::app::format("%zu particles on %d^2, splat %s, r = %g, c = %.3g domain/s, dt = %s %s", particles_.size(), n_,
                                  splatting::methodLabel(params_, method_).c_str(), params_.number("r"), c, params_.choice("timestep").c_str(),
                                  seconds(chooseDt()).c_str());
  if (fullAtStep_ >= 0)
    s += sf::app::format("; the emitter stopped at step %ld (t = %.4g s): the particle buffer (max_particles %zu) is full",
                         fullAtStep_, fullAtTime_, particles_.capacity());
  if (!notice_.empty()) s += "; " + notice_;
  return s;
}

sf::app::Chapter chapter() {
  return {"05_pic_flip_liquid",
          "the PIC/FLIP liquid: particles splatted to a grid, explicit density pressure, the grid's change blended back",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<PicFlip>(s); },
          {"shape", "emitter"},
          effects(),
          kMainScene,
          kSmallScene};
}

}  // namespace pic_flip
