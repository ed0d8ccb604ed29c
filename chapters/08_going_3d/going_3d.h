// Chapter 08 as the framework runs it: one program, the fluid chosen by the scene's top-level
// `fluid`, as chapter 07 does. "smoke" (the default) runs smoke_3d (smoke_3d.h); "liquid"
// (liquid_3d) joins in a later session, and until then a scene that asks for it fails at its line.
#pragma once

#include "app/simulation.h"

namespace going3d {

enum class Fluid { Smoke };

// The fluid the scene named by --scene (or, without one, the chapter's default scene) asks for;
// Smoke when the file cannot be read (run() then reports the file's error itself).
Fluid fluidOf(int argc, char** argv);

// The chapter for that fluid: its parameters, effects, scenes (defaultScene scenes/smoke_64.toml,
// smallScene scenes/smoke_small.toml on a software renderer) and solver.
sf::app::Chapter chapter(Fluid fluid = Fluid::Smoke);

}  // namespace going3d
