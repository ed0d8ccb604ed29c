#include "advection.h"

#include "hello_grid.h"  // chapter 00's brush

#include <cmath>
#include <limits>

#include "app/text.h"

namespace advection {

using sf::gl::Field;
using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
  p.addChoice("scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack", "bfecc"},
              "semi-lagrangian: one pass, smears; maccormack, bfecc: 3 or 4 passes, sharper").rebuilds();
  p.addBool("limiter", true, "clamp maccormack/bfecc to the range of the cells at the departure point (no new extremes)");
  declareFlowParameters(p);
  p.addInt("resolution", 128, 16, 1024, "cells", "grid cells across the unit square").rebuilds();
  p.addChoice("precision", "fp32", {"fp32", "fp16"}, "texture storage: fp16 halves the memory traffic, keeps ~3 digits").rebuilds();
  p.addChoice("sampling", "bilinear", {"bilinear", "hardware"},
              "bilinear: exact, from 4 texelFetch; hardware: the texture filter (faster, ~8-bit weights on GPUs)").rebuilds();
  hello::declareBrushAndView(p, "dye");
}

// [listing step]
// One step of the chosen scheme, a pass a line; only these passes and their fields are built.
// Each pass declares the texels a cell reads (gl::Reads): a semi-Lagrangian step reads 9, the
// cell's own velocity, then the velocity at the midpoint and the dye at the departure point,
// four each.
void Advection::buildStep() {
  sf::app::Step step(passes_);
  // The limiter is a live switch: with it a pass also reads the four cells at the departure point.
  const auto limited = [this](int without, int with) { return sf::gl::Reads{[=] { return params_.b("limiter") ? with : without; }}; };
  // The velocity of the step's middle time: RK2 along a time-dependent flow stays second order.
  step.pass("velocity", [this] { fillVelocity(time_ + 0.5 * stepDt_); }, sf::gl::Reads{0});  // a formula, no field
  if (scheme_ == Scheme::SemiLagrangian) step.pass("advect", [this] { advect(); }, sf::gl::Reads{9});
  if (scheme_ != Scheme::SemiLagrangian) {
    step.pass("forward", [this] { forward(); }, sf::gl::Reads{9});    // the dye one step on
    step.pass("backward", [this] { backward(); }, sf::gl::Reads{9});  // and back: the error of a round trip
  }
  // phi, its forward and its backward step at the cell; with the limiter its backtrace, 1 + 4, and range.
  if (scheme_ == Scheme::MacCormack) step.pass("correct", [this] { correct(); }, limited(3, 12));
  if (scheme_ == Scheme::Bfecc) {
    step.pass("compensate", [this] { compensate(); }, sf::gl::Reads{2});  // phi and its round trip at the cell
    step.pass("advect compensated", [this] { advectCompensated(); }, limited(9, 13));
  }
}
// [/listing]

Advection::Advection(const sf::app::Setup& s)
    : GridSolver(s, s.params.i("resolution")),
      scheme_(Scheme(s.params.i("scheme"))),
      shapes_(readShapes(s.scene)),
      startFlow_(flow()) {
  const bool hardware = params_.choice("sampling") == "hardware";
  const sf::gl::FieldSpec spec{n_, n_, 1, 1, sf::gl::parsePrecision(params_.choice("precision")),
                               hardware ? sf::gl::Filter::Linear : sf::gl::Filter::Nearest, "dye"};
  // The other fields are the dye's shape under their own names (--describe lists them).
  auto named = [&spec](const char* name, int channels = 1) {
    sf::gl::FieldSpec s = spec;
    s.name = name;
    s.channels = channels;
    return s;
  };
  dye_ = sf::gl::PingPong(spec);
  velocity_ = Field(named("velocity", 2));
  dye_.read().upload(initialDye(shapes_, n_));

  // Every program of the chosen scheme, reading fields through the chosen sampling.
  std::map<std::string, std::string> defines;
  if (hardware) defines["SF_HARDWARE_FILTER"] = "1";
  auto build = [&](Program& p, const char* fragment) { keep(p = Program::fullscreen(shaders_, fragment, defines)); };
  build(velocityPass_, "01_advection/velocity.frag");
  build(semiLagrangian_, "01_advection/semi_lagrangian.frag");
  build(paint_, "00_hello_grid/paint.frag");  // chapter 00's brush
  build(display_, "00_hello_grid/display.frag");
  if (scheme_ != Scheme::SemiLagrangian) {
    forward_ = Field(named("forward"));
    backward_ = Field(named("backward"));
  }
  if (scheme_ == Scheme::MacCormack) build(macCormack_, "01_advection/maccormack.frag");
  if (scheme_ == Scheme::Bfecc) {
    compensated_ = Field(named("compensated"));
    build(compensate_, "01_advection/bfecc_compensate.frag");
    build(bfeccAdvect_, "01_advection/bfecc_advect.frag");
  }

  stepDt_ = dt();
  fillVelocity(0.5 * stepDt_);
  buildStep();
}

void Advection::beforeStep() {
  stepDt_ = dt();
  if (flow() != startFlow_) exactPossible_ = false;  // the closed form is for one flow from t = 0
}

// ---- the passes -----------------------------------------------------------------------------

void Advection::semiLagrangian(const Field& in, Field& out, float h) {
  semiLagrangian_.use();
  semiLagrangian_.texture("u_field", 0, in.texture());
  semiLagrangian_.texture("u_velocity", 1, velocity_.texture());
  semiLagrangian_.set("u_h", h);
  sf::gl::drawFullscreen(out);
}

void Advection::advect() {
  semiLagrangian(dye_.read(), dye_.write(), cellsPerStep());
  dye_.swap();
}

void Advection::forward() { semiLagrangian(dye_.read(), forward_, cellsPerStep()); }

void Advection::backward() { semiLagrangian(forward_, backward_, -cellsPerStep()); }

void Advection::correct() {
  macCormack_.use();
  macCormack_.texture("u_field", 0, dye_.read().texture());
  macCormack_.texture("u_forward", 1, forward_.texture());
  macCormack_.texture("u_backward", 2, backward_.texture());
  macCormack_.texture("u_velocity", 3, velocity_.texture());
  macCormack_.set("u_h", cellsPerStep());
  macCormack_.set("u_limiter", int(params_.b("limiter")));
  sf::gl::drawFullscreen(dye_.write());
  dye_.swap();
}

void Advection::compensate() {
  compensate_.use();
  compensate_.texture("u_field", 0, dye_.read().texture());
  compensate_.texture("u_backward", 1, backward_.texture());
  sf::gl::drawFullscreen(compensated_);
}

void Advection::advectCompensated() {
  bfeccAdvect_.use();
  bfeccAdvect_.texture("u_field", 0, dye_.read().texture());
  bfeccAdvect_.texture("u_compensated", 1, compensated_.texture());
  bfeccAdvect_.texture("u_velocity", 2, velocity_.texture());
  bfeccAdvect_.set("u_h", cellsPerStep());
  bfeccAdvect_.set("u_limiter", int(params_.b("limiter")));
  sf::gl::drawFullscreen(dye_.write());
  dye_.swap();
}

// ---- the flow and its time step ---------------------------------------------------------------

FlowSpec Advection::flow() const {
  return flowFromParameters(params_);
}

int Advection::stepsPerPeriod() const {
  const FlowSpec f = flow();
  if (peak_ < 0 || f != peakFlow_) peak_ = peakSpeed(f, n_), peakFlow_ = f;
  return stepsFor(f.period, peak_, n_, params_.number("cfl"));
}

double Advection::dt() const { return params_.number("period") / stepsPerPeriod(); }

void fillFlowVelocity(const Program& velocityPass, Field& velocity, const FlowSpec& f, double t) {
  velocityPass.use();
  velocityPass.set("u_flow", int(f.kind));
  velocityPass.set("u_time", float(t));
  velocityPass.set("u_period", float(f.period));
  velocityPass.set("u_translation", float(f.u), float(f.v));
  velocityPass.set("u_cells", float(velocity.width()));
  sf::gl::drawFullscreen(velocity);
}

std::string Advection::status() const {
  const int steps = stepsPerPeriod();
  const FlowSpec f = flow();
  return sf::app::format("%s flow, one period (T = %.6g s) = %d steps of dt = %.6g s (cfl %.3g, max |u| %.4g)", name(f.kind),
                         f.period, steps, f.period / steps, params_.number("cfl"), peak_);
}

void Advection::fillVelocity(double t) {
  const FlowSpec f = flow();
  // A steady flow is filled once; the deformation changes every step.
  if (f == filledFlow_ && (f.kind != Flow::Deformation || t == filledTime_) && filledTime_ >= 0) return;
  fillFlowVelocity(velocityPass_, velocity_, f, t);
  filledFlow_ = f;
  filledTime_ = t;
}

bool Advection::exact(Grid* out) const {
  return exactPossible_ && exactDye(shapes_, startFlow_, n_, time_, out);
}

size_t Advection::textureBytes() const {
  // An empty Field (a pass this scheme does not build) counts 0.
  return 2 * dye_.read().bytes() + velocity_.bytes() + forward_.bytes() + backward_.bytes() + compensated_.bytes();
}

void Advection::paint(const sf::app::Brush& b) {
  hello::paintBrush(paint_, dye_, b, params_, n_);
  exactPossible_ = false;  // the scene's shapes no longer say what the dye is
}

sf::gl::ColormapUse Advection::draw() {
  hello::setDisplayFilter(display_, params_);
  return hello::drawScalar(display_, dye_.read(), params_.f("display_max"), int(params_.number("colormap")))
      .labelled("dye concentration (1: the shape's)");
}

std::vector<sf::cpu::NamedArray> Advection::fields() {
  const auto vel = sf::cpu::splitChannels(velocity_.download(), n_, n_, 2);
  std::vector<sf::cpu::NamedArray> out = {sf::cpu::NamedArray::fromGrid("dye", dye_.read().downloadChannel(0)),
                                          sf::cpu::NamedArray::fromGrid("u", vel[0]),
                                          sf::cpu::NamedArray::fromGrid("v", vel[1])};
  Grid e;
  if (exact(&e)) out.push_back(sf::cpu::NamedArray::fromGrid("exact", e));
  return out;
}

sf::cpu::Diagnostics Advection::diagnose() {
  const Grid dye = dye_.read().downloadChannel(0);
  const auto vel = sf::cpu::splitChannels(velocity_.download(), n_, n_, 2);
  sf::cpu::Diagnostics d = sf::cpu::diagnose(dye, &vel[0], &vel[1], dx());
  d.kinetic_energy = sf::cpu::kineticEnergy(vel[0], vel[1], nullptr, dx());  // of the flow: dye weighs nothing
  Grid e;
  const double l1 = exact(&e) ? double((dye - e).abs().sum()) * dx() * dx() : std::numeric_limits<double>::quiet_NaN();
  d.extra = {{"min", dye.minCoeff()}, {"max", dye.maxCoeff()}, {"l1_error", l1}, {"period_steps", stepsPerPeriod()}};
  return d;
}

sf::app::Chapter chapter() {
  return {"01_advection", "advection: dye carried by a flow, semi-Lagrangian, MacCormack, BFECC",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<Advection>(s); },
          {"shape"}};
}

}  // namespace advection
