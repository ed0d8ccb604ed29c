// Chapter 00 — hello grid.
//
// The framework tour. A scalar field lives in a float texture on the GPU; each time step one
// fragment pass diffuses it (hello_grid.cpp, shaders/00_hello_grid/diffuse.frag); the window
// shows it through a colormap and the mouse paints into it. diffusion_cpu.h is the same step
// on the CPU, which the tests compare against.
//
//   ./course run 00                      a window with the panel (drag to paint, right-drag to erase)
//   ./course run 00 --headless --steps 100 --png out.png --stats stats.csv --dump out/
//   ./course run 00 --list-params        every knob, its range and unit
#include "app/session.h"
#include "hello_grid.h"

int main(int argc, char** argv) {
  // The chapter is its parameters and its solver; sf::app::run does the rest: the command line,
  // the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, hello::chapter());
}
