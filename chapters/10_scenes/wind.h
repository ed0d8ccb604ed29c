// The wind: an effect written against the effect interface (app/effects.h) for chapter 03's
// smoke, as a chapter writes one, and exercise 10.1's (exercises/10_scenes/README.md). When built
// it makes its field, "wind" (the air's velocity, RG on the velocity grid, freed with the
// effect), and at the Forces stage it adds two passes: "wind: gust" fills the field with a shear
// wind along x that gusts in time, w = wind_speed (0.5 + y) (1 + wind_gust sin(2 pi t /
// wind_period)), and "wind: drag" relaxes the gas's velocity toward it at the rate wind_drag
// (shaders/10_scenes/wind_push.glsl: the exercise). windChapter() is chapter 03's program with
// the wind among its effects, after chapter 03's own.
#pragma once

#include "app/simulation.h"
#include "smoke_effects.h"

namespace scenes {

// The wind's spec: its name, help and parameters (wind_speed, wind_gust, wind_period, wind_drag).
sf::app::EffectSpec windSpec();
// Chapter 03's effects, then the wind.
one_pass_smoke::EffectCatalogue withWind();
// Chapter 03 as the framework runs it, with the wind among its effects (off by default).
sf::app::Chapter windChapter();

}  // namespace scenes
