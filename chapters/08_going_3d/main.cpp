// Chapter 08 — going 3D.
//
// Chapter 03's one-pass gas on a cube of n^3 cells (smoke_3d.h): the state (u, v, w, rho) stepped
// by one full-volume pass a step, a layered draw of one quad per layer (common/gl/volume.h), the
// smoke, temperature and buoyancy as effects, 100,000 passive particles moved RK2 through the
// velocity. smoke_3d_cpu.h is every pass on the CPU. The scene's `fluid` picks the solver, as in
// chapter 07: "smoke", or "liquid" for chapter 05's PIC/FLIP liquid in 3D (liquid_3d.h: the
// paper's 96^3 with 125,000 particles, a terrain and a stone; its twin liquid_3d_cpu.h).
//
//   ./course run 08 --scene chapters/08_going_3d/scenes/liquid_96.toml    the paper's 3D liquid (jet.toml: its jet)
//   ./course run 08                                   the paper's 64^3 smoke (no GPU: scenes/smoke_small.toml)
//   ./course run 08 --headless --steps 100 --png smoke.png    a z slice of the smoke, the particles over it
//   ./course run 08 --headless --scene chapters/08_going_3d/scenes/smoke_small.toml --until 0.5 --dump out/
//   ./course run 08 --describe                        the passes, and the fields with their bytes
#include "app/session.h"
#include "going_3d.h"

int main(int argc, char** argv) {
  // The scene says which fluid to run; that fluid brings its parameters, effects and solver.
  return sf::app::run(argc, argv, going3d::chapter(going3d::fluidOf(argc, argv)));
}
