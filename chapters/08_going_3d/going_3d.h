// Chapter 08 as the framework runs it: one program, the fluid chosen by the scene's top-level
// `fluid`, as chapter 07 does. "smoke" (the default) runs smoke_3d (smoke_3d.h); "liquid" runs
// liquid_3d (liquid_3d.h).
#pragma once

#include "app/simulation.h"

namespace going3d {

enum class Fluid { Smoke, Liquid };

// The fluid the scene named by --scene asks for (its `fluid`: "liquid" is Liquid); Smoke without
// a scene, for any other value (the smoke's reader then fails at its line) or when the file cannot
// be read (run() then reports the file's error itself).
Fluid fluidOf(int argc, char** argv);

// The chapter for that fluid: its parameters, effects, scenes (smoke: defaultScene
// scenes/smoke_64.toml, smallScene scenes/smoke_small.toml on a software renderer; liquid:
// scenes/liquid_96.toml and scenes/liquid_small.toml) and solver.
sf::app::Chapter chapter(Fluid fluid = Fluid::Smoke);

}  // namespace going3d
