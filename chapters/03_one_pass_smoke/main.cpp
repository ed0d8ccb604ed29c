// Chapter 03 — one-pass smoke and fire.
//
// Chapter 02's gas stepped by a single fragment pass a step (Guay, Colin & Egli 2011): continuity,
// equation of state, viscosity, the semi-Lagrangian fetch of the velocity and the walls, all in
// shaders/03_one_pass_smoke/one_pass.frag. Smoke, heat, buoyancy, vorticity confinement and fire
// are effects (smoke_effects.h): a scene names the ones it wants, and only their fields and passes
// are built. one_pass_smoke.h lists the passes and the time step; one_pass_cpu.h is the one pass
// on the CPU, with the stability condition worked out.
//
//   ./course run 03                                   a plume rising from the bottom (drag to add smoke)
//                                                     (no GPU: scenes/plume_small.toml; --full for 256^2)
//   ./course run 03 --headless --steps 300 --png smoke.png
//   ./course run 03 --scene chapters/03_one_pass_smoke/scenes/fire.toml
//   ./course run 03 --set solver=split                the same plume by chapter 02's passes
//   ./course run 03 --set vorticity=false --describe  what is built without confinement
//   ./course run 03 --list-params                     every knob, its range and unit
#include "app/session.h"
#include "one_pass_smoke.h"

int main(int argc, char** argv) {
  // The chapter is its parameters, its effects and its solver; sf::app::run does the rest.
  return sf::app::run(argc, argv, one_pass_smoke::chapter());
}
