// Chapter 06 — shallow water.
//
// Chapter 05's liquid seen from above (the paper's §3.5): each particle carries the height of
// the water column it was seeded in, splatted to the grid the particles' heights add up to the
// water's height h. The pressure gradient becomes gravity on the water's surface,
// u += dt (-g grad(h + h_ground) + f), and the particles take the grid's change back and move,
// as in chapter 05. Nothing integrates the height: a particle keeps its h_p, the water rises
// where particles gather and falls where they part, so the height never diffuses. The force f
// (the scene's, or a left-drag) makes waves; the window draws the water as it looks (display =
// look: the height smoothed for the picture only, the sky reflected, the ground seen through),
// and as the diagnostic views (the shaded mesh, the height's colormap ...). solver=eulerian runs the same step with h a field of the grid (chapter 02's
// advection and continuity), to compare. shallow_water.cpp holds the passes, shallow_water_cpu.h
// their CPU twins.
//
//   ./course run 06                                  waves over a bump (scenes/waves.toml;
//                                                    no GPU: waves_small.toml, --full for the paper's)
//   ./course run 06 --headless --scene chapters/06_shallow_water/scenes/dam_break_dry_small.toml --until 0.1 --dump out/
//   ./course run 06 --scene chapters/06_shallow_water/scenes/dam_break_wet.toml --set solver=eulerian --set display=height
#include "app/session.h"
#include "shallow_water.h"

int main(int argc, char** argv) {
  // The chapter is its parameters, its effects and its solver; sf::app::run does the rest: the
  // command line, the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, shallow_water::chapter());
}
