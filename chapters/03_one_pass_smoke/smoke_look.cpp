// Chapter 03's look (smoke_look.h): its parameters, its two picture passes and their uniforms.
#include "smoke_look.h"

#include <algorithm>
#include <cmath>

#include "app/text.h"
#include "gl/gl.h"

namespace one_pass_smoke {

using sf::gl::Program;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The ambient's absolute temperature: the simulated T is heat above it (T = 0 gives no light).
constexpr float kAmbientKelvin = 300;

struct Rgb {
  float r, g, b;
};

// HSV (hue in degrees, saturation and value in [0, 1]) to RGB: the panel's colours as three sliders.
Rgb hsv(double hue, double saturation, double value) {
  const double h = std::fmod(hue, 360.0) / 60.0, c = value * saturation, x = c * (1 - std::abs(std::fmod(h, 2.0) - 1));
  const double m = value - c;
  double r = 0, g = 0, b = 0;
  if (h < 1) r = c, g = x;
  else if (h < 2) r = x, g = c;
  else if (h < 3) g = c, b = x;
  else if (h < 4) g = x, b = c;
  else if (h < 5) r = x, b = c;
  else r = c, b = x;
  return {float(r + m), float(g + m), float(b + m)};
}

void setColour(const Program& p, const char* name, Rgb c) { p.set(name, c.r, c.g, c.b); }

}  // namespace

void declareLookParameters(sf::app::Registry& p) {
  p.addFloat("light_angle", 60, 0, 360, "degrees", "the look: where the light comes from, anticlockwise from +x (90: straight above)");
  p.addFloat("light_absorption", 40, 0, 1e4, "1/domain",
             "the look: sigma of Beer-Lambert, the light reaching smoke is exp(-sigma int s dl) along the way to the light");
  p.addInt("light_steps", 24, 1, 256, "steps", "the look: the march from each smoke cell to the domain's edge towards the light");
  p.addFloat("light_ambient", 0.25, 0, 1, "1", "the look: the share of the light that reaches smoke in full shadow (the sky's)");
  p.addFloat("smoke_opacity", 4, 0, 1e4, "1", "the look: the smoke covers the background by 1 - exp(-smoke_opacity s)");
  p.addFloat("smoke_hue", 35, 0, 360, "degrees",
             "the look: the smoke's hue; one for every emitter, since the smoke field is the sum of what they all gave");
  p.addFloat("smoke_saturation", 0.1, 0, 1, "1", "the look: the smoke's saturation (0: grey)");
  p.addFloat("smoke_brightness", 0.95, 0, 1, "1", "the look: the smoke's colour in full light, without fire");
  p.addFloat("soot_brightness", 0.2, 0, 1, "1", "the look, with fire: the soot's colour in full light (the smoke above a flame)");
  p.addFloat("background_hue", 215, 0, 360, "degrees", "the look: the hue of the background's gradient");
  p.addFloat("background_brightness", 0.35, 0, 1, "1", "the look: the background's brightness at the bottom (the top is darker)");
  p.addFloat("glow", 0, 0, 1000, "1",
             "the look, without fire: the temperature's light over the smoke, as the flame's (0: none; with fire, flame_brightness)");
  p.addFloat("flame_brightness", 8, 0, 1000, "1",
             "the look, with fire: the light of gas at temperature_display before it is exposed (above a few: white)");
  p.addFloat("flame_kelvin", 2500, 500, 10000, "K",
             "the look: the absolute temperature temperature_display stands for, the flame's white (T = 0 is 300 K)");
  p.addFloat("fuel_glow", 1, 0, 1000, "1", "the look, with fire: the blue of fuel burning above ignition, fuel x this");
}

SmokeLook::SmokeLook(Host& host)
    : host_(host), smoke_(host.scalar("smoke")), temperature_(host.scalar("temperature")), fuel_(host.scalar("fuel")) {
  if (!canDraw()) return;
  if (smoke_) {
    light_ = Program::fullscreen(host.shaders(), "03_one_pass_smoke/look_light.frag");
    // Each step reads the smoke bilinearly: four texels.
    passes_.add("look: light", [this] { drawLight(); }, sf::gl::Reads{[this] { return 4 * host_.params().i("light_steps"); }});
  }
  picture_ = Program::fullscreen(host.shaders(), "03_one_pass_smoke/look.frag");
  // A pixel reads each field there is bilinearly, four texels each: the smoke and its light, the
  // temperature, the fuel.
  const int fields = (smoke_ ? 2 : 0) + (temperature_ ? 1 : 0) + (fuel_ ? 1 : 0);
  passes_.add("look: picture", [this] { drawPicture(); }, sf::gl::Reads{4 * fields});
}

std::vector<Program*> SmokeLook::programs() {
  std::vector<Program*> all;
  if (smoke_) all.push_back(&light_);
  if (canDraw()) all.push_back(&picture_);
  return all;
}

sf::gl::ColormapUse SmokeLook::draw() {
  glGetIntegerv(GL_VIEWPORT, viewport_);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer_);
  if (smoke_ && !light_field_.texture()) {
    const int m = host_.scalarCells();
    light_field_ = sf::gl::Field({m, m, 1, 1, sf::gl::Precision::F16, sf::gl::Filter::Nearest, "look light"});
  }
  passes_.run();
  passes_.collect(false);
  const bool fire = fuel_ != nullptr;
  return sf::gl::noColormap(sf::app::format("show = look: %s%s, no colour scale", smoke_ ? "the smoke lit from light_angle" : "the heat",
                                            fire ? ", the flame's light by Planck's law (lib/colormap.glsl)" : ""));
}

void SmokeLook::bindCallersTarget() const {
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer_));
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
}

// [listing look-light-host]
void SmokeLook::drawLight() {
  const sf::app::Registry& p = host_.params();
  const double angle = p.number("light_angle") * kPi / 180;
  light_.use();
  light_.texture("u_smoke", 0, smoke_->read().texture());
  light_.set("u_toLight", float(std::cos(angle)), float(std::sin(angle)));
  light_.set("u_absorption", p.f("light_absorption"));
  light_.set("u_steps", p.i("light_steps"));
  sf::gl::drawFullscreen(light_field_);
}
// [/listing]

void SmokeLook::drawPicture() {
  const sf::app::Registry& p = host_.params();
  const bool fire = fuel_ != nullptr;
  bindCallersTarget();
  picture_.use();
  int unit = 0;
  auto bind = [&](const char* name, const sf::gl::Field* field, const char* present) {
    if (field) picture_.texture(name, unit++, field->texture());
    picture_.set(present, int(field != nullptr));
  };
  bind("u_smoke", smoke_ ? &smoke_->read() : nullptr, "u_hasSmoke");
  if (smoke_) picture_.texture("u_light", unit++, light_field_.texture());
  bind("u_temperature", temperature_ ? &temperature_->read() : nullptr, "u_hasTemperature");
  bind("u_fuel", fuel_ ? &fuel_->read() : nullptr, "u_hasFuel");
  const double hue = p.number("background_hue"), bottom = p.number("background_brightness");
  setColour(picture_, "u_bottom", hsv(hue, 0.35, bottom));
  setColour(picture_, "u_top", hsv(hue, 0.55, 0.3 * bottom));
  setColour(picture_, "u_albedo",
            hsv(p.number("smoke_hue"), p.number("smoke_saturation"), p.number(fire ? "soot_brightness" : "smoke_brightness")));
  picture_.set("u_ambient", p.f("light_ambient"));
  picture_.set("u_opacity", p.f("smoke_opacity"));
  picture_.set("u_emission", temperature_ ? p.f(fire ? "flame_brightness" : "glow") : 0.0f);
  picture_.set("u_coreTemperature", p.f("temperature_display"));
  picture_.set("u_ambientKelvin", kAmbientKelvin);
  picture_.set("u_coreKelvin", p.f("flame_kelvin"));
  picture_.set("u_darkening", fire ? p.f("soot_darkening") : 0.0f);
  picture_.set("u_fuelGlow", fire ? p.f("fuel_glow") : 0.0f);
  picture_.set("u_ignition", fire ? p.f("ignition") : 0.0f);
  sf::gl::drawFullscreenBound();
}

}  // namespace one_pass_smoke
