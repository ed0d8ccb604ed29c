// Chapter 03's effects (smoke_effects.h): what each makes, the passes it adds and where.
//
//   effect       fields (FieldSpec::name)                 passes (stage)
//   smoke        "smoke" (ping-pong, smoke grid)          smoke: emit (Sources, only with an emitter
//                                                         of smoke), smoke: advect (Transport)
//   temperature  "temperature" (ping-pong, smoke grid)    temperature: emit + cool (Sources),
//                                                         temperature: advect (Transport)
//   buoyancy     none                                     buoyancy (Forces)
//   vorticity    "curl" (velocity grid)                   vorticity: curl, vorticity: confinement (Forces)
//   fire         "fuel" (ping-pong, smoke grid)           fuel: emit (Sources, with an emitter of fuel),
//                                                         fire: burn (Reactions), fuel: advect (Transport)
//   emitters     none                                     emitters: velocity (Inflow, only with an
//                                                         emitter whose u or v is not zero)
// With scalar_scheme = maccormack a scalar's advect becomes "<name>: forward", "<name>: backward",
// "<name>: correct" with the fields "<name> forward", "<name> backward"; with bfecc also
// "<name>: compensate" and "<name>: advect compensated", and the field "<name> compensated".
//
// Stats columns (diagnose), each from the fields read back now:
//   smoke_mass       sum s dx_s^2 over the smoke grid (smoke)
//   temperature_max  the largest temperature above ambient (temperature)
//   curl_max         max |w| of the velocity now, 1/s (vorticity; w as the curl pass makes it)
//   fuel_mass        sum fuel dx_s^2 (fire)
//   burned           the fuel mass the next fire: burn pass burns at this state and dt (fire)
// Pictures (draw, the solver's `show`): smoke (grey), temperature (black body), curl
// (diverging), fuel (viridis), fire (fire.frag); the look is the solver's (smoke_look.h). The brush (paint) adds to, or with the right
// button erases, smoke, temperature and fuel, each with chapter 00's brush.
#include "smoke_effects.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/errors.h"
#include "app/picture.h"
#include "app/simulation.h"
#include "gas_scene.h"  // chapter 02: setDisks
#include "gl/pass.h"
#include "hello_grid.h"  // chapter 00's brush
#include "smoke_effects_cpu.h"

namespace one_pass_smoke {

using sf::app::Registry;
using sf::gl::Field;
using sf::gl::PassList;
using sf::gl::PingPong;
using sf::gl::Program;

namespace {

// show = curl with curl_display = 0: the colormap's ends are +- this percentile of |curl|.
constexpr double kCurlPercentile = 0.98;

// ---- a passive scalar on the smoke grid: what smoke, temperature and fuel share -----------

// Its field, its sources pass, its transport passes, its brush and its picture. `rate` is the
// emitters' amount of it; `cooling` the parameter of its decay rate ("" for none).
class Scalar {
 public:
  Scalar(Host& host, const std::string& name, double Emitter::*rate, std::string cooling, std::string displayMax,
         int colormap)
      : host_(host), name_(name), rate_(rate), cooling_(std::move(cooling)), displayMax_(std::move(displayMax)),
        colormap_(colormap), scheme_(parseScalarScheme(host.params().choice("scalar_scheme"))) {
    const int m = host.scalarCells();
    const sf::gl::FieldSpec spec{m, m, 1, 1, host.precision(), sf::gl::Filter::Nearest, name};
    field_ = PingPong(spec);
    field_.read().fill(0);
    host.addScalar(name, field_);
    auto named = [&spec](const std::string& what) {
      sf::gl::FieldSpec s = spec;
      s.name = what;
      return s;
    };
    const auto& lib = host.shaders();
    auto build = [&](Program& p, const char* fragment) {
      p = Program::fullscreen(lib, fragment);
      programs_.push_back(&p);
    };
    for (const Emitter& e : host.emitters()) emits_ = emits_ || e.*rate_ > 0;
    if (emits_ || !cooling_.empty()) build(emit_, "03_one_pass_smoke/emit.frag");
    build(advect_, "03_one_pass_smoke/advect_scalar.frag");
    if (scheme_ != ScalarScheme::SemiLagrangian) {
      forward_ = Field(named(name + " forward"));
      backward_ = Field(named(name + " backward"));
    }
    if (scheme_ == ScalarScheme::MacCormack) build(correct_, "03_one_pass_smoke/correct_scalar.frag");
    if (scheme_ == ScalarScheme::Bfecc) {
      compensated_ = Field(named(name + " compensated"));
      build(compensate_, "01_advection/bfecc_compensate.frag");
      build(bfecc_, "03_one_pass_smoke/bfecc_scalar.frag");
    }
    build(paint_, "00_hello_grid/paint.frag");
    build(display_, "lib/display.frag");
  }

  Scalar(const Scalar&) = delete;  // programs_ points into it
  Scalar& operator=(const Scalar&) = delete;

  PingPong& field() { return field_; }

  void addSources(PassList& passes) {
    if (!emits_ && cooling_.empty()) return;
    passes.add(name_ + (cooling_.empty() ? ": emit" : emits_ ? ": emit + cool" : ": cool"), [this] {
      const float m = float(host_.scalarCells()), dt = float(host_.dt());
      const float decay = cooling_.empty() ? 0.0f : host_.params().f(cooling_);
      emit_.use();
      emit_.texture("u_field", 0, field_.read().texture());
      int count = 0;
      for (const Emitter& e : host_.emitters()) {
        const std::string slot = "u_emitters[" + std::to_string(count++) + "]";
        emit_.set(slot.c_str(), float(e.x) * m, float(e.y) * m, float(e.radius) * m, float(e.*rate_));
      }
      emit_.set("u_count", emits_ ? count : 0);
      emit_.set("u_dt", dt);
      emit_.set("u_keep", float(std::exp(-double(decay) * double(dt))));
      sf::gl::drawFullscreen(field_.write());
      field_.swap();
    }, sf::gl::Reads{1});  // the scalar at the cell
  }

  // Chapter 01's schemes, each step on the smoke grid with the velocity the flow left.
  void addTransport(PassList& passes) {
    const auto h = [this] { return float(host_.dt() * host_.scalarCells()); };
    // Reads a cell: a semi-Lagrangian step 12, the velocity at the departure point's start and
    // at the midpoint (the smoke cell is no cell centre of the velocity grid) and the scalar,
    // four each; MacCormack's correction the three fields at the cell, and with the limiter (a
    // live switch) the backtrace's eight and the range's four; BFECC's limiter the range's four.
    const auto limited = [this](int without, int with) {
      return sf::gl::Reads{[this, without, with] { return host_.params().b("scalar_limiter") ? with : without; }};
    };
    auto semiLagrangian = [this](Field& in, Field& out, float step) {
      advect_.use();
      bindVelocity(advect_, in, 1);
      advect_.set("u_h", step);
      sf::gl::drawFullscreen(out);
    };
    if (scheme_ == ScalarScheme::SemiLagrangian) {
      passes.add(name_ + ": advect", [=] {
        semiLagrangian(field_.read(), field_.write(), h());
        field_.swap();
      }, sf::gl::Reads{12});
      return;
    }
    passes.add(name_ + ": forward", [=] { semiLagrangian(field_.read(), forward_, h()); }, sf::gl::Reads{12});
    passes.add(name_ + ": backward", [=] { semiLagrangian(forward_, backward_, -h()); }, sf::gl::Reads{12});
    if (scheme_ == ScalarScheme::MacCormack) {
      passes.add(name_ + ": correct", [=] {
        correct_.use();
        bindVelocity(correct_, field_.read(), 3);
        correct_.texture("u_forward", 1, forward_.texture());
        correct_.texture("u_backward", 2, backward_.texture());
        correct_.set("u_h", h());
        correct_.set("u_limiter", int(host_.params().b("scalar_limiter")));
        sf::gl::drawFullscreen(field_.write());
        field_.swap();
      }, limited(3, 15));
      return;
    }
    passes.add(name_ + ": compensate", [this] {
      compensate_.use();
      compensate_.texture("u_field", 0, field_.read().texture());
      compensate_.texture("u_backward", 1, backward_.texture());
      sf::gl::drawFullscreen(compensated_);
    }, sf::gl::Reads{2});  // the scalar and its round trip at the cell
    passes.add(name_ + ": advect compensated", [=] {
      bfecc_.use();
      bindVelocity(bfecc_, field_.read(), 2);
      bfecc_.texture("u_compensated", 1, compensated_.texture());
      bfecc_.set("u_h", h());
      bfecc_.set("u_limiter", int(host_.params().b("scalar_limiter")));
      sf::gl::drawFullscreen(field_.write());
      field_.swap();
    }, limited(12, 16));
  }

  void paint(const sf::app::Brush& brush) { hello::paintBrush(paint_, field_, brush, host_.params(), host_.scalarCells()); }

  Grid grid() const { return field_.read().downloadChannel(0); }
  double mass() const {
    const double dx = 1.0 / host_.scalarCells();
    return grid().cast<double>().sum() * dx * dx;
  }
  void fields(std::vector<sf::cpu::NamedArray>& out) const { out.push_back(sf::cpu::NamedArray::fromGrid(name_, grid())); }

  std::optional<sf::gl::ColormapUse> draw(const std::string& show) {
    if (show != name_) return std::nullopt;
    const std::string label = name_ == "smoke" ? "smoke density s (no unit)" : name_ == "temperature" ? "temperature T above the ambient (no unit)"
                                                                                                    : name_ + " (no unit)";
    return sf::gl::drawColormap(display_, field_.read(), 0, 0.0f, host_.params().f(displayMax_), colormap_).labelled(label);
  }

  const std::vector<Program*>& programs() const { return programs_; }

 private:
  // `u_field` (unit 0) and the velocity (unit `unit`) with the two grids' ratio.
  void bindVelocity(const Program& p, const Field& field, int unit) {
    p.texture("u_field", 0, field.texture());
    p.texture("u_velocity", unit, host_.velocity().read().texture());
    p.set("u_to_velocity", float(host_.cells()) / float(host_.scalarCells()));
  }

  Host& host_;
  std::string name_;
  double Emitter::*rate_;
  std::string cooling_, displayMax_;
  int colormap_;
  ScalarScheme scheme_;
  bool emits_ = false;
  PingPong field_;
  Field forward_, backward_, compensated_;  // only for the schemes that use them
  Program emit_, advect_, correct_, compensate_, bfecc_, paint_, display_;
  std::vector<Program*> programs_;  // the ones built
};

// ---- the five effects -------------------------------------------------------------------------

class SmokeEffect final : public GasEffect {
 public:
  explicit SmokeEffect(Host& host) : smoke_(host, "smoke", &Emitter::smoke, "", "smoke_display", 1) {}
  void addPasses(int stage, PassList& passes) override {
    if (stage == Sources) smoke_.addSources(passes);
    if (stage == Transport) smoke_.addTransport(passes);
  }
  bool paint(const sf::app::Brush& b) override {
    smoke_.paint(b);
    return false;  // the other scalars and the stir go on
  }
  std::vector<Program*> programs() override { return smoke_.programs(); }
  void fields(std::vector<sf::cpu::NamedArray>& out) override { smoke_.fields(out); }
  void diagnose(sf::cpu::Diagnostics& d) override { d.extra.emplace_back("smoke_mass", smoke_.mass()); }
  std::optional<sf::gl::ColormapUse> draw(const std::string& show) override { return smoke_.draw(show); }

 private:
  Scalar smoke_;
};

class TemperatureEffect final : public GasEffect {
 public:
  explicit TemperatureEffect(Host& host)
      : heat_(host, "temperature", &Emitter::temperature, "cooling", "temperature_display", 3) {}
  void addPasses(int stage, PassList& passes) override {
    if (stage == Sources) heat_.addSources(passes);
    if (stage == Transport) heat_.addTransport(passes);
  }
  bool paint(const sf::app::Brush& b) override {
    heat_.paint(b);
    return false;  // the other scalars and the stir go on
  }
  std::vector<Program*> programs() override { return heat_.programs(); }
  void fields(std::vector<sf::cpu::NamedArray>& out) override { heat_.fields(out); }
  void diagnose(sf::cpu::Diagnostics& d) override { d.extra.emplace_back("temperature_max", double(heat_.grid().maxCoeff())); }
  std::optional<sf::gl::ColormapUse> draw(const std::string& show) override { return heat_.draw(show); }

 private:
  Scalar heat_;
};

// The scalar `name` another effect made; the list of effects puts it first (smoke_effects.h).
PingPong& needed(Host& host, const std::string& name, const std::string& by) {
  PingPong* field = host.scalar(name);
  if (!field) throw std::logic_error(by + " needs the field '" + name + "', which no effect built before it");
  return *field;
}

class BuoyancyEffect final : public GasEffect {
 public:
  explicit BuoyancyEffect(Host& host)
      : host_(host), smoke_(needed(host, "smoke", "buoyancy")), heat_(needed(host, "temperature", "buoyancy")),
        pass_(Program::fullscreen(host.shaders(), "03_one_pass_smoke/buoyancy.frag")) {}
  void addPasses(int stage, PassList& passes) override {
    if (stage != Forces) return;
    passes.add("buoyancy", [this] {
      const Registry& p = host_.params();
      pass_.use();
      pass_.texture("u_velocity", 0, host_.velocity().read().texture());
      pass_.texture("u_smoke", 1, smoke_.read().texture());
      pass_.texture("u_temperature", 2, heat_.read().texture());
      pass_.set("u_to_scalar", float(host_.scalarCells()) / float(host_.cells()));
      pass_.set("u_dt", float(host_.dt()));
      pass_.set("u_alpha", p.f("buoyancy_alpha"));
      pass_.set("u_beta", p.f("buoyancy_beta"));
      sf::gl::drawFullscreen(host_.velocity().write());
      host_.velocity().swap();
    }, sf::gl::Reads{9});  // the velocity; smoke and heat, bilinear on the smoke grid
  }
  std::vector<Program*> programs() override { return {&pass_}; }

 private:
  Host& host_;
  PingPong &smoke_, &heat_;
  Program pass_;
};

// The velocity as the CPU twins take it, read back.
Velocity velocityOf(Host& host) {
  const Field& f = host.velocity().read();
  const auto c = sf::cpu::splitChannels(f.download(), f.width(), f.height(), f.channels());
  return {c[0], c[1]};
}

class VorticityEffect final : public GasEffect {
 public:
  explicit VorticityEffect(Host& host)
      : host_(host),
        curl_(sf::gl::FieldSpec{host.cells(), host.cells(), 1, 1, host.precision(), sf::gl::Filter::Nearest, "curl"}),
        curlPass_(Program::fullscreen(host.shaders(), "03_one_pass_smoke/curl.frag")),
        force_(Program::fullscreen(host.shaders(), "03_one_pass_smoke/confinement.frag")),
        display_(Program::fullscreen(host.shaders(), "lib/display.frag")) {
    curl_.fill(0);
  }
  void addPasses(int stage, PassList& passes) override {
    if (stage != Forces) return;
    passes.add("vorticity: curl", [this] {
      curlPass_.use();
      curlPass_.texture("u_velocity", 0, host_.velocity().read().texture());
      curlPass_.set("u_cells", float(host_.cells()));
      sf::gl::drawFullscreen(curl_);
    }, sf::gl::Reads{4});  // the four neighbours' velocities
    passes.add("vorticity: confinement", [this] {
      force_.use();
      force_.texture("u_velocity", 0, host_.velocity().read().texture());
      force_.texture("u_curl", 1, curl_.texture());
      force_.set("u_epsilon", host_.params().f("confinement"));
      force_.set("u_dx", float(1.0 / host_.cells()));
      force_.set("u_dt", float(host_.dt()));
      sf::gl::drawFullscreen(host_.velocity().write());
      host_.velocity().swap();
    }, sf::gl::Reads{6});  // the velocity, the curl and its four neighbours
  }
  std::vector<Program*> programs() override { return {&curlPass_, &force_, &display_}; }
  void fields(std::vector<sf::cpu::NamedArray>& out) override {
    out.push_back(sf::cpu::NamedArray::fromGrid("curl", curl_.downloadChannel(0)));
  }
  void diagnose(sf::cpu::Diagnostics& d) override {
    d.extra.emplace_back("curl_max", double(curl(velocityOf(host_), float(host_.cells())).abs().maxCoeff()));
  }
  std::optional<sf::gl::ColormapUse> draw(const std::string& show) override {
    if (show != "curl") return std::nullopt;
    // curl_display = 0: the range is taken from the field (a read-back of the curl just drawn),
    // so that a calm flow is not washed out by a range chosen for a violent one.
    const float range = host_.params().f("curl_display");
    if (range > 0) return sf::gl::drawColormap(display_, curl_, 0, -range, range, 2).labelled("curl (1/s)");
    const Grid curl = curl_.downloadChannel(0);
    const sf::app::ValueRange r = sf::app::percentileRange(curl.data(), size_t(curl.size()), kCurlPercentile, true);
    return sf::gl::drawColormap(display_, curl_, 0, r.min, r.max, 2)
        .labelled("curl (1/s)")
        .rangeFrom(sf::app::percentileName(kCurlPercentile) + " of |curl|");
  }

 private:
  Host& host_;
  Field curl_;
  Program curlPass_, force_, display_;
};

class FireEffect final : public GasEffect {
 public:
  explicit FireEffect(Host& host)
      : host_(host), smoke_(needed(host, "smoke", "fire")), heat_(needed(host, "temperature", "fire")),
        fuel_(host, "fuel", &Emitter::fuel, "", "fuel_display", 0),
        burn_(Program::fullscreen(host.shaders(), "03_one_pass_smoke/combustion.frag")),
        picture_(Program::fullscreen(host.shaders(), "03_one_pass_smoke/fire.frag")) {}
  void addPasses(int stage, PassList& passes) override {
    if (stage == Sources) fuel_.addSources(passes);
    if (stage == Reactions) passes.add("fire: burn", [this] { burn(); }, sf::gl::Reads{9});  // three draws: fuel, heat and the target
    if (stage == Transport) fuel_.addTransport(passes);
  }
  bool paint(const sf::app::Brush& b) override {
    fuel_.paint(b);
    return false;  // the other scalars and the stir go on
  }
  std::vector<Program*> programs() override {
    std::vector<Program*> all = fuel_.programs();
    all.push_back(&burn_);
    all.push_back(&picture_);
    return all;
  }
  void fields(std::vector<sf::cpu::NamedArray>& out) override { fuel_.fields(out); }
  void diagnose(sf::cpu::Diagnostics& d) override {
    const double dx = 1.0 / host_.scalarCells();
    const Grid fuel = fuel_.grid(), heat = heat_.read().downloadChannel(0);
    double burnt = 0;
    for (Eigen::Index k = 0; k < fuel.size(); ++k) burnt += burned(fuel.data()[k], heat.data()[k], fraction(), ignition());
    d.extra.emplace_back("fuel_mass", fuel_.mass());
    d.extra.emplace_back("burned", burnt * dx * dx);
  }
  std::optional<sf::gl::ColormapUse> draw(const std::string& show) override {
    if (show == "fire") {
      const Registry& p = host_.params();
      picture_.use();
      picture_.texture("u_temperature", 0, heat_.read().texture());
      picture_.texture("u_smoke", 1, smoke_.read().texture());
      picture_.set("u_max", p.f("temperature_display"));
      picture_.set("u_darkening", p.f("soot_darkening"));
      sf::gl::drawFullscreenBound();
      // The flame is the temperature through the black-body map (3); soot in front greys it.
      sf::gl::ColormapUse used{true, 0.0f, p.f("temperature_display"), 3};
      return used.labelled("fire: temperature T through its soot (no unit)");
    }
    return fuel_.draw(show);
  }

 private:
  float fraction() const { return float(1.0 - std::exp(-host_.params().number("burn_rate") * host_.dt())); }
  float ignition() const { return host_.params().f("ignition"); }

  // Three draws, each reading the fields as they were: all three are swapped at the end.
  void burn() {
    const Registry& p = host_.params();
    PingPong& fuel = fuel_.field();
    burn_.use();
    burn_.texture("u_fuel", 0, fuel.read().texture());
    burn_.texture("u_temperature", 1, heat_.read().texture());
    burn_.set("u_fraction", fraction());
    burn_.set("u_ignition", ignition());
    const std::pair<PingPong*, float> targets[] = {
        {&fuel, -1.0f}, {&heat_, p.f("heat_per_fuel")}, {&smoke_, p.f("soot_per_fuel")}};
    for (const auto& [target, gain] : targets) {
      burn_.texture("u_target", 2, target->read().texture());
      burn_.set("u_gain", gain);
      sf::gl::drawFullscreen(target->write());
    }
    for (const auto& target : targets) target.first->swap();
  }

  Host& host_;
  PingPong &smoke_, &heat_;
  Scalar fuel_;
  Program burn_, picture_;
};

// The scene's emitters that push: the velocity held at (u, v) in each one's disk
// (emit_velocity.frag; its CPU twin is density_pressure's jet rule on the velocity alone).
class EmittersEffect final : public GasEffect {
 public:
  explicit EmittersEffect(Host& host) : host_(host) {
    for (const Emitter& e : host.emitters()) pushes_ = pushes_ || e.u != 0 || e.v != 0;
    if (pushes_) push_ = Program::fullscreen(host.shaders(), "03_one_pass_smoke/emit_velocity.frag");
  }
  void addPasses(int stage, PassList& passes) override {
    if (stage != Inflow || !pushes_) return;
    passes.add("emitters: velocity", [this] {
      PingPong& field = host_.velocity();
      push_.use();
      density_pressure::setDisks(push_, host_.emitters(), host_.cells());
      push_.texture("u_field", 0, field.read().texture());
      sf::gl::drawFullscreen(field.write());
      field.swap();
    }, sf::gl::Reads{1});  // u held in the disks
  }
  std::vector<Program*> programs() override {
    if (!pushes_) return {};
    return {&push_};
  }

 private:
  Host& host_;
  bool pushes_ = false;  // an emitter has a velocity: otherwise nothing is built
  Program push_;
};

// ---- the effects' parameters ---------------------------------------------------------------
// Read live every step unless marked .rebuilds(). The solver declares the ones every effect
// shares: scalar_scheme (semi-lagrangian|maccormack|bfecc, rebuilds), scalar_limiter,
// brush_radius, brush_amount and show.

void declareSmoke(Registry& p) {
  p.addFloat("smoke_display", 1, 1e-3, 1e3, "1", "smoke shown white at this density (show = smoke)");
}

void declareTemperature(Registry& p) {
  p.addFloat("cooling", 0.5, 0, 100, "1/s", "heat decays as T <- T exp(-cooling dt) (Newton's law against the ambient)");
  p.addFloat("temperature_display", 1, 1e-3, 1e3, "1", "temperature at the top of the heat map (show = temperature, fire)");
}

void declareBuoyancy(Registry& p) {
  p.addFloat("buoyancy_beta", 1, 0, 1000, "domain/s^2", "lift per unit temperature: v += dt (beta T - alpha s)");
  p.addFloat("buoyancy_alpha", 0.1, 0, 1000, "domain/s^2", "weight per unit smoke density: v += dt (beta T - alpha s)");
}

void declareVorticity(Registry& p) {
  p.addFloat("confinement", 0.5, 0, 100, "1", "epsilon of f = epsilon dx (N x w): how hard the swirls are pushed back");
  p.addFloat("curl_display", 0, 0, 1e4, "1/s",
             "|curl| at the ends of the diverging map (show = curl); 0: auto, the 98th percentile of |curl| over the grid");
}

void declareFire(Registry& p) {
  p.addFloat("burn_rate", 4, 0, 1000, "1/s", "fuel above the ignition temperature burns as fuel exp(-burn_rate t)");
  p.addFloat("ignition", 0.2, 0, 1000, "1", "temperature (above ambient) below which fuel does not burn");
  p.addFloat("heat_per_fuel", 0.5, 0, 1000, "1", "temperature a unit of burned fuel adds");
  p.addFloat("soot_per_fuel", 0.2, 0, 1000, "1", "smoke density a unit of burned fuel adds");
  p.addFloat("fuel_display", 1, 1e-3, 1e3, "1", "fuel shown at the top of the map (show = fuel)");
  p.addFloat("soot_darkening", 2, 0, 100, "1", "fire picture: the flame's light is dimmed by exp(-soot_darkening s)");
}

}  // namespace

std::vector<sf::app::EffectSpec> effectSpecs() {
  return {
      {"smoke", "soot density on the smoke grid: emitted, advected (1 pass a step, 3-4 with maccormack/bfecc)", {}, true,
       declareSmoke},
      {"temperature", "heat above ambient on the smoke grid: emitted and cooled (1 pass), advected (1, or 3-4)", {}, true,
       declareTemperature},
      {"buoyancy", "hot gas rises, soot weighs it down (1 force pass on the velocity grid)", {"smoke", "temperature"}, true,
       declareBuoyancy},
      {"vorticity", "vorticity confinement puts back the swirls the grid smears (a curl pass and a force pass)", {}, true,
       declareVorticity},
      {"fire", "fuel burning into heat and soot (a fuel field, its emission and transport, a combustion pass)",
       {"smoke", "temperature"}, false, declareFire},
      {"emitters", "the [[emitter]]s' push: the gas held at their (u, v) in each disk (1 pass, built only when one has a "
       "velocity; the smoke, heat and fuel they give are those effects' own)", {}, true, nullptr},
  };
}

std::unique_ptr<GasEffect> makeEffect(const std::string& name, Host& host) {
  if (name == "smoke") return std::make_unique<SmokeEffect>(host);
  if (name == "temperature") return std::make_unique<TemperatureEffect>(host);
  if (name == "buoyancy") return std::make_unique<BuoyancyEffect>(host);
  if (name == "vorticity") return std::make_unique<VorticityEffect>(host);
  if (name == "fire") return std::make_unique<FireEffect>(host);
  if (name == "emitters") return std::make_unique<EmittersEffect>(host);
  throw std::logic_error("makeEffect: chapter 03 has no effect '" + name + "'");
}

EffectCatalogue chapterEffects() { return {effectSpecs(), makeEffect}; }

}  // namespace one_pass_smoke
