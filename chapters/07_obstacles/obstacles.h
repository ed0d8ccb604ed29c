// Chapter 07: obstacles as signed distance functions (the paper's §3.6; book/07-obstacles.md) in
// chapter 03's smoke and chapter 05's liquid. An obstacle is an effect of each solver,
// "obstacles": a scene with [[obstacle]]s (obstacles_cpu.h) and the effect on builds an
// ObstacleField (obstacle_field.h) and adds its passes at the fluid's stages (obstacles.cpp says
// which); without obstacles nothing is built or allocated.
//
// One program, two fluids: the scene's top-level `fluid = "smoke"` (the default) runs chapter
// 03's one-pass solver with its effects and parameters, `"liquid"` chapter 05's PIC/FLIP solver
// with its own. main.cpp reads the key before the parameters are declared (fluidOf), since the
// two solvers declare different ones.
#pragma once

#include <string>

#include "app/simulation.h"

namespace obstacles {

enum class Fluid { Smoke, Liquid };

// The fluid the scene named by --scene (or, without one, the chapter's default scene) asks for;
// Smoke when the file cannot be read (run() then reports the file's error itself).
Fluid fluidOf(int argc, char** argv);

// The chapter as the framework runs it for that fluid: the fluid's chapter's parameters and
// effects, with "obstacles" added (on by default), its scene sections with "obstacle" and "fluid".
sf::app::Chapter chapter(Fluid fluid);

}  // namespace obstacles
