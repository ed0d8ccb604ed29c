// Chapter 05 — the PIC/FLIP liquid.
//
// The particles are the liquid; a grid does its forces (the paper's §3.4). Each step the
// particles are splatted to the grid (chapter 04), the grid takes gravity and the weakly
// compressible pressure of chapter 02, clamped so that the thin liquid at the surface does not
// push (u += dt (-grad(P)/rho + g); the paper's -k grad(rho + rho_walls) is pressure=paper, and
// the book shows why it does not hold a surface), and each particle takes back a blend of the
// grid's new velocity (PIC) and its own plus the grid's change (FLIP), then moves through the
// grid by RK2, kept inside the box. There is no neighbour search and no free surface to track:
// where there are no particles there is no density and no pressure. pic_flip.cpp holds the
// passes, pic_flip_cpu.h their CPU twins. The window draws the liquid's look (display = look: a
// surface from the splatted density, smoothed for the picture only, lit and foaming); the
// particles, density, surface and speed are the diagnostic views.
//
//   ./course run 05                                  the paper's dam break (scenes/dam_break.toml;
//                                                    no GPU: dam_break_small.toml, --full for the paper's)
//   ./course run 05 --headless --scene chapters/05_pic_flip_liquid/scenes/dam_break_small.toml --until 0.3 --dump out/
//   ./course run 05 --scene chapters/05_pic_flip_liquid/scenes/pour.toml --set r=1 --set display=surface
#include "app/session.h"
#include "pic_flip.h"

int main(int argc, char** argv) {
  // The chapter is its parameters, its effects and its solver; sf::app::run does the rest: the
  // command line, the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, pic_flip::chapter());
}
