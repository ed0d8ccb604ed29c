#include "one_pass_smoke.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "app/errors.h"
#include "app/text.h"
#include "one_pass_cpu.h"
#include "smoke_effects_cpu.h"

namespace one_pass_smoke {

using sf::gl::Field;
using sf::gl::Program;

namespace {

// A chapter 02 parameter whose default chapter 03 changes (the value follows: nothing is set yet).
// A name chapter 02 does not declare is a mistake in this file: it throws rather than do nothing.
void redefault(sf::app::Registry& p, const std::string& name, double value) {
  for (sf::app::Param& q : p.all())
    if (q.name == name) {
      q.value = q.defaultValue = value;
      return;
    }
  throw std::logic_error("redefault: chapter 02 declares no parameter '" + name + "'");
}

density_pressure::EquationOfState eosOf(const sf::app::Registry& params) {
  return {params.f("k"), params.f("rho0"), std::stoi(params.choice("gamma")), params.b("pressure_clamp")};
}

// The one pass's limits that a manual dt must keep: those of the parameters (k, gamma, rho0, nu).
// With nu = 0 there is no damping limit to keep: the undamped one pass, whose sound grows at any
// dt, is a manual dt's to show (dt = auto refuses it).
OnePassLimits manualLimits(const sf::app::Registry& params, double dx) {
  OnePassLimits l = onePassLimits(eosOf(params), dx, params.number("nu"), 0);
  if (!(params.number("nu") > 0)) l.damping = std::numeric_limits<double>::infinity();
  return l;
}

}  // namespace

void declareParameters(sf::app::Registry& p) {
  density_pressure::declareParameters(p);
  // Chapter 03's defaults. 256 velocity cells: the paper's 2D smoke grid. The gas is softer than
  // chapter 02's (smaller k, a slower sound) so that a plume rises visibly in a few hundred steps;
  // the viscosity is large enough to damp the one pass's forward-Euler sound (nu dt/dx^2 >=
  // (c dt/dx)^2, one_pass_cpu.h), near c dx / 2, where the viscous and damping limits meet.
  // GCE11 clamps the density to [0.5, 3] rho0: on, so that a step past the limits stays bounded.
  // safety stays chapter 02's 0.5: the three limits are for a gas at rest, and a moving gas
  // needs a margin (the book's chapter 03 says where a larger safety failed).
  redefault(p, "resolution", 256);
  redefault(p, "k", 0.1);
  redefault(p, "nu", 6e-4);
  redefault(p, "density_clamp", 1);
  for (sf::app::Param& q : p.all())
    if (q.name == "show") {
      q.choices = {"look", "smoke", "temperature", "fuel", "fire", "curl", "density", "speed", "u", "v"};
      q.value = q.defaultValue = 0;
      q.help = "the picture: look (the smoke lit, the fire glowing: smoke_look.h), an effect's field (smoke, temperature, fuel, "
               "fire, curl) or the gas's; an effect that is off shows density";
    } else if (q.name == "display_range") {
      q.help = "colour range of density: rho0 (1 +- r)";
    }
  p.addChoice("solver", "one-pass", {"one-pass", "split", "split-jacobi"},
              "one-pass: GCE11's single draw; split: chapter 02's passes; split-jacobi: those and `jacobi` Poisson iterations")
      .rebuilds();
  p.addChoice("density_transport", "semi-lagrangian", {"semi-lagrangian", "centred"},
              "one pass: u.grad(rho) by the fetch that carries u (stable) or by centred differences (GCE11 as written; "
              "grows at high Mach)");
  p.addChoice("state_fetch", "bilinear", {"bilinear", "cubic"},
              "one pass: the state at x - dt u read bilinear (GCE11; adds a viscosity ~ |u| dx/2) or by a limited "
              "Catmull-Rom cubic (16 reads for 4, far less viscosity)");
  p.addInt("smoke_resolution", 512, 16, 2048, "cells", "smoke grid cells across (smoke, temperature, fuel): at least resolution")
      .rebuilds();
  p.addChoice("scalar_scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack", "bfecc"},
              "transport of the passive scalars: chapter 01's schemes")
      .rebuilds();
  p.addBool("scalar_limiter", true, "clamp MacCormack's and BFECC's scalars to the cells they were interpolated from");
  p.addFloat("speed_range", 0.5, 1e-4, 100, "domain/s", "colour range of speed (0 .. r) and of u, v (+-r)");
  p.addFloat("brush_amount", 5, 0, 1000, "per second", "what the mouse adds to the smoke and heat under it, per second");
  declareLookParameters(p);
}

Solver solverOf(const sf::app::Registry& params) { return Solver(params.i("solver")); }

// ---- the step ------------------------------------------------------------------------------

// [listing step]
// One step, in order: the solver's own passes and, at each stage, the running effects' (in the
// chapter's order of effects; a later chapter's effects add at the same stages).
void OnePassSmoke::buildStep() {
  sf::app::Step step(passes_, effectNames_, effects_);
  step.effects(Sources);  // smoke, temperature, fire's fuel: emit (temperature also cools); 07's obstacles: mask distance, obstacle field
  // split: chapter 02's "dt limits", the step's dt (the effects' sources above take the last step's).
  if (split_) addSplit(step, SplitPart::DtLimits);
  step.effects(Inflow);     // emitters: velocity (u held in the disks of those that push)
  step.effects(Reactions);  // fire: burn
  step.effects(Forces);     // buoyancy; vorticity: curl, confinement
  step.effects(Flow);       // none: the gas is the solver's own, next
  if (split_) addSplit(step, SplitPart::Flow);  // chapter 02's passes after its "dt limits"
  // The one pass reads each texel it needs once: its own, the four neighbours (velocity and
  // density from one texel), four at the backtrace's midpoint and four at the departure point;
  // the cubic fetch reads the 4 x 4 cells around it and the four of its clamp's range instead.
  if (!split_) step.pass("one pass", [this] { onePass(); }, sf::gl::Reads{[this] { return params_.choice("state_fetch") == "cubic" ? 29 : 13; }});
  step.effects(Boundaries);  // none of chapter 03's; 07's obstacles: obstacle boundary
  step.effects(Transport);   // smoke, temperature, fire's fuel: advect (by the scalar_scheme's passes)
}
// [/listing]

// ---- the scene ------------------------------------------------------------------------------

SmokeScene readSmokeScene(const sf::app::Scene& scene) {
  SmokeScene s;
  if (scene.empty()) {  // without --scene: scenes/plume.toml's emitter, bottom centre
    s.emitters.push_back(Emitter{0.5, 0.08, 0.05, 1, 1, 0, 0, 0});
    return s;
  }
  s.gas = density_pressure::readGasScene(scene);
  s.emitters = density_pressure::readList<Emitter>(scene, "emitter", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "smoke", "temperature", "fuel", "u", "v"});
    Emitter e;
    e.x = scene.number(t, "x", e.x), e.y = scene.number(t, "y", e.y);
    e.radius = scene.positive(t, "radius", e.radius);
    for (auto [key, rate] : {std::pair{"smoke", &e.smoke}, {"temperature", &e.temperature}, {"fuel", &e.fuel}}) {
      *rate = scene.number(t, key, *rate);
      if (*rate < 0) {
        std::ostringstream m;
        m << "emitter " << key << " rate " << *rate << " is negative: an emitter adds, per second, a rate >= 0";
        scene.fail(*t.get(key), m.str());
      }
    }
    e.u = scene.number(t, "u", e.u), e.v = scene.number(t, "v", e.v);
    density_pressure::checkInside(scene, t, "emitter", e.x, e.y);
    return e;
  });
  if (int(s.emitters.size()) > kMaxEmitters)
    scene.fail(*scene.table().get("emitter"), "at most 8 [[emitter]]s (emit_velocity.frag's MAX_EMITTERS)");
  return s;
}

// ---- the solver -----------------------------------------------------------------------------

OnePassSmoke::OnePassSmoke(const sf::app::Setup& s, EffectCatalogue effects)
    : GridSolver(s, s.params.i("resolution")),
      catalogue_(std::move(effects)),
      scalarN_(s.params.i("smoke_resolution")),
      precision_(sf::gl::parsePrecision(s.params.choice("precision"))),
      solver_(solverOf(s.params)),
      scene_(readSmokeScene(s.scene)) {
  using sf::app::UsageError;
  if (scalarN_ < n_)
    throw UsageError("smoke_resolution = " + std::to_string(scalarN_) + " is below resolution = " + std::to_string(n_) +
                     ": the smoke grid must be at least as fine as the velocity grid");
  // `jacobi` counts for split-jacobi only.
  const int jacobi = params_.i("jacobi");
  if (solver_ != Solver::SplitJacobi && jacobi > 0)
    throw UsageError("jacobi = " + std::to_string(jacobi) + " with solver = " + params_.choice("solver") +
                     ": the Jacobi iterations run with solver = split-jacobi only (set it, or jacobi = 0)");
  if (solver_ == Solver::SplitJacobi && jacobi == 0)
    throw UsageError("solver = split-jacobi with jacobi = 0: give it iterations (jacobi >= 1), or use solver = split");
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s");
  if (const std::string why = refusal(params_); !why.empty()) throw UsageError(why);
  if (solver_ == Solver::OnePass && !scene_.gas.jets.empty())
    throw UsageError("[[jet]] is chapter 02's nozzle, run by its split passes: with solver = one-pass use an "
                     "[[emitter]] with u, v (or solver = split)");

  // The core's fields first, then the effects' (each makes its own when built).
  const density_pressure::GasState start = density_pressure::initialState(scene_.gas, n_, equationOfState());
  if (solver_ == Solver::OnePass) {
    state_ = sf::gl::PingPong(sf::gl::FieldSpec{n_, n_, 1, 4, precision_, sf::gl::Filter::Nearest, "state"});
    fullscreen(onePass_, "03_one_pass_smoke/one_pass.frag");
  } else {
    // split-jacobi: chapter 02's projection effect with `jacobi` iterations; split: none of its effects.
    split_ = std::make_unique<density_pressure::DensityPressure>(
        s, solver_ == Solver::SplitJacobi ? std::vector<std::string>{"projection"} : std::vector<std::string>{});
  }
  setState(start.density, start.velocity);
  fullscreen(display_, "lib/display.frag");
  fullscreen(speed_, "03_one_pass_smoke/speed.frag");
  fullscreen(stir_, "02_density_pressure/stir.frag");
  stepDt_ = chooseDt();
  if (!split_) withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= manualLimits(params_, dx()).smallest();

  effectNames_ = sf::app::activeEffects(catalogue_.specs, params_);
  for (const std::string& name : effectNames_) effects_.push_back(catalogue_.make(name, *this));
  look_ = std::make_unique<SmokeLook>(*this);
  buildStep();
}

OnePassSmoke::~OnePassSmoke() = default;

// The live parameters' combinations this solver cannot run: refused at start-up (the constructor)
// and, in the window, at the change that would reach one (nu and timestep are read every step).
std::string OnePassSmoke::refusal(const sf::app::Registry& params) const {
  // Without viscosity the one pass amplifies every sound wave (acousticEigenvalue, one_pass_cpu.h):
  // its damping limit nu / c^2 is 0, and dt = auto would take steps of no time at all.
  if (solver_ == Solver::OnePass && params.choice("timestep") == "auto" && !(params.number("nu") > 0))
    return "nu = 0 with solver = one-pass and timestep = auto: the one pass needs viscosity to damp its sound "
           "(its damping limit nu/c^2 is 0 s); give nu > 0, or solver = split, or a manual dt";
  return "";
}

// Live, also a change that takes a manual dt the running one pass kept within its limits beyond
// one of them (k or gamma raised: a faster sound; nu raised past the viscous limit or lowered past
// the damping one; dt itself): the sound would grow from then on. A run started beyond them (a
// blow-up shown on purpose) is the learner's choice, and its changes are not refused.
std::string OnePassSmoke::refuseLive(const sf::app::Registry& params) const {
  if (std::string why = refusal(params); !why.empty()) return why;
  if (solver_ != Solver::OnePass || params.choice("timestep") != "manual" || !withinLimits_) return "";
  const OnePassLimits l = manualLimits(params, dx());
  const double dt = params.number("dt");
  if (dt <= l.smallest()) return "";
  const char* which = l.smallest() == l.damping ? "damping nu/c^2" : (l.smallest() == l.viscous ? "viscous dx^2/(4nu)" : "acoustic dx/c");
  return sf::app::format("timestep = manual, dt = %.3g s: with this value dt is above the one pass's %s limit, %.3g s, and its sound "
                         "would grow; lower dt first, or timestep = auto",
                         dt, which, l.smallest());
}

void OnePassSmoke::beforeStep() {
  if (split_) return;  // the split solver sets its own dt, in its "dt limits" pass
  // The parameters are live; max|u| is read back under dt = auto only (a manual dt ignores it).
  if (params_.choice("timestep") == "auto") measureSpeed();
  stepDt_ = chooseDt();
  withinLimits_ = params_.choice("timestep") == "auto" || stepDt_ <= manualLimits(params_, dx()).smallest();
}

std::vector<Program*> OnePassSmoke::morePrograms() {
  std::vector<Program*> all;
  for (auto& e : effects_)
    for (Program* p : e->programs()) all.push_back(p);
  if (split_)
    for (Program* p : split_->programs()) all.push_back(p);
  for (Program* p : look_->programs()) all.push_back(p);
  return all;
}

// ---- the passes -----------------------------------------------------------------------------

void OnePassSmoke::addSplit(sf::app::Step& step, SplitPart part) {
  // Chapter 02's passes as they are: their closures step split_'s own fields.
  for (const sf::gl::Pass& p : split_->passes().passes())
    if ((p.name == "dt limits") == (part == SplitPart::DtLimits)) step.pass(p.name, p.run, p.reads);
}

// [listing one-pass-host]
void OnePassSmoke::onePass() {
  const density_pressure::EquationOfState eos = equationOfState();
  const float dx = float(1.0 / n_), dt = float(stepDt_);
  onePass_.use();
  onePass_.texture("u_state", 0, state_.read().texture());
  onePass_.set("u_dt", dt);
  onePass_.set("u_dx", dx);
  onePass_.set("u_alpha", params_.f("nu") * dt / (dx * dx));  // as onePassStep() computes it
  onePass_.set("u_k", eos.k);
  onePass_.set("u_rho0", eos.rho0);
  onePass_.set("u_gamma", eos.gamma);
  onePass_.set("u_pressureClamp", int(eos.clamp));
  onePass_.set("u_densityClamp", int(params_.b("density_clamp")));
  onePass_.set("u_centredTransport", int(params_.choice("density_transport") == "centred"));
  onePass_.set("u_cubicFetch", int(params_.choice("state_fetch") == "cubic"));
  sf::gl::drawFullscreen(state_.write());
  state_.swap();
}
// [/listing]

// ---- the gas and its time step --------------------------------------------------------------

density_pressure::EquationOfState OnePassSmoke::equationOfState() const { return eosOf(params_); }

double OnePassSmoke::soundSpeed() const { return density_pressure::soundSpeed(equationOfState()); }

double OnePassSmoke::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  const OnePassLimits l = onePassLimits(equationOfState(), dx(), params_.number("nu"), maxSpeed_);
  return params_.number("safety") * l.smallest();
}

void OnePassSmoke::measureSpeed() {
  const std::vector<Grid> c = sf::cpu::splitChannels(state_.read().download(), n_, n_, 4);
  maxSpeed_ = sf::cpu::maxSpeed(c[0], c[1]);
}

double OnePassSmoke::dt() const { return split_ ? split_->dt() : stepDt_; }

sf::app::StiffnessModel OnePassSmoke::stiffness() const {
  if (split_) return split_->stiffness();
  sf::app::StiffnessModel m = sf::app::stiffnessModelOf(params_);
  const density_pressure::EquationOfState eos = equationOfState();
  const double h = dx(), nu = params_.number("nu"), safety = params_.number("safety");
  const auto with = [eos](double stiffness) {
    density_pressure::EquationOfState e = eos;
    e.k = float(stiffness);
    return e;
  };
  // The damping limit nu/c^2 grows as k falls: a softer gas needs less viscosity to stay damped.
  const double speed = maxSpeed_;
  m.dtAt = [=](double stiffness) { return safety * onePassLimits(with(stiffness), h, nu, speed).smallest(); };
  m.soundAt = [=](double stiffness) { return density_pressure::soundSpeed(with(stiffness)); };
  m.speedScale = speed;  // and the session's last look at max|u|
  return m;
}

sf::gl::PingPong& OnePassSmoke::velocity() { return split_ ? split_->velocityPair() : state_; }

sf::gl::PingPong* OnePassSmoke::scalar(const std::string& name) {
  for (auto& [n, f] : scalars_)
    if (n == name) return f;
  return nullptr;
}

void OnePassSmoke::addScalar(const std::string& name, sf::gl::PingPong& field) {
  for (auto& [n, f] : scalars_)
    if (n == name) {
      f = &field;
      return;
    }
  scalars_.emplace_back(name, &field);
}

GasEffect* OnePassSmoke::effect(const std::string& name) {
  for (size_t k = 0; k < effectNames_.size(); ++k)
    if (effectNames_[k] == name) return effects_[k].get();
  return nullptr;
}

Field& OnePassSmoke::state() { return split_ ? split_->velocity() : state_.read(); }

Grid OnePassSmoke::density() { return split_ ? split_->density().downloadChannel(0) : state_.read().downloadChannel(2); }

Velocity OnePassSmoke::flow() {
  const Field& f = state();
  const auto channels = sf::cpu::splitChannels(f.download(), n_, n_, f.channels());
  return {channels[0], channels[1]};
}

void OnePassSmoke::setState(const Grid& density, const Velocity& velocity) {
  if (split_) {
    split_->setState(density, velocity);
    return;
  }
  state_.read().upload(std::vector<const Grid*>{&velocity.u, &velocity.v, &density});
}

size_t OnePassSmoke::textureBytes() const {
  return split_ ? split_->textureBytes() : 2 * state_.read().bytes();
}

// ---- what the user sees ---------------------------------------------------------------------

void OnePassSmoke::paint(const sf::app::Brush& b) {
  // The effect built last is asked first (it lies over the gas: chapter 07's obstacle); the
  // first one that takes the stroke ends it.
  for (auto e = effects_.rbegin(); e != effects_.rend(); ++e)
    if ((*e)->paint(b)) return;
  density_pressure::stirVelocity(stir_, velocity(), b, params_);  // the core stirs the flow
}

std::string OnePassSmoke::mouseHelp() const {
  return "left-drag adds smoke and heat and pushes the gas, right-drag stills it";
}

sf::gl::ColormapUse OnePassSmoke::draw() {
  const sf::gl::ColormapUse used = drawPicture();
  for (auto& e : effects_) e->drawOver();  // what the effects show over any picture
  return used;
}

sf::gl::PassList* OnePassSmoke::picturePasses() {
  return params_.choice("show") == "look" && look_->canDraw() ? &look_->passes() : nullptr;
}

sf::gl::ColormapUse OnePassSmoke::drawPicture() {
  const std::string show = params_.choice("show");
  showNote_.clear();
  if (show == "look" && look_->canDraw()) return look_->draw();
  for (auto& e : effects_)
    if (const std::optional<sf::gl::ColormapUse> used = e->draw(show)) return *used;
  const float r = params_.f("display_range"), rho0 = params_.f("rho0"), speed = params_.f("speed_range");
  const Field& vel = state();
  if (show == "speed") return sf::gl::drawColormap(speed_, vel, 0, 0, speed, 0).labelled("speed |u| (domain/s)");
  if (show == "u" || show == "v")
    return sf::gl::drawColormap(display_, vel, show == "u" ? 0 : 1, -speed, speed, 2).labelled("velocity " + show + " (domain/s)");
  if (show == "look") showNote_ = "show = look but neither smoke nor temperature runs: showing density";
  else if (show != "density") showNote_ = "show = " + show + " but no effect running draws it: showing density";
  const Field& rho = split_ ? split_->density() : state_.read();
  return sf::gl::drawColormap(display_, rho, split_ ? 0 : 2, rho0 * (1 - r), rho0 * (1 + r), 2).labelled("density ρ/ρ0", rho0);
}

std::string OnePassSmoke::status() const {
  std::string effects;
  for (const std::string& e : effectNames_) effects += (effects.empty() ? "" : ", ") + e;
  const std::string tail = "; effects: " + (effects.empty() ? std::string("none") : effects) +
                           (showNote_.empty() ? "" : "; " + showNote_);
  if (split_) return params_.choice("solver") + " (chapter 02's passes): " + split_->status() + tail;
  const OnePassLimits l = onePassLimits(equationOfState(), dx(), params_.number("nu"), maxSpeed_);
  const double dt = chooseDt(), c = soundSpeed();
  const double courant = c * dt / dx(), viscous = params_.number("nu") * dt / (dx() * dx());
  // The advective limit once the gas moves (dt = auto reads max|u| before each step).
  const std::string advective = std::isfinite(l.advective) ? sf::app::format(", advective dx/max|u| %.3g s", l.advective) : "";
  return sf::app::format(
             "one-pass: c = %.3g domain/s; limits acoustic dx/c %.3g s, viscous dx^2/(4nu) %.3g s, damping nu/c^2 %.3g s%s; "
             "dt = %s %.3g s: acoustic Courant c dt/dx = %.3g, nu dt/dx^2 = %.3g %s (c dt/dx)^2 = %.3g%s",
             c, l.acoustic, l.viscous, l.damping, advective.c_str(), params_.choice("timestep").c_str(), dt, courant, viscous,
             viscous >= courant * courant ? ">=" : "<", courant * courant, dt > l.smallest() ? " (EXCEEDS a limit: sound grows)" : "") +
         tail;
}

// The dumps ([y, x], float32): "density", "u", "v", then each running effect's.
std::vector<sf::cpu::NamedArray> OnePassSmoke::fields() {
  const Velocity u = flow();
  std::vector<sf::cpu::NamedArray> out = {sf::cpu::NamedArray::fromGrid("density", density()),
                                          sf::cpu::NamedArray::fromGrid("u", u.u),
                                          sf::cpu::NamedArray::fromGrid("v", u.v)};
  for (auto& e : effects_) e->fields(out);
  return out;
}

sf::cpu::Diagnostics OnePassSmoke::diagnose() {
  const Grid rho = density();
  const Velocity u = flow();
  sf::cpu::Diagnostics d = sf::cpu::diagnose(rho, &u.u, &u.v, dx());
  d.kinetic_energy = sf::cpu::kineticEnergy(u.u, u.v, &rho, dx());
  d.divergence_l2 = density_pressure::divergenceL2(u, float(dx()));
  const double rho0 = params_.number("rho0"), c = soundSpeed(), step = dt();
  d.extra = {{"sound_speed", c},                                                    // at rest density, domain/s
             {"courant_acoustic", c * step / dx()},                                 // c dt/dx
             {"viscous_number", params_.number("nu") * step / (dx() * dx())},       // nu dt/dx^2
             {"density_min", rho.minCoeff() / rho0},                                // in units of rho0
             {"density_max", rho.maxCoeff() / rho0},
             {"enstrophy", enstrophy(curl(u, float(n_)))}};  // sum 1/2 w^2 dx^2, w the centred curl
  const density_pressure::EquationOfState eos = equationOfState();
  const density_pressure::Compressibility gas =
      density_pressure::compressibility(rho, u, rho0, [&](double r) { return density_pressure::soundSpeedAt(eos, r); });
  d.extra.emplace_back("density_error", gas.densityError);  // max |rho/rho0 - 1| over every cell
  d.extra.emplace_back("mach", gas.mach);                   // max |u| / c(rho)
  for (auto& e : effects_) e->diagnose(d);  // then each running effect's columns
  return d;
}

sf::app::Chapter chapter() {
  sf::app::Chapter c = {"03_one_pass_smoke",
                        "one-pass smoke and fire: the gas in one draw a step, and only the effects a scene calls for",
                        declareParameters,
                        [](const sf::app::Setup& s) { return std::make_unique<OnePassSmoke>(s); },
                        {"emitter", "bump", "box", "jet", "taylor_green"},
                        effectSpecs()};
  // Without --scene: the solver's own plume (scenes/plume.toml), or on a software renderer its
  // 128^2 variant, which moves within seconds there.
  c.smallScene = "chapters/03_one_pass_smoke/scenes/plume_small.toml";
  return c;
}

}  // namespace one_pass_smoke
