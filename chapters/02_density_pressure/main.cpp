// Chapter 02 — density-based pressure.
//
// A gas in a closed box that moves. Its pressure is not solved for: it is computed from the
// density by an equation of state, P = k((rho/rho0)^gamma - 1) (Guay & Vennier 2012, §3.2), so
// the gas is slightly compressible and its pressure travels as sound at c = sqrt(k gamma/rho0),
// which bounds the time step. density_pressure.h lists the passes of a step; the GLSL is in
// shaders/02_density_pressure/, and density_pressure_cpu.h is the same arithmetic on the CPU,
// with the exact Poisson projection the optional Jacobi iterations are measured against.
//
//   ./course run 02                                  a density pulse ringing in the box (drag to stir)
//   ./course run 02 --scene chapters/02_density_pressure/scenes/jet.toml
//   ./course run 02 --headless --scene chapters/02_density_pressure/scenes/pulse.toml --steps 100 --dump out/
//   ./course run 02 --set timestep=manual --set dt=0.02  past the acoustic limit: watch it blow up
//   ./course run 02 --list-params                    every knob, its range and unit
#include "app/session.h"
#include "density_pressure.h"

int main(int argc, char** argv) {
  // The chapter is its parameters and its solver; sf::app::run does the rest: the command line,
  // the scene file, the window or the headless loop, stats, PNGs and dumps.
  return sf::app::run(argc, argv, density_pressure::chapter());
}
