#include "wind.h"

#include <memory>

#include "one_pass_smoke.h"

namespace scenes {

namespace {

using one_pass_smoke::GasEffect;
using one_pass_smoke::Host;
using sf::gl::Field;
using sf::gl::FieldSpec;
using sf::gl::PassList;
using sf::gl::Program;

void declareWind(sf::app::Registry& p) {
  p.addFloat("wind_speed", 0.2, -10, 10, "domain/s", "the wind along x at mid-height (it grows with y: a shear)");
  p.addFloat("wind_gust", 0.5, 0, 1, "", "how much it gusts: w x (1 + gust sin(2 pi t / period))");
  p.addFloat("wind_period", 2, 1e-3, 1000, "s", "the gusts' period");
  p.addFloat("wind_drag", 2, 0, 1000, "1/s", "how fast the gas takes the wind's velocity: the relaxation rate");
}

// [listing wind-effect]
class WindEffect final : public GasEffect {
 public:
  explicit WindEffect(Host& host)
      : host_(host),
        wind_(FieldSpec{host.cells(), host.cells(), 1, 2, host.precision(), sf::gl::Filter::Nearest, "wind"}),
        gust_(Program::fullscreen(host.shaders(), "10_scenes/wind_gust.frag")),
        drag_(Program::fullscreen(host.shaders(), "10_scenes/wind_drag.frag")) {}

  void addPasses(int stage, PassList& passes) override {
    if (stage != one_pass_smoke::Forces) return;
    passes.add("wind: gust", [this] { gust(); }, sf::gl::Reads{0});  // writes the field, reads nothing
    passes.add("wind: drag", [this] { drag(); }, sf::gl::Reads{2});  // the velocity and the wind, one texel each
  }
  std::vector<Program*> programs() override { return {&gust_, &drag_}; }
// [/listing]

 private:
  void gust() {
    const sf::app::Registry& p = host_.params();
    gust_.use();
    gust_.set("u_cells", float(host_.cells()));
    gust_.set("u_speed", p.f("wind_speed"));
    gust_.set("u_gust", p.f("wind_gust"));
    gust_.set("u_period", p.f("wind_period"));
    gust_.set("u_time", float(host_.time()));
    sf::gl::drawFullscreen(wind_);
  }
  void drag() {
    drag_.use();
    drag_.texture("u_velocity", 0, host_.velocity().read().texture());
    drag_.texture("u_wind", 1, wind_.texture());
    drag_.set("u_drag", host_.params().f("wind_drag"));
    drag_.set("u_dt", float(host_.dt()));
    sf::gl::drawFullscreen(host_.velocity().write());
    host_.velocity().swap();
  }

  Host& host_;
  Field wind_;
  Program gust_, drag_;
};

}  // namespace

sf::app::EffectSpec windSpec() {
  return {"wind", "a gusting shear wind the gas is dragged toward (a field, a gust pass and a drag pass)", {}, false, declareWind};
}

one_pass_smoke::EffectCatalogue withWind() {
  one_pass_smoke::EffectCatalogue c = one_pass_smoke::chapterEffects();
  c.specs.push_back(windSpec());
  const auto chapter03 = c.make;
  c.make = [chapter03](const std::string& name, Host& host) -> std::unique_ptr<GasEffect> {
    if (name == "wind") return std::make_unique<WindEffect>(host);
    return chapter03(name, host);
  };
  return c;
}

sf::app::Chapter windChapter() {
  sf::app::Chapter c = one_pass_smoke::chapter();
  c.effects = withWind().specs;
  c.create = [](const sf::app::Setup& s) { return std::make_unique<one_pass_smoke::OnePassSmoke>(s, withWind()); };
  return c;
}

}  // namespace scenes
