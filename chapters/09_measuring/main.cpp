// Chapter 09 — measuring: a WCSPH baseline on chapter 05's dam break.
//
// The paper's one comparison with another method set its liquid beside the DirectX 11 sample's
// SPH. This program runs both kinds of liquid from one scene file: solver = wcsph (the default)
// is weakly compressible SPH on compute shaders, with its neighbour grid by a counting sort;
// solver = flip is chapter 05's PIC/FLIP liquid. config = wcsph | fluidcs11 picks the SPH's
// constants: c0 ten times the fastest flow, or the sample's own stiffness.
//
//   ./course run 09                                  the 65k dam break (no GPU: dam_break_small.toml)
//   ./course run 09 --headless --scene chapters/09_measuring/scenes/dam_break_small.toml --until 0.2 --dump out/
//   ./course run 09 --set solver=flip                chapter 05's liquid on the same scene
#include "app/session.h"
#include "measuring.h"

int main(int argc, char** argv) { return sf::app::run(argc, argv, measuring::chapter()); }
