#include "density_pressure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/errors.h"
#include "app/text.h"
#include "hello_grid.h"  // chapter 00's display filter

namespace density_pressure {

using sf::gl::Field;
using sf::gl::Program;

namespace {
// The chapter's own parameters, but the projection's (its effect's, declareProjection below).
void declareGas(sf::app::Registry& p) {
  p.addInt("resolution", 128, 16, 1024, "cells", "grid cells across the unit box").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "texture storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addChoice("velocity_scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack"},
              "u.grad(u) by chapter 01's semi-Lagrangian pass (one, smears) or MacCormack (three, sharper)").rebuilds();
  p.addBool("limiter", true, "clamp MacCormack's velocity to the range of the cells at the departure point");
  p.addChoice("continuity", "advective", {"advective", "conservative"},
              "advective: -u.grad(rho) - rho div(u) (the paper's eq. 1, transport semi-Lagrangian); conservative: -div(rho u), donor cell, mass kept to rounding").rebuilds();
  p.addFloat("rho0", 1, 1e-3, 1e3, "density", "rest density: the gas starts here and the pressure pulls it back");
  // GCE11's K = 0.2 at dt = 0.15 (grid units) is an acoustic Courant number c dt/dx = 0.17:
  // density_pressure_cpu.h works out the mapping.
  p.addFloat("k", 1, 1e-4, 1e4, "density (domain/s)^2",
             "stiffness of P = k((rho/rho0)^gamma - 1); sound speed c = sqrt(k gamma / rho0) (GCE11: c dt/dx = 0.17)");
  sf::app::declareStiffness(p);  // k chosen from the budget (app/stiffness.h)
  p.addChoice("gamma", "1", {"1", "3", "5", "7"}, "exponent of the equation of state: 1 the paper's eq. (4), 3-7 Becker & Teschner");
  p.addBool("pressure_clamp", false, "P = max(P, 0): thin gas does not pull (BT07's clamp)");
  p.addBool("density_clamp", false, "clamp rho to [0.5, 3] rho0 after the continuity pass (GCE11)");
  p.addFloat("nu", 1e-4, 0, 1, "domain^2/s", "kinematic viscosity (GCE11's 0.16-0.55 cells^2/step-unit: nu dt/dx^2 = 0.024-0.083)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x the smallest of the acoustic, advective and viscous limits");
  p.addFloat("dt", 0.002, 0, 1, "s", "the time step when timestep = manual (a dt beyond a limit runs, and the panel says so)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the smallest limit");
  p.addChoice("show", "density", {"density", "pressure", "u", "v"}, "the field on screen");
  p.addFloat("display_range", 0.05, 1e-4, 10, "",
             "colour range: rho0 (1 +- r) for density, +-k r for pressure, +-c r for u and v");
  p.addFloat("brush_radius", 0.06, 0.005, 0.5, "domain", "radius of the mouse's stirring");
  p.addFloat("stir_gain", 20, 0, 1000, "1/s", "velocity added per domain unit the mouse moves (right button damps)");
}
}  // namespace

void declareParameters(sf::app::Registry& p) {
  declareGas(p);
  p.addInt("jacobi", 0, 0, 200, "iterations", "Jacobi iterations of the Poisson projection after the walls (0: none built)").rebuilds();
}

namespace {
void declareProjection(sf::app::Registry& p) {
  p.addInt("jacobi", 20, 1, 200, "iterations", "Jacobi iterations of the Poisson projection after the walls").rebuilds();
}
}  // namespace

std::vector<sf::app::EffectSpec> effects() {
  return {
      {"projection", "`jacobi` iterations of a Poisson projection after the walls (3 passes, jacobi draws; fields divergence, phi)",
       {}, false, declareProjection},
  };
}

// ---- the step ------------------------------------------------------------------------------

// [listing step]
// One step, a pass a line in the order they run; a pass the parameters do not call for is not
// built, nor its fields allocated. Each declares the texels a cell reads (gl::Reads): a
// semi-Lagrangian step 9 (the cell's velocity, then four at the midpoint and four at the
// departure point), a centred stencil the cell and its four neighbours.
void DensityPressure::buildStep() {
  using sf::gl::Reads;
  sf::app::Step step(passes_, effectNames_, effects_);
  step.pass("dt limits", [this] { limitDt(); }, Reads{0});  // max|u|, max rho read back: the step's dt (no shader)
  // u.grad(u): chapter 01's semi-Lagrangian step, or its MacCormack, on the velocity.
  if (scheme_ == VelocityScheme::SemiLagrangian) step.pass("advect velocity", [this] { advectVelocity(); }, Reads{9});
  if (scheme_ == VelocityScheme::MacCormack) {
    step.pass("advect velocity: forward", [this] { carryVelocity(velocity_.read(), forward_, cellsPerStep()); }, Reads{9});
    step.pass("advect velocity: backward", [this] { carryVelocity(forward_, backward_, -cellsPerStep()); }, Reads{9});
    // u^n (also the backtrace's start), its forward and backward step; the limiter (a live
    // switch) adds the midpoint's four and the four cells of the range.
    step.pass("advect velocity: correct", [this] { correctVelocity(); }, Reads{[this] { return params_.b("limiter") ? 11 : 3; }});
  }
  if (continuityForm_ == Continuity::Advective) step.pass("continuity: transport", [this] { transportDensity(); }, Reads{9});
  // rho and the four neighbours' velocities; the conservative form also the cell's velocity and
  // the neighbours' densities.
  step.pass("continuity", [this] { continuity(); }, Reads{continuityForm_ == Continuity::Advective ? 5 : 10});
  step.pass("equation of state", [this] { equationOfStatePass(); }, Reads{1});
  step.pass("pressure gradient", [this] { pressureGradient(); }, Reads{6});  // u, rho, four pressures
  step.pass("viscosity", [this] { viscosity(); }, Reads{5});
  if (!scene_.jets.empty()) step.pass("jet", [this] { holdJets(); }, Reads{2});  // u and rho held in the jets' disks
  step.pass("walls", [this] { walls(); }, Reads{1});
  step.effects(Projection);  // projection: divergence, jacobi, project
}
// [/listing]

// ---- the solver ------------------------------------------------------------------------------

JacobiProjection::JacobiProjection(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision precision, int iterations)
    : iterations_(iterations) {
  const auto spec = [&](const char* name) { return sf::gl::FieldSpec{n, n, 1, 1, precision, sf::gl::Filter::Nearest, name}; };
  divergence_ = Field(spec("divergence"));
  phi_ = sf::gl::PingPong(spec("phi"));
  divergencePass_ = Program::fullscreen(shaders, "02_density_pressure/divergence.frag");
  jacobiPass_ = Program::fullscreen(shaders, "02_density_pressure/jacobi.frag");
  project_ = Program::fullscreen(shaders, "02_density_pressure/project.frag");
}

void JacobiProjection::addPasses(sf::gl::PassList& passes, sf::gl::PingPong& velocity, float dx) {
  passes.add("divergence", [this, &velocity, dx] {
    divergencePass_.use();
    divergencePass_.texture("u_velocity", 0, velocity.read().texture());
    divergencePass_.set("u_dx", dx);
    sf::gl::drawFullscreen(divergence_);
  }, sf::gl::Reads{4});  // the four neighbours' velocities
  passes.add("jacobi", [this, dx] {  // all the iterations, timed as one pass
    phi_.read().fill(0);
    jacobiPass_.use();
    jacobiPass_.texture("u_divergence", 1, divergence_.texture());
    jacobiPass_.set("u_dx", dx);
    for (int k = 0; k < iterations_; ++k) {
      jacobiPass_.texture("u_phi", 0, phi_.read().texture());
      sf::gl::drawFullscreen(phi_.write());
      phi_.swap();
    }
  }, sf::gl::Reads{5 * iterations_});  // each iteration: four neighbours' phi and the divergence
  passes.add("project", [this, &velocity, dx] {
    project_.use();
    project_.texture("u_velocity", 0, velocity.read().texture());
    project_.texture("u_phi", 1, phi_.read().texture());
    project_.set("u_dx", dx);
    sf::gl::drawFullscreen(velocity.write());
    velocity.swap();
  }, sf::gl::Reads{5});  // u and the four neighbours' phi
}

// The projection effect: chapter 02's JacobiProjection (its fields and programs made here, freed
// with it) after the walls, `jacobi` iterations, lent to the solver for its readbacks.
class DensityPressure::ProjectionEffect final : public sf::app::Effect {
 public:
  ProjectionEffect(DensityPressure& s, sf::gl::Precision precision)
      : s_(s), projection_(s.shaders_, s.n_, precision, s.params_.i("jacobi")) {
    s.projection_ = &projection_;
  }
  ~ProjectionEffect() override { s_.projection_ = nullptr; }
  void addPasses(int stage, sf::gl::PassList& passes) override {
    if (stage == Projection) projection_.addPasses(passes, s_.velocity_, float(s_.dx()));
  }
  std::vector<Program*> programs() override { return projection_.programs(); }
  size_t bytes() const { return projection_.bytes(); }

 private:
  DensityPressure& s_;
  JacobiProjection projection_;
};

namespace {
// The effects the registry switches on; where it declares no switch (declareParameters' registry,
// the benchmark's), `jacobi` > 0 runs the projection, as before it was an effect.
std::vector<std::string> switchedOn(const sf::app::Registry& params) {
  if (!params.has("projection")) return params.i("jacobi") > 0 ? std::vector<std::string>{"projection"} : std::vector<std::string>{};
  return sf::app::activeEffects(effects(), params);
}
}  // namespace

DensityPressure::DensityPressure(const sf::app::Setup& s) : DensityPressure(s, switchedOn(s.params)) {}

DensityPressure::DensityPressure(const sf::app::Setup& s, std::vector<std::string> running)
    : GridSolver(s, s.params.i("resolution")),
      scheme_(VelocityScheme(s.params.i("velocity_scheme"))),
      continuityForm_(Continuity(s.params.i("continuity"))),
      scene_(readGasScene(s.scene)),
      effectNames_(std::move(running)) {
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw sf::app::UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s");

  const sf::gl::Precision precision = sf::gl::parsePrecision(params_.choice("precision"));
  const auto spec = [&](int channels, const char* name) {
    return sf::gl::FieldSpec{n_, n_, 1, channels, precision, sf::gl::Filter::Nearest, name};
  };
  velocity_ = sf::gl::PingPong(spec(2, "velocity"));
  density_ = sf::gl::PingPong(spec(1, "density"));
  pressure_ = Field(spec(1, "pressure"));

  fullscreen(advect_, "02_density_pressure/advect_velocity.frag");
  fullscreen(continuity_, "02_density_pressure/continuity.frag");
  fullscreen(stateEquation_, "02_density_pressure/equation_of_state.frag");
  fullscreen(gradient_, "02_density_pressure/pressure_gradient.frag");
  fullscreen(viscosity_, "02_density_pressure/viscosity.frag");
  fullscreen(walls_, "02_density_pressure/walls.frag");
  fullscreen(stir_, "02_density_pressure/stir.frag");
  fullscreen(display_, "00_hello_grid/display.frag");
  if (continuityForm_ == Continuity::Advective) {
    transported_ = Field(spec(1, "density transported"));
    fullscreen(transport_, "01_advection/semi_lagrangian.frag");  // chapter 01's pass, on rho
  }
  if (!scene_.jets.empty()) fullscreen(jet_, "02_density_pressure/jet.frag");
  if (scheme_ == VelocityScheme::MacCormack) {
    forward_ = Field(spec(2, "velocity forward"));
    backward_ = Field(spec(2, "velocity backward"));
    fullscreen(correct_, "02_density_pressure/velocity_maccormack.frag");
  }
  for (const std::string& name : effectNames_) {
    if (name != "projection") throw std::logic_error("DensityPressure: chapter 02 has no effect '" + name + "'");
    effects_.push_back(std::make_unique<ProjectionEffect>(*this, precision));
  }

  const GasState start = initialState(scene_, n_, equationOfState());
  setState(start.density, start.velocity);
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= limits().smallest();
  buildStep();
}

DensityPressure::~DensityPressure() = default;

std::vector<Program*> DensityPressure::morePrograms() {
  std::vector<Program*> all;
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  return all;
}

// ---- the passes -----------------------------------------------------------------------------

void DensityPressure::limitDt() {
  measureLimits();
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= limits().smallest();
}

void DensityPressure::carryVelocity(const Field& what, Field& out, float h) {
  advect_.use();
  advect_.texture("u_field", 0, what.texture());
  advect_.texture("u_velocity", 1, velocity_.read().texture());
  advect_.set("u_h", h);
  sf::gl::drawFullscreen(out);
}

void DensityPressure::advectVelocity() {
  carryVelocity(velocity_.read(), velocity_.write(), cellsPerStep());
  velocity_.swap();
}

void DensityPressure::correctVelocity() {
  correctMacCormack(correct_, velocity_, forward_, backward_, cellsPerStep(), params_.b("limiter"));
}

void DensityPressure::transportDensity() {
  transport_.use();
  transport_.texture("u_field", 0, density_.read().texture());
  transport_.texture("u_velocity", 1, velocity_.read().texture());
  transport_.set("u_h", cellsPerStep());
  sf::gl::drawFullscreen(transported_);
}

void DensityPressure::continuity() {
  const float dx = float(1.0 / n_);
  continuity_.use();
  continuity_.texture("u_density", 0, (continuityForm_ == Continuity::Advective ? transported_ : density_.read()).texture());
  continuity_.texture("u_velocity", 1, velocity_.read().texture());
  continuity_.set("u_dt", float(stepDt_));
  continuity_.set("u_dx", dx);
  continuity_.set("u_conservative", int(continuityForm_ == Continuity::Conservative));
  continuity_.set("u_clamp", int(params_.b("density_clamp")));
  continuity_.set("u_rho0", params_.f("rho0"));
  sf::gl::drawFullscreen(density_.write());
  density_.swap();
}

void DensityPressure::equationOfStatePass() {
  const EquationOfState eos = equationOfState();
  stateEquation_.use();
  stateEquation_.texture("u_density", 0, density_.read().texture());
  stateEquation_.set("u_k", eos.k);
  stateEquation_.set("u_rho0", eos.rho0);
  stateEquation_.set("u_gamma", eos.gamma);
  stateEquation_.set("u_clamp", int(eos.clamp));
  sf::gl::drawFullscreen(pressure_);
}

void DensityPressure::pressureGradient() {
  gradient_.use();
  gradient_.texture("u_velocity", 0, velocity_.read().texture());
  gradient_.texture("u_pressure", 1, pressure_.texture());
  gradient_.texture("u_density", 2, density_.read().texture());
  gradient_.set("u_dt", float(stepDt_));
  gradient_.set("u_dx", float(1.0 / n_));
  gradient_.set("u_rho0", params_.f("rho0"));
  sf::gl::drawFullscreen(velocity_.write());
  velocity_.swap();
}

void DensityPressure::viscosity() {
  const float dx = float(1.0 / n_);
  viscosity_.use();
  viscosity_.texture("u_velocity", 0, velocity_.read().texture());
  viscosity_.set("u_alpha", params_.f("nu") * float(stepDt_) / (dx * dx));  // as viscosityStep() computes it
  sf::gl::drawFullscreen(velocity_.write());
  velocity_.swap();
}

void DensityPressure::holdJets() {
  jet_.use();
  setDisks(jet_, scene_.jets, n_);
  jet_.set("u_rho0", params_.f("rho0"));
  for (sf::gl::PingPong* field : {&velocity_, &density_}) {
    jet_.set("u_density", int(field == &density_));
    jet_.texture("u_field", 0, field->read().texture());
    sf::gl::drawFullscreen(field->write());
    field->swap();
  }
}

void DensityPressure::walls() { applyWalls(walls_, velocity_); }

// ---- the state and its time step ------------------------------------------------------------

EquationOfState DensityPressure::equationOfState() const {
  return {params_.f("k"), params_.f("rho0"), std::stoi(params_.choice("gamma")), params_.b("pressure_clamp")};
}

void DensityPressure::setState(const Grid& density, const Velocity& velocity) {
  density_.read().upload(density);
  velocity_.read().upload(std::vector<const Grid*>{&velocity.u, &velocity.v});
  pressure_.upload(pressure(density, equationOfState()));
  measureLimits();
}

void DensityPressure::measureLimits() {
  const auto vel = sf::cpu::splitChannels(velocity_.read().download(), n_, n_, 2);
  maxSpeed_ = sf::cpu::maxSpeed(vel[0], vel[1]);
  maxDensity_ = density_.read().downloadChannel(0).maxCoeff();
}

TimeStepLimits DensityPressure::limits() const { return limitsWith(params_); }

TimeStepLimits DensityPressure::limitsWith(const sf::app::Registry& params) const {
  const EquationOfState eos{params.f("k"), params.f("rho0"), std::stoi(params.choice("gamma")), params.b("pressure_clamp")};
  return timeStepLimits(dx(), soundSpeedAt(eos, maxDensity_), maxSpeed_, params.number("nu"));
}

// Live, a change that takes a manual dt the gas ran within its limits beyond one of them (k or
// gamma raised: a faster sound; nu raised: a smaller viscous limit; dt itself): the explicit
// pressure or viscosity would grow from then on. A run started beyond them (a blow-up shown on
// purpose) is the learner's choice, and its changes are not refused.
std::string DensityPressure::refuseLive(const sf::app::Registry& params) const {
  if (params.choice("timestep") != "manual" || !withinLimits_) return "";
  const TimeStepLimits l = limitsWith(params);
  const double dt = params.number("dt");
  if (dt <= l.smallest()) return "";
  const TimeStepLimits::Which broken = l.binding();
  const char* rule = broken == TimeStepLimits::Acoustic ? "acoustic dx/c" : broken == TimeStepLimits::Advective ? "advective dx/max|u|" : "viscous dx^2/(4nu)";
  return sf::app::format("timestep = manual, dt = %.3g s: with this value dt is above the gas's %s limit, %.3g s, beyond which "
                         "the explicit step grows; lower dt first, or timestep = auto",
                         dt, rule, l.smallest());
}

double DensityPressure::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  return params_.number("safety") * limits().smallest();
}

// dt = auto with k put in: the acoustic limit at the densest cell and the advective and viscous
// limits of the state now (the ones the next step's "dt limits" pass measures again).
sf::app::StiffnessModel DensityPressure::stiffness() const {
  sf::app::StiffnessModel m = sf::app::stiffnessModelOf(params_);
  const EquationOfState eos = equationOfState();
  const double rhoMax = maxDensity_, speed = maxSpeed_, nu = params_.number("nu"), h = dx(), safety = params_.number("safety");
  const auto with = [eos](double stiffness) {
    EquationOfState e = eos;
    e.k = float(stiffness);
    return e;
  };
  m.dtAt = [=](double stiffness) { return safety * timeStepLimits(h, soundSpeedAt(with(stiffness), rhoMax), speed, nu).smallest(); };
  m.soundAt = [=](double stiffness) { return density_pressure::soundSpeed(with(stiffness)); };
  m.speedScale = speed;
  return m;
}

std::string DensityPressure::status() const {
  using sf::app::format;
  const TimeStepLimits l = limits();
  const auto seconds = [](double s) { return std::isinf(s) ? std::string("inf") : format("%.3g s", s); };
  std::string s = format("c = %.4g domain/s at rest (%.3g cells/s), fastest now %.4g; dt limits: ", soundSpeed(),
                         soundSpeed() / dx(), fastestSoundSpeed());
  s += "acoustic dx/c " + seconds(l.acoustic) + ", advective dx/max|u| " + seconds(l.advective) + ", viscous dx^2/(4nu) " +
       seconds(l.viscous) + "; " + name(l.binding()) + " binds; ";
  const double dt = chooseDt();
  if (params_.choice("timestep") == "auto")
    return s + format("dt = auto = %.3g x %s = %.3g s (c dt/dx = %.3g; GCE11's step is 0.17)", params_.number("safety"),
                      name(l.binding()), dt, soundSpeed() * dt / dx());
  // A dt <= 0 is refused when the solver is built; set in the panel later, it only stops the gas.
  if (!(dt > 0)) return s + "dt = " + params_.param("dt").text() + " s manual: nothing moves (a manual step must be > 0)";
  s += format("dt = %.3g s manual (c dt/dx = %.3g; GCE11's step is 0.17)", dt, soundSpeed() * dt / dx());
  std::string over;
  for (auto w : {TimeStepLimits::Acoustic, TimeStepLimits::Advective, TimeStepLimits::Viscous})
    if (dt > l.of(w)) over += format("%s%s limit by %.3gx", over.empty() ? "" : ", ", name(w), dt / l.of(w));
  return s + (over.empty() ? ", within every limit" : "; EXCEEDS the " + over);
}

size_t DensityPressure::textureBytes() const {
  // A ping-pong pair is two fields of one spec; an empty Field (a pass not built) counts 0.
  return 2 * velocity_.read().bytes() + 2 * density_.read().bytes() + pressure_.bytes() + transported_.bytes() +
         forward_.bytes() + backward_.bytes() + (projection_ ? projection_->bytes() : 0);
}

void applyWalls(const Program& walls, sf::gl::PingPong& velocity) {
  walls.use();
  walls.texture("u_velocity", 0, velocity.read().texture());
  sf::gl::drawFullscreen(velocity.write());
  velocity.swap();
}

void correctMacCormack(const Program& correct, sf::gl::PingPong& velocity, const Field& forward, const Field& backward, float h,
                       bool limiter) {
  correct.use();
  correct.texture("u_field", 0, velocity.read().texture());
  correct.texture("u_forward", 1, forward.texture());
  correct.texture("u_backward", 2, backward.texture());
  correct.set("u_h", h);
  correct.set("u_limiter", int(limiter));
  sf::gl::drawFullscreen(velocity.write());
  velocity.swap();
}

void stirVelocity(const Program& stir, sf::gl::PingPong& velocity, const sf::app::Brush& b, const sf::app::Registry& params) {
  stir.use();
  stir.texture("u_velocity", 0, velocity.read().texture());
  stir.set("u_center", b.x, b.y);
  stir.set("u_motion", b.dx, b.dy);
  stir.set("u_radius", params.f("brush_radius"));
  stir.set("u_gain", params.f("stir_gain"));
  stir.set("u_erase", int(b.erase));
  stir.set("u_cells", float(velocity.read().width()));
  sf::gl::drawFullscreen(velocity.write());
  velocity.swap();
}

void DensityPressure::paint(const sf::app::Brush& b) { stirVelocity(stir_, velocity_, b, params_); }

sf::gl::ColormapUse DensityPressure::draw() {
  const std::string show = params_.choice("show");
  const float r = params_.f("display_range");
  hello::setDisplayFilter(display_, params_);
  if (show == "density") {
    const float rho0 = params_.f("rho0");
    return sf::gl::drawColormap(display_, density_.read(), 0, rho0 * (1 - r), rho0 * (1 + r), 2).labelled("density ρ/ρ0", rho0);
  } else if (show == "pressure") {
    return sf::gl::drawColormap(display_, pressure_, 0, -params_.f("k") * r, params_.f("k") * r, 2).labelled("pressure P / k", params_.f("k"));
  } else {
    const float c = float(soundSpeed());
    return sf::gl::drawColormap(display_, velocity_.read(), show == "u" ? 0 : 1, -c * r, c * r, 2)
        .labelled("velocity " + show + " (domain/s)");
  }
}

std::vector<sf::cpu::NamedArray> DensityPressure::fields() {
  const auto vel = sf::cpu::splitChannels(velocity_.read().download(), n_, n_, 2);
  const Grid div = divergence({vel[0], vel[1]}, float(dx()));
  return {sf::cpu::NamedArray::fromGrid("density", density_.read().downloadChannel(0)),
          sf::cpu::NamedArray::fromGrid("pressure", pressure_.downloadChannel(0)),
          sf::cpu::NamedArray::fromGrid("u", vel[0]), sf::cpu::NamedArray::fromGrid("v", vel[1]),
          sf::cpu::NamedArray::fromGrid("divergence", div)};
}

// The common columns: mass = sum rho dx^2 (mass_drift its relative change), kinetic_energy =
// sum 1/2 rho |u|^2 dx^2, divergence_l2 = the L2 of D u (the divergence the projection removes,
// with the walls' mirror rule; not common/'s clamped one); then the chapter's own below.
sf::cpu::Diagnostics DensityPressure::diagnose() {
  const Grid rho = density_.read().downloadChannel(0), p = pressure_.downloadChannel(0);
  const auto vel = sf::cpu::splitChannels(velocity_.read().download(), n_, n_, 2);
  sf::cpu::Diagnostics d = sf::cpu::diagnose(rho, &vel[0], &vel[1], dx());
  d.kinetic_energy = sf::cpu::kineticEnergy(vel[0], vel[1], &rho, dx());
  d.divergence_l2 = divergenceL2({vel[0], vel[1]}, float(dx()));
  d.nan_count += sf::cpu::nanCount(p);
  const TimeStepLimits l = limits();
  const double rho0 = params_.number("rho0");
  d.extra = {{"sound_speed", soundSpeed()},             // c = sqrt(k gamma / rho0) at rest density, domain/s
             {"sound_speed_max", fastestSoundSpeed()},  // c (rho_max/rho0)^((gamma-1)/2), the fastest in the grid
             {"dt_acoustic", l.acoustic},               // dx / sound_speed_max, s
             {"dt_advective", l.advective},             // dx / max|u| (inf at rest), s
             {"dt_viscous", l.viscous},                 // dx^2 / (4 nu) (inf when nu = 0), s
             {"dt_binding", double(l.binding())},       // the smallest: 0 acoustic, 1 advective, 2 viscous
             {"dt_over_limit", stepDt_ / l.smallest()}, // > 1: a manual dt beyond a limit
             {"density_min", rho.minCoeff() / rho0},    // in units of rho0
             {"density_max", rho.maxCoeff() / rho0},
             {"checkerboard_density", checkerboard(rho)},  // density_pressure::checkerboard() of rho and P
             {"checkerboard_pressure", checkerboard(p)}};
  const EquationOfState eos = equationOfState();
  const Compressibility c = compressibility(rho, {vel[0], vel[1]}, rho0, [&](double r) { return soundSpeedAt(eos, r); });
  d.extra.emplace_back("density_error", c.densityError);  // max |rho/rho0 - 1| over every cell
  d.extra.emplace_back("mach", c.mach);                   // max |u| / c(rho)
  return d;
}

sf::app::Chapter chapter() {
  return {"02_density_pressure", "density-based pressure: a weakly compressible gas, its sound speed, and the Poisson alternative",
          [](sf::app::Registry& p) {
            declareGas(p);  // and the projection as an effect, with its own `jacobi`
            hello::declareDisplayFilter(p);
          },
          [](const sf::app::Setup& s) { return std::make_unique<DensityPressure>(s); },
          {"bump", "box", "jet", "taylor_green"},
          effects()};
}

}  // namespace density_pressure
