// Chapter 01 — advection.
//
// Dye carried by a prescribed flow. Each time step a pass fills the velocity texture (uniform
// translation, solid-body rotation, LeVeque's vortex or the deformation that undoes itself),
// then the dye is advected by the chosen scheme (advection.cpp; the GLSL in
// shaders/01_advection/): semi-Lagrangian (one pass), MacCormack or BFECC (three or four passes,
// much less smearing). advection_cpu.h is the same arithmetic on the CPU, for the tests.
//
//   ./course run 01                                   Zalesak's slotted disk turning (drag to paint)
//   ./course run 01 --headless --scene chapters/01_advection/scenes/zalesak.toml
//        --set scheme=maccormack --steps N --dump out/  N: "one period = N steps", as printed
//   ./course run 01 --list-params                     every knob, its range and unit
#include "advection.h"
#include "app/session.h"

int main(int argc, char** argv) {
  // The chapter is its parameters and its solver; sf::app::run does the rest: the command line,
  // the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, advection::chapter());
}
