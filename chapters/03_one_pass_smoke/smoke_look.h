// Chapter 03's look (show = look, the window's default): the picture of the effects that run,
// made by two picture passes (Simulation::picturePasses: timed apart from the step, listed in the
// panel under "Picture", and in the bench's look_ms column).
//
//   look: light    on the smoke grid: how much light reaches each smoke cell, exp(-sigma int s dl)
//                  along the way to the domain's edge towards the light (Beer-Lambert), by a march
//                  of light_steps in the fragment shader (shaders/03_one_pass_smoke/look_light.frag).
//                  Only with the smoke effect.
//   look: picture  at the viewport's size (shaders/03_one_pass_smoke/look.frag): a background
//                  gradient, the smoke covering it lit by that light, and the temperature's light:
//                  with the fire effect a flame, Planck's hue of the temperature T stands for and
//                  the Stefan-Boltzmann power, saturating to white at the core, and the burning
//                  fuel's blue; without fire the same as an optional glow (glow = 0: none).
//
// Why a march per picture and not a transmittance field stepped with the smoke: the light is the
// picture's alone, so it costs nothing in a run that draws no picture, its cost stands beside the
// step's rather than inside it, and it is always that of the smoke as it is now (a field stepped
// along would lag it and be one more thing for the step to carry). It marches over the smoke
// grid's cells, not the picture's pixels, so its cost does not grow with the window.
//
// One colour of smoke for every emitter: the smoke effect is one field, the sum of what every
// emitter gave, so the picture cannot tell whose smoke a cell holds; a colour per emitter would
// need a field per emitter, stepped with the flow (its emit and advect passes in every step).
#pragma once

#include <string>
#include <vector>

#include "app/params.h"
#include "gl/field.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "smoke_effects.h"

namespace one_pass_smoke {

// The look's parameters: the light (light_angle, light_absorption, light_steps, light_ambient),
// the colours (smoke_*, soot_brightness, background_*) and the glow (glow, flame_brightness,
// flame_kelvin, fuel_glow); all read live.
void declareLookParameters(sf::app::Registry& params);

class SmokeLook {
 public:
  // Builds the programs for what `host`'s effects made (smoke, temperature, fuel: Host::scalar);
  // call it once the effects are built. Its light field is made at the first picture.
  explicit SmokeLook(Host& host);

  // There is something to draw: the smoke or the temperature runs.
  bool canDraw() const { return smoke_ || temperature_; }
  // Draws into the bound framebuffer's viewport through passes(); what it shows, for the panel.
  sf::gl::ColormapUse draw();
  sf::gl::PassList& passes() { return passes_; }
  std::vector<sf::gl::Program*> programs();

 private:
  void bindCallersTarget() const;
  void drawLight();
  void drawPicture();

  Host& host_;
  sf::gl::PingPong *smoke_, *temperature_, *fuel_;  // nullptr: that effect does not run
  sf::gl::Program light_, picture_;
  sf::gl::Field light_field_;
  sf::gl::PassList passes_;
  int framebuffer_ = 0;
  int viewport_[4] = {0, 0, 1, 1};
};

}  // namespace one_pass_smoke
