// Chapter 08's 3D smoke (smoke_3d.h): its parameters, its step, its effects and what it shows.
//
//   effect       fields (FieldSpec::name)           passes (stage)
//   smoke        "smoke" (ping-pong, n^3, R)        smoke: emit (Sources, with an emitter of smoke),
//                                                   smoke: advect (Transport)
//   temperature  "temperature" (ping-pong, n^3, R)  temperature: emit (Sources, with an emitter of heat),
//                                                   temperature: advect + cool (Transport)
//   buoyancy     none                               buoyancy (Forces)
// A scalar's emit pass draws each ball's box of cells only and adds into the field in place
// (gl::drawVolumeBox, additive blending): in 3D a whole-volume pass to change one ball would cost
// nearly what the transport does. The cooling, which changes every cell, rides in the transport.
// The core: "state" (ping-pong, n^3, RGBA: u, v, w, rho - the rest density at build), the passes "emitters: velocity" (with
// an emitter that pushes), "one pass", and "particles: move" (with particles > 0).
#include "smoke_3d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "app/errors.h"
#include "app/text.h"
#include "density_pressure_cpu.h"
#include "gas_scene.h"  // chapter 02's readList

namespace going3d {

using sf::gl::Field;
using sf::gl::PassList;
using sf::gl::PingPong;
using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
  p.addInt("resolution", 32, 8, 256, "cells", "grid cells along each axis of the unit cube (the paper's smoke: 64)").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "texture storage: fp16 halves the memory traffic (the paper's), keeps ~3 digits")
      .rebuilds();
  p.addChoice("density_storage", "difference", {"difference", "whole"},
              "the state's density: difference stores rho - rho0 (fp16 keeps the small changes near rest); whole stores rho "
              "(fp16 rounds it to 2^-11 below 1 and 2^-10 above: small gains vanish, small losses grow, the mass drains)")
      .rebuilds();
  p.addFloat("rho0", 1, 1e-3, 1e3, "density", "rest density: the gas starts here and the pressure pulls it back");
  // Chapter 03's gas: soft, so that a plume rises visibly; its viscosity where the viscous and the
  // damping limits meet in 3D, nu = c dx / sqrt(6) (32 cells: c = sqrt(0.1)).
  p.addFloat("k", 0.1, 1e-4, 1e4, "density (domain/s)^2", "stiffness of the equation of state P = k((rho/rho0)^gamma - 1)");
  p.addChoice("gamma", "1", {"1", "3", "5", "7"}, "exponent of the equation of state: 1 the paper's eq. (4), 3-7 Becker & Teschner");
  p.addBool("pressure_clamp", false, "P = max(P, 0): thin gas does not pull (BT07's clamp)");
  p.addBool("density_clamp", true, "clamp rho to [0.5, 3] rho0 after the continuity (GCE11)");
  p.addChoice("continuity", "advective", {"advective", "conservative"},
              "advective: the fetched rho compressed by div u (chapter 03's); conservative: donor-cell face fluxes (chapter 02's: no mass lost)");
  p.addFloat("nu", 4e-3, 0, 1, "domain^2/s", "kinematic viscosity: it must out-damp the one pass's sound (dt <= nu/c^2)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x the smallest of the acoustic, viscous and damping limits");
  p.addFloat("dt", 0.005, 0, 1, "s", "the time step when timestep = manual (a dt beyond a limit runs, and the status says so)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the smallest limit");
  p.addInt("particles", 0, 0, 1000000, "particles", "passive particles advected RK2 through the velocity (the paper's: 100,000)")
      .rebuilds();
  p.addBool("show_particles", true, "draw the particles as points over the picture");
  p.addFloat("particle_brightness", 0.25, 0, 1, "", "what one particle's point adds to the picture");
  p.addChoice("view", "3d", {"3d", "slice"},
              "3d: the smoke ray cast from the orbit camera (drag to turn it); slice: one z layer of `show` through a colormap");
  declareViewParameters(p);
  p.addChoice("show", "smoke", {"smoke", "temperature", "density", "speed"},
              "the field of the z slice shown: an effect's (smoke, temperature) or the gas's; an effect that is off shows density");
  p.addFloat("slice", 0.5, 0, 1, "domain", "the z of the layer shown");
  p.addFloat("display_range", 0.05, 1e-4, 10, "", "colour range of density: rho0 (1 +- r)");
  p.addFloat("speed_range", 0.5, 1e-4, 100, "domain/s", "colour range of speed (0 .. r)");
}

namespace {
void declareSmoke(sf::app::Registry& p) { p.addFloat("smoke_display", 1, 1e-3, 1e3, "1", "smoke shown white at this density (show = smoke)"); }
void declareTemperature(sf::app::Registry& p) {
  p.addFloat("cooling", 0.5, 0, 100, "1/s", "heat decays as T <- T exp(-cooling dt)");
  p.addFloat("temperature_display", 1, 1e-3, 1e3, "1", "temperature at the top of the heat map (show = temperature)");
}
void declareBuoyancy(sf::app::Registry& p) {
  p.addFloat("buoyancy_beta", 1, 0, 1000, "domain/s^2", "lift per unit temperature: v += dt (beta T - alpha s)");
  p.addFloat("buoyancy_alpha", 0.1, 0, 1000, "domain/s^2", "weight per unit smoke density: v += dt (beta T - alpha s)");
}
}  // namespace

std::vector<sf::app::EffectSpec> effectSpecs() {
  return {{"smoke", "soot density on the velocity grid: emitted, advected (2 volume passes a step)", {}, true, declareSmoke},
          {"temperature", "heat above ambient: emitted and cooled, advected (2 volume passes)", {}, true, declareTemperature},
          {"buoyancy", "hot gas rises, soot weighs it down (1 volume pass)", {"smoke", "temperature"}, true, declareBuoyancy}};
}

// ---- the step -------------------------------------------------------------------------------

// [listing step-3d]
// One step, in order: the solver's own passes and, at each stage, the running effects'.
void Smoke3D::buildStep() {
  sf::app::Step step(passes_, effectNames_, effects_);
  step.effects(Sources);  // smoke, temperature: emit, each over its balls' cells
  if (emitVelocity_.id()) step.pass("emitters: velocity", [this] { emitVelocity(); }, sf::gl::Reads{1});  // u held in the balls
  step.effects(Forces);   // buoyancy
  // Its own texel, the six neighbours, eight at the backtrace's midpoint, eight at the departure.
  step.pass("one pass", [this] { onePass(); }, sf::gl::Reads{23});
  step.effects(Transport);  // smoke, temperature: advect through the new velocity (temperature cools)
  if (particles_.capacity())  // RK2, clamped to the box: two trilinear samples of the velocity; x_p
    step.pass("particles: move", [this] { moveParticles(); },
              sf::gl::Reads{16, sf::gl::Reads::Particle}.plus(sf::gl::Reads{3, sf::gl::Reads::Particle, sf::gl::Reads::BufferValues}));
}
// [/listing]

// ---- the scene ------------------------------------------------------------------------------

std::vector<Emitter3> readEmitters(const sf::app::Scene& scene) {
  if (scene.empty()) return {Emitter3{}};
  if (const toml::node* fluid = scene.table().get("fluid"); fluid && scene.string(scene.table(), "fluid", "smoke") != "smoke")
    scene.fail(*fluid, "fluid = '" + scene.string(scene.table(), "fluid", "") + "': chapter 08 runs \"smoke\" or \"liquid\"");
  std::vector<Emitter3> out = density_pressure::readList<Emitter3>(scene, "emitter", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "z", "radius", "smoke", "temperature", "u", "v", "w"});
    Emitter3 e;
    for (auto [key, value] : {std::pair{"x", &e.x}, {"y", &e.y}, {"z", &e.z}}) {
      *value = scene.number(t, key, *value);
      if (*value < 0 || *value > 1) scene.fail(*t.get(key), std::string("emitter ") + key + " = " + sf::app::format("%g", *value) +
                                                                 " lies outside the unit cube [0, 1]");
    }
    e.radius = scene.positive(t, "radius", e.radius);
    for (auto [key, rate] : {std::pair{"smoke", &e.smoke}, {"temperature", &e.temperature}}) {
      *rate = scene.number(t, key, *rate);
      if (*rate < 0) scene.fail(*t.get(key), std::string("emitter ") + key + " rate is negative: an emitter adds, per second, a rate >= 0");
    }
    e.u = scene.number(t, "u", e.u), e.v = scene.number(t, "v", e.v), e.w = scene.number(t, "w", e.w);
    return e;
  });
  if (int(out.size()) > kMaxEmitters3)
    scene.fail(*scene.table().get("emitter"), "at most 8 [[emitter]]s (emit_velocity_3d.frag's MAX_EMITTERS)");
  return out;
}

sf::gl::CellBox coveredCells(const Ball& b) {
  // The ramp reaches the cells floor(c - r) .. ceil(c + r) - 1 along each axis (their centres lie
  // within r + 0.5 of c); one cell more on each side leaves the rounding of the shader's no say.
  const float reach = b.radius + 1.0f;
  auto from = [reach](float c) { return int(std::floor(c - reach)); };
  auto to = [reach](float c) { return int(std::ceil(c + reach)); };
  return {from(b.x), from(b.y), from(b.z), to(b.x), to(b.y), to(b.z)};
}

// ---- the effects ----------------------------------------------------------------------------

namespace {

// A passive scalar on the velocity's grid (smoke, temperature): its field, its sources pass (the
// emitters), its transport pass (with its cooling), its dump, stats and picture.
class Scalar3 final : public SmokeEffect3 {
 public:
  Scalar3(Smoke3D& host, std::string name, double Emitter3::*rate, std::string cooling, std::string displayMax, int colormap)
      : host_(host), name_(std::move(name)), rate_(rate), cooling_(std::move(cooling)), displayMax_(std::move(displayMax)),
        colormap_(colormap) {
    const int n = host.width();
    field_ = PingPong(sf::gl::FieldSpec{n, n, n, 1, host.precision(), sf::gl::Filter::Nearest, name_});
    host.addScalar(name_, field_);
    for (const Emitter3& e : host.emitters()) emits_ = emits_ || e.*rate_ > 0;
    if (emits_) emit_ = sf::gl::volumeProgram(host.shaders(), "08_going_3d/emit_3d.frag");
    advect_ = sf::gl::volumeProgram(host.shaders(), "08_going_3d/advect_scalar_3d.frag");
    slice_ = Program::fullscreen(host.shaders(), "08_going_3d/slice.frag");
  }

  void addPasses(int stage, PassList& passes) override {
    if (stage == Sources && emits_) passes.add(name_ + ": emit", [this] { emit(); }, sf::gl::Reads{0});  // blends, reads nothing
    if (stage == Transport) passes.add(name_ + (cooling_.empty() ? ": advect" : ": advect + cool"), [this] { advect(); }, sf::gl::Reads{17});
  }

  void fields(std::vector<sf::cpu::NamedArray>& out) override { out.push_back(volume().named(name_)); }
  void diagnose(sf::cpu::Diagnostics& d) override {
    const Volume q = volume();
    const double dx = 1.0 / q.nx;
    if (name_ == "smoke") d.extra.emplace_back("smoke_mass", q.values.cast<double>().sum() * dx * dx * dx);  // sum s dx^3
    if (name_ == "temperature") d.extra.emplace_back("temperature_max", q.values.maxCoeff());              // above ambient
    for (float v : q.values) d.nan_count += std::isfinite(v) ? 0 : 1;
  }
  std::optional<sf::gl::ColormapUse> drawSlice(const std::string& show, int layer) override {
    if (show != name_) return std::nullopt;
    slice_.use();
    slice_.texture("u_field", 0, field_.read().texture(), GL_TEXTURE_3D);
    const float top = host_.params().f(displayMax_);
    slice_.set("u_layer", layer), slice_.set("u_channel", 0), slice_.set("u_min", 0.0f), slice_.set("u_max", top);
    slice_.set("u_colormap", colormap_);
    sf::gl::drawFullscreenBound();
    return sf::gl::ColormapUse{true, 0.0f, top, colormap_}.labelled(name_ == "smoke" ? "smoke density s (no unit)"
                                                                                     : "temperature T above the ambient (no unit)");
  }
  std::vector<Program*> programs() override { return {&emit_, &advect_, &slice_}; }

  Volume volume() const {
    const int n = host_.width();
    return sf::cpu::splitVolumeChannels(field_.read().download(), n, n, n, 1)[0];
  }

 private:
  // q += rate dt coverage, ball by ball, over each ball's cells only, in place.
  void emit() {
    emit_.use();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    for (const Ball& b : host_.balls(rate_)) {
      if (b.rate <= 0) continue;
      emit_.set("u_ball", b.x, b.y, b.z, b.radius);
      emit_.set("u_amount", float(host_.dt()) * b.rate);
      sf::gl::drawVolumeBox(emit_, field_.read(), coveredCells(b));
    }
    glDisable(GL_BLEND);
  }
  // q <- q(departure) keep: carried through the new velocity, and cooled (temperature).
  void advect() {
    const float keep = cooling_.empty() ? 1.0f : float(std::exp(-double(host_.params().f(cooling_)) * host_.dt()));
    advect_.use();
    advect_.texture("u_field", 0, field_.read().texture(), GL_TEXTURE_3D);
    advect_.texture("u_state", 1, host_.state().read().texture(), GL_TEXTURE_3D);
    advect_.set("u_h", float(host_.dt() * host_.width()));
    advect_.set("u_keep", keep);
    sf::gl::drawVolume(field_.write());
    field_.swap();
  }

  Smoke3D& host_;
  std::string name_;
  double Emitter3::*rate_;
  std::string cooling_, displayMax_;
  int colormap_;
  bool emits_ = false;
  PingPong field_;
  Program emit_, advect_, slice_;
};

// Buoyancy: v += dt (beta T - alpha s), one volume pass over the state.
class Buoyancy3 final : public SmokeEffect3 {
 public:
  explicit Buoyancy3(Smoke3D& host) : host_(host), force_(sf::gl::volumeProgram(host.shaders(), "08_going_3d/buoyancy_3d.frag")) {}
  void addPasses(int stage, PassList& passes) override {
    if (stage != Forces) return;
    passes.add("buoyancy", [this] {
      PingPong& state = host_.state();
      force_.use();
      force_.texture("u_state", 0, state.read().texture(), GL_TEXTURE_3D);
      force_.texture("u_smoke", 1, host_.scalar("smoke")->read().texture(), GL_TEXTURE_3D);
      force_.texture("u_temperature", 2, host_.scalar("temperature")->read().texture(), GL_TEXTURE_3D);
      force_.set("u_dt", float(host_.dt()));
      force_.set("u_alpha", host_.params().f("buoyancy_alpha"));
      force_.set("u_beta", host_.params().f("buoyancy_beta"));
      sf::gl::drawVolume(state.write());
      state.swap();
    }, sf::gl::Reads{3});  // the state, the smoke and the temperature at the cell
  }
  void fields(std::vector<sf::cpu::NamedArray>&) override {}
  void diagnose(sf::cpu::Diagnostics&) override {}
  std::optional<sf::gl::ColormapUse> drawSlice(const std::string&, int) override { return std::nullopt; }
  std::vector<Program*> programs() override { return {&force_}; }

 private:
  Smoke3D& host_;
  Program force_;
};

std::unique_ptr<SmokeEffect3> makeEffect(const std::string& name, Smoke3D& host) {
  if (name == "smoke") return std::make_unique<Scalar3>(host, "smoke", &Emitter3::smoke, "", "smoke_display", 1);
  if (name == "temperature") return std::make_unique<Scalar3>(host, "temperature", &Emitter3::temperature, "cooling", "temperature_display", 3);
  if (name == "buoyancy") return std::make_unique<Buoyancy3>(host);
  throw std::logic_error("going3d: no effect '" + name + "'");
}

sf::gl::ProgramSources movePass() {
  sf::gl::ProgramSources src;
  src.vertex = "08_going_3d/move_3d.vert";
  src.feedback = {"newPosition", "newVelocity"};
  src.defines = {{"WALL_GAP", sf::app::format("%.9g", double(kWallGap3)) + (kWallGap3 == std::floor(kWallGap3) ? ".0" : "")}};
  return src;
}

}  // namespace

// ---- the solver -----------------------------------------------------------------------------

Smoke3D::Smoke3D(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution"), s.params.i("resolution")), precision_(sf::gl::parsePrecision(s.params.choice("precision"))),
      emitters_(readEmitters(s.scene)) {
  using sf::app::UsageError;
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s");
  if (const std::string why = refuseLive(params_); !why.empty()) throw UsageError(why);

  state_ = PingPong(sf::gl::FieldSpec{n_, n_, n_, 4, precision_, sf::gl::Filter::Nearest, "state"});
  densityOffset_ = params_.choice("density_storage") == "difference" ? params_.f("rho0") : 0.0f;
  setGas(uniformGas(n_, params_.f("rho0")));
  keep(onePass_ = sf::gl::volumeProgram(shaders_, "08_going_3d/one_pass_3d.frag"));
  fullscreen(slice_, "08_going_3d/slice.frag");
  if (std::any_of(emitters_.begin(), emitters_.end(), [](const Emitter3& e) { return e.u != 0 || e.v != 0 || e.w != 0; }))
    keep(emitVelocity_ = sf::gl::volumeProgram(shaders_, "08_going_3d/emit_velocity_3d.frag"));
  if (const int count = params_.i("particles"); count > 0) {
    particles_ = sf::gl::ParticleSet(sf::gl::ParticleSpec{size_t(count), 3, {}, "particles"});
    // Spread uniformly over the box the move keeps them in, at rest, from the run's seed.
    std::mt19937_64 random(s.seed);
    const float gap = kWallGap3 / float(n_);
    std::uniform_real_distribution<float> within(gap, 1.0f - gap);
    sf::cpu::Points x(count, 3);
    for (Eigen::Index r = 0; r < x.rows(); ++r)
      for (int a = 0; a < 3; ++a) x(r, a) = within(random);
    setParticles(x);
    keep(move_ = Program(shaders_, movePass()));
  }
  stepDt_ = chooseDt();
  view_ = std::make_unique<VolumeView>(shaders_, Look::Smoke);

  effectNames_ = sf::app::activeEffects(effectSpecs(), params_);
  for (const std::string& name : effectNames_) effects_.push_back(makeEffect(name, *this));
  buildStep();
}

Smoke3D::~Smoke3D() = default;

std::string Smoke3D::refuseLive(const sf::app::Registry& params) const {
  if (params.choice("timestep") == "auto" && !(params.number("nu") > 0))
    return "nu = 0 with timestep = auto: the one pass needs viscosity to damp its sound (its damping limit nu/c^2 is 0 s); "
           "give nu > 0, or a manual dt";
  return "";
}

// The parameters are live; under dt = auto the fastest gas is read back first (its advective limit).
void Smoke3D::beforeStep() {
  if (params_.choice("timestep") == "auto") {
    const std::vector<float> texels = state_.read().download();  // (u, v, w, rho) a cell
    double top = 0;
    for (size_t c = 0; c + 3 < texels.size(); c += 4)
      top = std::max(top, double(texels[c]) * texels[c] + double(texels[c + 1]) * texels[c + 1] + double(texels[c + 2]) * texels[c + 2]);
    maxSpeed_ = std::sqrt(top);
  }
  stepDt_ = chooseDt();
}

std::vector<Program*> Smoke3D::morePrograms() {
  std::vector<Program*> all = view_->programs();
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  return all;
}

// ---- the passes -----------------------------------------------------------------------------

// [listing one-pass-3d-host]
void Smoke3D::onePass() {
  const density_pressure::EquationOfState eos = equationOfState();
  const float dx = float(1.0 / n_), dt = float(stepDt_);
  onePass_.use();
  onePass_.texture("u_state", 0, state_.read().texture(), GL_TEXTURE_3D);
  onePass_.set("u_dt", dt);
  onePass_.set("u_dx", dx);
  onePass_.set("u_alpha", params_.f("nu") * dt / (dx * dx));  // as onePassStep3() computes it
  onePass_.set("u_k", eos.k);
  onePass_.set("u_rho0", eos.rho0);
  onePass_.set("u_densityOffset", densityOffset_);
  onePass_.set("u_gamma", eos.gamma);
  onePass_.set("u_pressureClamp", int(eos.clamp));
  onePass_.set("u_densityClamp", int(params_.b("density_clamp")));
  onePass_.set("u_conservative", int(params_.choice("continuity") == "conservative"));
  sf::gl::drawVolume(state_.write());
  state_.swap();
}
// [/listing]

void Smoke3D::emitVelocity() {
  emitVelocity_.use();
  emitVelocity_.texture("u_state", 0, state_.read().texture(), GL_TEXTURE_3D);
  std::vector<float> balls, speeds;
  for (const Ball& b : this->balls(&Emitter3::smoke)) balls.insert(balls.end(), {b.x, b.y, b.z, b.radius}), speeds.insert(speeds.end(), {b.u, b.v, b.w});
  emitVelocity_.set("u_ball", balls.data(), int(emitters_.size()), 4);
  emitVelocity_.set("u_speed", speeds.data(), int(emitters_.size()), 3);
  emitVelocity_.set("u_count", int(emitters_.size()));
  sf::gl::drawVolume(state_.write());
  state_.swap();
}

void Smoke3D::moveParticles() {
  move_.use();
  move_.texture("u_state", 0, state_.read().texture(), GL_TEXTURE_3D);
  move_.set("u_dt", float(stepDt_));
  move_.set("u_cells", float(n_));
  particles_.update(move_);
}

std::vector<Ball> Smoke3D::balls(double Emitter3::*rate) const {
  std::vector<Ball> out;
  const float n = float(n_);
  for (const Emitter3& e : emitters_)
    out.push_back({float(e.x) * n, float(e.y) * n, float(e.z) * n, float(e.radius) * n, float(e.*rate), float(e.u), float(e.v), float(e.w)});
  return out;
}

// ---- the gas and its time step --------------------------------------------------------------

density_pressure::EquationOfState Smoke3D::equationOfState() const {
  return {params_.f("k"), params_.f("rho0"), std::stoi(params_.choice("gamma")), params_.b("pressure_clamp")};
}

double Smoke3D::soundSpeed() const { return density_pressure::soundSpeed(equationOfState()); }

namespace {
// The one pass's limits in 3D, from the parameters alone: acoustic dx/c_max, viscous dx^2/(6 nu)
// (the 7-point Laplacian's checkerboard, 12 alpha <= 2), damping nu/c_max^2 (the viscosity must
// out-damp forward Euler's sound, as chapter 03 works out: one_pass_cpu.h); c_max at 3 rho0.
struct Limits3 {
  double acoustic, viscous, damping, advective;
  double smallest() const { return std::min({acoustic, viscous, damping, advective}); }
};
// The advective limit dx / max|u| joins the three of the parameters, as in chapter 03: buoyancy
// and the emitters can drive the gas past its sound, and a step that carries it cells away lets
// the forcing act on gas that is already elsewhere (the plume then speeds up without bound).
Limits3 limits3(const density_pressure::EquationOfState& eos, double dx, double nu, double maxSpeed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double c = density_pressure::soundSpeedAt(eos, density_pressure::kDensityClampHigh * eos.rho0);
  return {c > 0 ? dx / c : inf, nu > 0 ? dx * dx / (6 * nu) : inf, c > 0 ? nu / (c * c) : inf, maxSpeed > 0 ? dx / maxSpeed : inf};
}
}  // namespace

double Smoke3D::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  return params_.number("safety") * limits3(equationOfState(), dx(), params_.number("nu"), maxSpeed_).smallest();
}

PingPong* Smoke3D::scalar(const std::string& name) {
  for (auto& [n, f] : scalars_)
    if (n == name) return f;
  return nullptr;
}

void Smoke3D::addScalar(const std::string& name, PingPong& field) { scalars_.emplace_back(name, &field); }

Gas3 Smoke3D::gas() { return gasOfTexels(state_.read().download(), n_, densityOffset_); }

void Smoke3D::setGas(const Gas3& g) { state_.read().upload(stateTexels(g, densityOffset_)); }

void Smoke3D::setParticles(const sf::cpu::Points& positions) {
  particles_.upload(positions, sf::cpu::Points::Zero(positions.rows(), 3));
}

// ---- what the user sees ---------------------------------------------------------------------

std::string Smoke3D::mouseHelp() const { return "left-drag turns the camera about the cube, right-drag zooms (view = 3d)"; }

void Smoke3D::mouse(sf::app::Registry& params, const sf::app::Brush& brush) {
  if (params.choice("view") == "3d") VolumeView::turnCamera(params, brush);
}

const sf::gl::Field* Smoke3D::pictured() {
  for (const char* name : {"smoke", "temperature"})
    if (sf::gl::PingPong* q = scalar(name)) return &q->read();
  return nullptr;
}

int Smoke3D::pictureWidth() const { return params_.choice("view") == "3d" ? params_.i("picture_width") : n_; }
int Smoke3D::pictureHeight() const { return params_.choice("view") == "3d" ? params_.i("picture_height") : n_; }
sf::gl::PassList* Smoke3D::picturePasses() { return params_.choice("view") == "3d" ? &view_->passes() : nullptr; }

sf::gl::ColormapUse Smoke3D::draw() {
  const bool particlesShown = particles_.capacity() && params_.b("show_particles");
  if (const sf::gl::Field* volume = pictured(); volume && params_.choice("view") == "3d") {
    const sf::gl::ColormapUse used = view_->draw(*volume, 0, params_);
    if (particlesShown) view_->drawParticles(particles_, params_, params_.f("particle_brightness"));
    return used;
  }
  const int layer = std::clamp(int(params_.number("slice") * n_), 0, n_ - 1);
  const std::string show = params_.choice("show");
  const std::string where = sf::app::format(", z slice %d of %d", layer, n_);
  std::optional<sf::gl::ColormapUse> used;
  for (auto& e : effects_)
    if (!used) used = e->drawSlice(show, layer);
  if (used) {
    used->label += where;
  } else {
    slice_.use();
    slice_.texture("u_field", 0, state_.read().texture(), GL_TEXTURE_3D);
    slice_.set("u_layer", layer);
    const float r = params_.f("display_range"), rho0 = params_.f("rho0"), speed = params_.f("speed_range");
    const bool speedShown = show == "speed";
    const float lo = speedShown ? 0.0f : rho0 * (1 - r), hi = speedShown ? speed : rho0 * (1 + r);
    const float stored = speedShown ? 0.0f : densityOffset_;  // channel 3 holds rho less the offset
    slice_.set("u_channel", speedShown ? -1 : 3), slice_.set("u_min", lo - stored), slice_.set("u_max", hi - stored);
    slice_.set("u_colormap", speedShown ? 0 : 2);
    sf::gl::drawFullscreenBound();
    used = sf::gl::ColormapUse{true, lo, hi, speedShown ? 0 : 2};
    used = speedShown ? used->labelled("speed |u| (domain/s)" + where) : used->labelled("density ρ/ρ0" + where, rho0);
  }
  if (particlesShown) view_->drawParticlesAlongZ(particles_, params_.f("particle_brightness"));
  return *used;
}

std::string Smoke3D::status() const {
  std::string effects;
  for (const std::string& e : effectNames_) effects += (effects.empty() ? "" : ", ") + e;
  const Limits3 l = limits3(equationOfState(), dx(), params_.number("nu"), maxSpeed_);
  const double dt = chooseDt();
  // The advective limit is named once the gas moves (a gas at rest has none).
  const std::string advective = std::isfinite(l.advective) ? sf::app::format(", advective dx/max|u| %.3g s", l.advective) : "";
  return sf::app::format("smoke_3d, %d^3: c = %.3g domain/s; limits acoustic dx/c %.3g s, viscous dx^2/(6nu) %.3g s, damping nu/c^2 %.3g s%s; "
                         "dt = %s %.3g s%s; effects: %s; %zu particles",
                         n_, soundSpeed(), l.acoustic, l.viscous, l.damping, advective.c_str(), params_.choice("timestep").c_str(), dt,
                         dt > l.smallest() ? " (EXCEEDS a limit: sound grows)" : "", effects.empty() ? "none" : effects.c_str(),
                         particles_.size());
}

// The dumps ([z, y, x], float32): "density", "u", "v", "w", then each running effect's; with
// particles, "particles_x" and "particles_u" ([N, 3]: the velocity each moved with last).
std::vector<sf::cpu::NamedArray> Smoke3D::fields() {
  const Gas3 g = gas();
  std::vector<sf::cpu::NamedArray> out = {g.rho.named("density"), g.u.named("u"), g.v.named("v"), g.w.named("w")};
  for (auto& e : effects_) e->fields(out);
  if (particles_.capacity()) {
    out.push_back(sf::cpu::namedPoints("particles_x", particles_.positions()));
    out.push_back(sf::cpu::namedPoints("particles_u", particles_.velocities()));
  }
  return out;
}

// The stats: the framework's columns over the n^3 cells (mass sum rho dx^3, kinetic energy sum
// 1/2 rho |u|^2 dx^3, divergence_l2 (sum (D.u)^2 dx^3)^1/2 by centred differences with the edge
// cells clamped), then sound_speed, courant_acoustic (c dt/dx), viscous_number (nu dt/dx^2),
// density_min, density_max (in rho0), density_error (max |rho/rho0 - 1|), mach (max |u|/c(rho)),
// the effects' (smoke_mass, temperature_max) and with particles particles_in_domain (inside
// [0, 1]^3) and particles_per_cell_max.
sf::cpu::Diagnostics Smoke3D::diagnose() {
  const Gas3 g = gas();
  const double h = dx(), cell = h * h * h, rho0 = params_.number("rho0");
  const density_pressure::EquationOfState eos = equationOfState();
  sf::cpu::Diagnostics d;
  double divergence2 = 0, mach = 0, error = 0;
  for (int k = 0; k < n_; ++k)
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i < n_; ++i) {
        const double rho = g.rho(i, j, k), u = g.u(i, j, k), v = g.v(i, j, k), w = g.w(i, j, k);
        for (double x : {rho, u, v, w}) d.nan_count += std::isfinite(x) ? 0 : 1;
        const double speed = std::sqrt(u * u + v * v + w * w);
        d.mass += rho * cell;
        d.kinetic_energy += 0.5 * rho * speed * speed * cell;
        d.max_speed = std::max(d.max_speed, speed);
        const double div = (g.u.clamped(i + 1, j, k) - g.u.clamped(i - 1, j, k) + g.v.clamped(i, j + 1, k) - g.v.clamped(i, j - 1, k) +
                            g.w.clamped(i, j, k + 1) - g.w.clamped(i, j, k - 1)) / (2 * h);
        divergence2 += div * div * cell;
        const double c = density_pressure::soundSpeedAt(eos, rho);
        mach = std::max(mach, speed / (c > 0 ? c : soundSpeed()));
        error = std::max(error, std::abs(rho / rho0 - 1));
      }
  d.divergence_l2 = std::sqrt(divergence2);
  const double c = soundSpeed(), step = dt();
  d.extra = {{"sound_speed", c},
             {"courant_acoustic", c * step / h},
             {"viscous_number", params_.number("nu") * step / (h * h)},
             {"density_min", g.rho.values.minCoeff() / rho0},
             {"density_max", g.rho.values.maxCoeff() / rho0},
             {"density_error", error},
             {"mach", mach}};
  for (auto& e : effects_) e->diagnose(d);
  if (particles_.capacity()) {
    const sf::cpu::Points x = particles_.positions();
    long inside = 0;
    std::vector<int> perCell(size_t(n_) * n_ * n_, 0);
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      bool in = true;
      int at[3];
      for (int a = 0; a < 3; ++a) {
        in = in && x(r, a) >= 0 && x(r, a) <= 1;
        at[a] = std::clamp(int(x(r, a) * n_), 0, n_ - 1);
      }
      inside += in;
      if (std::isfinite(x(r, 0)) && std::isfinite(x(r, 1)) && std::isfinite(x(r, 2))) ++perCell[(size_t(at[2]) * n_ + at[1]) * n_ + at[0]];
      else ++d.nan_count;
    }
    d.extra.emplace_back("particles_in_domain", double(inside));
    d.extra.emplace_back("particles_per_cell_max", double(*std::max_element(perCell.begin(), perCell.end())));
  }
  return d;
}

std::unique_ptr<sf::app::Simulation> makeSmoke3D(const sf::app::Setup& setup) { return std::make_unique<Smoke3D>(setup); }

}  // namespace going3d
