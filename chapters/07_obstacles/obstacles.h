// Chapter 07: obstacles as signed distance functions (the paper's §3.6) in chapter 03's smoke and
// chapter 05's liquid. An obstacle is an effect of each solver ("obstacles"): a scene with
// [[obstacle]]s and the effect on builds an ObstacleField (obstacle_field.h) and its passes; a
// scene without obstacles (or with the effect off) builds none of them and allocates nothing.
//
// One program, two fluids: the scene's top-level `fluid = "smoke"` (the default) runs chapter
// 03's one-pass solver with its effects and parameters, `"liquid"` chapter 05's PIC/FLIP solver
// with its own. main.cpp reads the key before the parameters are declared (fluidOf), since the
// two solvers declare different ones.
//
// Smoke (one_pass_smoke::OnePassSmoke with the effect "obstacles"; solver = one-pass only, other
// solvers are refused with exit 2). Passes it adds:
//   Sources     "mask distance" (only with a mask: its jump flood, on the first step), "obstacle
//               field" (and "obstacle gradient" with obstacle_gradient = fd): the shapes at time
//               t + dt, drawn when something moved
//   Boundaries  "obstacle boundary": inside, (u_o, rho0): the paper's re-injection of the density
//               numerical diffusion loses; in the band, (u - u_o) . n = 0
// Liquid (pic_flip::PicFlip with the effect "obstacles"): the seeded particles inside an obstacle
// are removed; rho_obstacle joins rho + rho_walls in chapter 05's forces (its centred
// differences: -k grad(rho + rho_obstacle), or the eos form of it); the obstacles' speed joins
// the advective dt limit; the acoustic one sees rho_obstacle only where the liquid reaches
// (pic_flip_cpu.h's acousticDensity), read back only when the field was redrawn. Passes:
//   Prepare     "mask distance" (only with a mask): its jump flood and the field at t, on the
//               first step, before "dt limits" (which reads rho_obstacle)
//   Limits      "obstacle field" (and "obstacle gradient"), after "dt limits": the shapes at t + dt
//   Boundaries  "obstacle boundary" on u^{n+1}, after chapter 02's walls
//   Correction  "push out": the particles that the move left inside are put back on the
//               surface along n; their number is the stats column particles_pushed
// The mouse: left-drag on a draggable obstacle (drag = true) moves it, and its velocity enters
// the boundary condition; elsewhere the stroke does what the fluid's chapter does with it.
//
// Dumps add "obstacle_sdf" (phi at the cell centres, [y, x]), "obstacle_grad_x",
// "obstacle_grad_y"; the liquid's particles_x, particles_u are chapter 05's. Stats add
// obstacle_speed (the fastest obstacle, domain/s), and smoke: smoke_inside (the largest smoke
// density in cells more than a cell inside an obstacle); liquid: particles_pushed (this step),
// particles_inside (after the step, by the shapes' own distance: zero).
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
