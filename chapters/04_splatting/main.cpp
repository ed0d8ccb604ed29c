// Chapter 04 — splatting.
//
// Particles carry mass and velocity; the grid learns density and velocity from them by splatting
// (the paper's §4): every particle adds the kernel W(r, l) to the cells within l of it, and the
// velocity is the weighted sum divided by the total weight. The particles are seeded in the
// scene's shapes and carried by one of chapter 01's flows (or pushed with the mouse); the splat
// is done by the rasterizer (quads, additive blending) or by a compute shader with atomics
// (splatting.cpp; the GLSL in shaders/04_splatting/). splatting_cpu.h is the same sum on the CPU.
//
//   ./course run 04                                   the slotted disk of particles turning
//   ./course run 04 --headless --set method=atomics --set radius=2 --steps 50 --dump out/
//   ./course run 04 --list-params                     every knob, its range and unit
#include "app/session.h"
#include "splatting.h"

int main(int argc, char** argv) {
  // The chapter is its parameters and its solver; sf::app::run does the rest: the command line,
  // the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, splatting::chapter());
}
