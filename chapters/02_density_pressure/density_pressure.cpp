#include "density_pressure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/errors.h"

namespace density_pressure {

using sf::gl::Field;
using sf::gl::Program;

void declareParameters(sf::app::Registry& p) {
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
  p.addChoice("gamma", "1", {"1", "3", "5", "7"}, "exponent of the equation of state: 1 the paper's eq. (4), 3-7 Becker & Teschner");
  p.addBool("pressure_clamp", false, "P = max(P, 0): thin gas does not pull (BT07's clamp)");
  p.addBool("density_clamp", false, "clamp rho to [0.5, 3] rho0 after the continuity pass (GCE11)");
  p.addFloat("nu", 1e-4, 0, 1, "domain^2/s", "kinematic viscosity (GCE11's 0.16-0.55 cells^2/step-unit: nu dt/dx^2 = 0.024-0.083)");
  p.addChoice("timestep", "auto", {"auto", "manual"}, "auto: dt = safety x the smallest of the acoustic, advective and viscous limits");
  p.addFloat("dt", 0.002, 0, 1, "s", "the time step when timestep = manual (a dt beyond a limit runs, and the panel says so)");
  p.addFloat("safety", 0.5, 0.01, 1, "", "dt = auto takes this fraction of the smallest limit");
  p.addInt("jacobi", 0, 0, 200, "iterations", "Jacobi iterations of the Poisson projection after the pressure (0: none built)").rebuilds();
  p.addChoice("show", "density", {"density", "pressure", "u", "v"}, "the field on screen");
  p.addFloat("display_range", 0.05, 1e-4, 10, "",
             "colour range: rho0 (1 +- r) for density, +-k r for pressure, +-c r for u and v");
  p.addFloat("brush_radius", 0.06, 0.005, 0.5, "domain", "radius of the mouse's stirring");
  p.addFloat("stir_gain", 20, 0, 1000, "1/s", "velocity added per domain unit the mouse moves (right button damps)");
}

// ---- the scene ------------------------------------------------------------------------------

GasScene readGasScene(const sf::app::Scene& scene) {
  GasScene g;
  if (scene.empty()) {  // the program run without --scene: the pulse (scenes/pulse.toml)
    g.bumps.push_back(Bump{0.5, 0.5, 0.08, 0.1});
    return g;
  }
  g.bumps = readList<Bump>(scene, "bump", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "amplitude"});
    Bump b;
    b.x = scene.number(t, "x", b.x), b.y = scene.number(t, "y", b.y);
    b.radius = scene.positive(t, "radius", b.radius);
    b.amplitude = scene.number(t, "amplitude", b.amplitude);
    checkInside(scene, t, "bump", b.x, b.y);
    return b;
  });
  g.boxes = readList<DensityBox>(scene, "box", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "width", "height", "amplitude"});
    DensityBox b;
    b.x = scene.number(t, "x", b.x), b.y = scene.number(t, "y", b.y);
    b.width = scene.positive(t, "width", b.width), b.height = scene.positive(t, "height", b.height);
    b.amplitude = scene.number(t, "amplitude", b.amplitude);
    checkInside(scene, t, "box", b.x, b.y);
    return b;
  });
  g.jets = readList<Jet>(scene, "jet", [&](const toml::table& t) {
    scene.checkKeys(t, {"x", "y", "radius", "u", "v"});
    Jet j;
    j.x = scene.number(t, "x", j.x), j.y = scene.number(t, "y", j.y);
    j.radius = scene.positive(t, "radius", j.radius);
    j.u = scene.number(t, "u", j.u), j.v = scene.number(t, "v", j.v);
    checkInside(scene, t, "jet", j.x, j.y);
    return j;
  });
  if (g.jets.size() > 8) scene.fail(*scene.table().get("jet"), "at most 8 [[jet]]s (jet.frag's MAX_JETS)");
  if (const toml::node* node = scene.table().get("taylor_green")) {
    const toml::table* t = node->as_table();
    if (!t) scene.fail(*node, "'taylor_green' must be a table: [taylor_green]");
    scene.checkKeys(*t, {"amplitude", "modes", "balanced"});
    g.taylorGreen.present = true;
    g.taylorGreen.amplitude = scene.number(*t, "amplitude", g.taylorGreen.amplitude);
    const double modes = scene.positive(*t, "modes", g.taylorGreen.modes);
    if (modes != std::floor(modes)) scene.fail(*t->get("modes"), "taylor_green modes must be a whole number");
    g.taylorGreen.modes = int(modes);
    if (const toml::node* b = t->get("balanced")) {
      if (!b->is_boolean()) scene.fail(*b, "taylor_green balanced must be true or false");
      g.taylorGreen.balanced = b->as_boolean()->get();
    }
  }
  return g;
}

GasState initialState(const GasScene& scene, int n, const EquationOfState& eos) {
  GasState s{Grid::Constant(n, n, eos.rho0), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  const double pi = 3.14159265358979323846;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      double rho = eos.rho0;
      for (const Bump& b : scene.bumps) {
        const double w = std::max(0.0, 1.0 - (std::pow(x - b.x, 2) + std::pow(y - b.y, 2)) / (b.radius * b.radius));
        rho += eos.rho0 * b.amplitude * w * w;
      }
      for (const DensityBox& b : scene.boxes)
        if (std::abs(x - b.x) <= b.width / 2 && std::abs(y - b.y) <= b.height / 2) rho += eos.rho0 * b.amplitude;
      const TaylorGreen& tg = scene.taylorGreen;
      if (tg.present) {
        const double a = tg.modes * pi, U = tg.amplitude;
        s.velocity.u(j, i) = float(U * std::sin(a * x) * std::cos(a * y));
        s.velocity.v(j, i) = float(-U * std::cos(a * x) * std::sin(a * y));
        if (tg.balanced) {
          // The pressure of the steady inviscid vortex, P = rho0 U^2/4 (cos 2ax + cos 2ay), and
          // the density the equation of state gives it: (rho/rho0)^gamma = 1 + P/k.
          const double p = eos.rho0 * U * U / 4 * (std::cos(2 * a * x) + std::cos(2 * a * y));
          rho *= std::pow(std::max(1e-6, 1 + p / eos.k), 1.0 / eos.gamma);
        }
      }
      s.density(j, i) = float(rho);
    }
  return s;
}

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
  });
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
  });
  passes.add("project", [this, &velocity, dx] {
    project_.use();
    project_.texture("u_velocity", 0, velocity.read().texture());
    project_.texture("u_phi", 1, phi_.read().texture());
    project_.set("u_dx", dx);
    sf::gl::drawFullscreen(velocity.write());
    velocity.swap();
  });
}

DensityPressure::DensityPressure(const sf::app::Setup& s)
    : params_(s.params),
      n_(s.params.i("resolution")),
      scheme_(VelocityScheme(s.params.i("velocity_scheme"))),
      continuityForm_(Continuity(s.params.i("continuity"))),
      jacobi_(s.params.i("jacobi")),
      scene_(readGasScene(s.scene)) {
  if (params_.choice("timestep") == "manual" && !(params_.number("dt") > 0))
    throw sf::app::UsageError("dt = " + params_.param("dt").text() + ": a manual time step must be > 0 s");

  const sf::gl::Precision precision = sf::gl::parsePrecision(params_.choice("precision"));
  const auto spec = [&](int channels, const char* name) {
    return sf::gl::FieldSpec{n_, n_, 1, channels, precision, sf::gl::Filter::Nearest, name};
  };
  velocity_ = sf::gl::PingPong(spec(2, "velocity"));
  density_ = sf::gl::PingPong(spec(1, "density"));
  pressure_ = Field(spec(1, "pressure"));

  auto build = [&](Program& p, const char* fragment) {
    p = Program::fullscreen(s.shaders, fragment);
    programs_.push_back(&p);
  };
  build(advect_, "02_density_pressure/advect_velocity.frag");
  build(continuity_, "02_density_pressure/continuity.frag");
  build(stateEquation_, "02_density_pressure/equation_of_state.frag");
  build(gradient_, "02_density_pressure/pressure_gradient.frag");
  build(viscosity_, "02_density_pressure/viscosity.frag");
  build(walls_, "02_density_pressure/walls.frag");
  build(stir_, "02_density_pressure/stir.frag");
  build(display_, "lib/display.frag");
  if (continuityForm_ == Continuity::Advective) {
    transported_ = Field(spec(1, "density transported"));
    build(transport_, "01_advection/semi_lagrangian.frag");  // chapter 01's pass, on rho
  }
  if (!scene_.jets.empty()) build(jet_, "02_density_pressure/jet.frag");
  if (scheme_ == VelocityScheme::MacCormack) {
    forward_ = Field(spec(2, "velocity forward"));
    backward_ = Field(spec(2, "velocity backward"));
    build(correct_, "02_density_pressure/velocity_maccormack.frag");
  }
  if (jacobi_ > 0) {
    projection_ = JacobiProjection(s.shaders, n_, precision, jacobi_);
    for (Program* p : projection_.programs()) programs_.push_back(p);
  }

  const GasState start = initialState(scene_, n_, equationOfState());
  setState(start.density, start.velocity);
  stepDt_ = chooseDt();

  const float dx = float(1.0 / n_);
  // [listing pass-list]
  // max|u| and max rho for the advective and acoustic limits, and the step's dt from them.
  passes_.add("dt limits", [this] {
    measureLimits();
    stepDt_ = chooseDt();
  });
  // u.grad(u): chapter 01's semi-Lagrangian step, or its MacCormack, on the velocity.
  auto carry = [this](const Field& what, Field& out, float h) {
    advect_.use();
    advect_.texture("u_field", 0, what.texture());
    advect_.texture("u_velocity", 1, velocity_.read().texture());
    advect_.set("u_h", h);
    sf::gl::drawFullscreen(out);
  };
  const auto h = [this, dx] { return float(stepDt_) / dx; };
  if (scheme_ == VelocityScheme::SemiLagrangian) {
    passes_.add("advect velocity", [=] {
      carry(velocity_.read(), velocity_.write(), h());
      velocity_.swap();
    });
  } else {
    passes_.add("advect velocity: forward", [=] { carry(velocity_.read(), forward_, h()); });
    passes_.add("advect velocity: backward", [=] { carry(forward_, backward_, -h()); });
    passes_.add("advect velocity: correct", [=] {
      correct_.use();
      correct_.texture("u_field", 0, velocity_.read().texture());
      correct_.texture("u_forward", 1, forward_.texture());
      correct_.texture("u_backward", 2, backward_.texture());
      correct_.set("u_h", h());
      correct_.set("u_limiter", int(params_.b("limiter")));
      sf::gl::drawFullscreen(velocity_.write());
      velocity_.swap();
    });
  }
  if (continuityForm_ == Continuity::Advective) {
    passes_.add("continuity: transport", [=] {
      transport_.use();
      transport_.texture("u_field", 0, density_.read().texture());
      transport_.texture("u_velocity", 1, velocity_.read().texture());
      transport_.set("u_h", h());
      sf::gl::drawFullscreen(transported_);
    });
  }
  passes_.add("continuity", [=] {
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
  });
  passes_.add("equation of state", [this] {
    const EquationOfState eos = equationOfState();
    stateEquation_.use();
    stateEquation_.texture("u_density", 0, density_.read().texture());
    stateEquation_.set("u_k", eos.k);
    stateEquation_.set("u_rho0", eos.rho0);
    stateEquation_.set("u_gamma", eos.gamma);
    stateEquation_.set("u_clamp", int(eos.clamp));
    sf::gl::drawFullscreen(pressure_);
  });
  passes_.add("pressure gradient", [=] {
    gradient_.use();
    gradient_.texture("u_velocity", 0, velocity_.read().texture());
    gradient_.texture("u_pressure", 1, pressure_.texture());
    gradient_.texture("u_density", 2, density_.read().texture());
    gradient_.set("u_dt", float(stepDt_));
    gradient_.set("u_dx", dx);
    gradient_.set("u_rho0", params_.f("rho0"));
    sf::gl::drawFullscreen(velocity_.write());
    velocity_.swap();
  });
  passes_.add("viscosity", [=] {
    viscosity_.use();
    viscosity_.texture("u_velocity", 0, velocity_.read().texture());
    viscosity_.set("u_alpha", params_.f("nu") * float(stepDt_) / (dx * dx));  // as viscosityStep() computes it
    sf::gl::drawFullscreen(velocity_.write());
    velocity_.swap();
  });
  if (!scene_.jets.empty()) {
    passes_.add("jet", [this] {
      jet_.use();
      setDisks(jet_, scene_.jets, n_);
      jet_.set("u_rho0", params_.f("rho0"));
      for (sf::gl::PingPong* field : {&velocity_, &density_}) {
        jet_.set("u_density", int(field == &density_));
        jet_.texture("u_field", 0, field->read().texture());
        sf::gl::drawFullscreen(field->write());
        field->swap();
      }
    });
  }
  passes_.add("walls", [this] {
    walls_.use();
    walls_.texture("u_velocity", 0, velocity_.read().texture());
    sf::gl::drawFullscreen(velocity_.write());
    velocity_.swap();
  });
  if (jacobi_ > 0) projection_.addPasses(passes_, velocity_, dx);  // divergence, jacobi, project
  // [/listing]
}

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

TimeStepLimits DensityPressure::limits() const {
  return timeStepLimits(dx(), fastestSoundSpeed(), maxSpeed_, params_.number("nu"));
}

double DensityPressure::chooseDt() const {
  if (params_.choice("timestep") == "manual") return params_.number("dt");
  return params_.number("safety") * limits().smallest();
}

void DensityPressure::step() {
  passes_.run();
  time_ += stepDt_;
}

std::string DensityPressure::status() const {
  const TimeStepLimits l = limits();
  const auto seconds = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, std::isinf(s) ? "inf" : "%.3g s", s);
    return std::string(b);
  };
  char head[160];
  std::snprintf(head, sizeof head, "c = %.4g domain/s at rest (%.3g cells/s), fastest now %.4g; dt limits: ", soundSpeed(),
                soundSpeed() / dx(), fastestSoundSpeed());
  std::string s = head;
  s += "acoustic dx/c " + seconds(l.acoustic) + ", advective dx/max|u| " + seconds(l.advective) + ", viscous dx^2/(4nu) " +
       seconds(l.viscous) + "; " + name(l.binding()) + " binds; ";
  char tail[200];
  const double dt = chooseDt();
  if (params_.choice("timestep") == "auto") {
    std::snprintf(tail, sizeof tail, "dt = auto = %.3g x %s = %.3g s (c dt/dx = %.3g; GCE11's step is 0.17)", params_.number("safety"),
                  name(l.binding()), dt, soundSpeed() * dt / dx());
    return s + tail;
  }
  // A dt <= 0 is refused when the solver is built; set in the panel later, it only stops the gas.
  if (!(dt > 0)) return s + "dt = " + params_.param("dt").text() + " s manual: nothing moves (a manual step must be > 0)";
  std::snprintf(tail, sizeof tail, "dt = %.3g s manual (c dt/dx = %.3g; GCE11's step is 0.17)", dt, soundSpeed() * dt / dx());
  s += tail;
  std::string over;
  for (auto w : {TimeStepLimits::Acoustic, TimeStepLimits::Advective, TimeStepLimits::Viscous})
    if (dt > l.of(w)) {
      char b[80];
      std::snprintf(b, sizeof b, "%s%s limit by %.3gx", over.empty() ? "" : ", ", name(w), dt / l.of(w));
      over += b;
    }
  return s + (over.empty() ? ", within every limit" : "; EXCEEDS the " + over);
}

size_t DensityPressure::textureBytes() const {
  // A ping-pong pair is two fields of one spec; an empty Field (a pass not built) counts 0.
  return 2 * velocity_.read().bytes() + 2 * density_.read().bytes() + pressure_.bytes() + transported_.bytes() +
         forward_.bytes() + backward_.bytes() + projection_.bytes();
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

void DensityPressure::draw() {
  const std::string show = params_.choice("show");
  const float r = params_.f("display_range");
  if (show == "density") {
    const float rho0 = params_.f("rho0");
    sf::gl::drawColormap(display_, density_.read(), 0, rho0 * (1 - r), rho0 * (1 + r), 2);
  } else if (show == "pressure") {
    sf::gl::drawColormap(display_, pressure_, 0, -params_.f("k") * r, params_.f("k") * r, 2);
  } else {
    const float c = float(soundSpeed());
    sf::gl::drawColormap(display_, velocity_.read(), show == "u" ? 0 : 1, -c * r, c * r, 2);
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

sf::cpu::Diagnostics DensityPressure::diagnose() {
  const Grid rho = density_.read().downloadChannel(0), p = pressure_.downloadChannel(0);
  const auto vel = sf::cpu::splitChannels(velocity_.read().download(), n_, n_, 2);
  sf::cpu::Diagnostics d = sf::cpu::diagnose(rho, &vel[0], &vel[1], dx());
  d.kinetic_energy = sf::cpu::kineticEnergy(vel[0], vel[1], &rho, dx());
  d.divergence_l2 = divergenceL2({vel[0], vel[1]}, float(dx()));
  d.nan_count += sf::cpu::nanCount(p);
  const TimeStepLimits l = limits();
  const double rho0 = params_.number("rho0");
  d.extra = {{"sound_speed", soundSpeed()},
             {"sound_speed_max", fastestSoundSpeed()},
             {"dt_acoustic", l.acoustic},
             {"dt_advective", l.advective},
             {"dt_viscous", l.viscous},
             {"dt_binding", double(l.binding())},
             {"dt_over_limit", stepDt_ / l.smallest()},
             {"density_min", rho.minCoeff() / rho0},
             {"density_max", rho.maxCoeff() / rho0},
             {"checkerboard_density", checkerboard(rho)},
             {"checkerboard_pressure", checkerboard(p)}};
  return d;
}

std::string DensityPressure::reloadShaders() { return sf::gl::reloadChanged(programs_); }

sf::app::Chapter chapter() {
  return {"02_density_pressure", "density-based pressure: a weakly compressible gas, its sound speed, and the Poisson alternative",
          declareParameters,
          [](const sf::app::Setup& s) { return std::make_unique<DensityPressure>(s); },
          {"bump", "box", "jet", "taylor_green"}};
}

}  // namespace density_pressure
