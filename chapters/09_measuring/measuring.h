// Chapter 09 as the framework runs it: one program, two solvers on one scene. solver = wcsph
// builds the WCSPH of wcsph.h, solver = flip chapter 05's PicFlip from the same scene file, so
// that both run the same dam break; config = wcsph | fluidcs11 chooses the WCSPH's constants.
#pragma once

#include "app/simulation.h"
#include "wcsph_cpu.h"

namespace measuring {

// The DirectX 11 SDK's FluidCS11 sample (June 2010), FluidCS11.cpp's particle properties: the
// lattice spacing, the smoothing length (its kernels' support), the pressure stiffness B, the
// rest density, gravity, the largest time step, and the height of its 16k block (128 rows).
namespace fluidcs11 {
constexpr double kSpacing = 0.0045, kSmoothlen = 0.012, kStiffness = 200, kRestDensity = 1000, kGravity = 0.5, kMaxTimeStep = 0.005;
constexpr int kGamma = 3;  // its CalculatePressure: B ((rho / rho0)^3 - 1), at least 0
constexpr double kBlockHeight = 128 * kSpacing;
}  // namespace fluidcs11

// Chapter 05's parameters (for solver = flip; resolution and particles_per_cell seed the
// WCSPH's lattice too, gravity drives both), then chapter 09's: solver, config, c0_factor,
// smoothing (h / dp), alpha, cfl, walls.
void declareParameters(sf::app::Registry& params);

// The lattice spacing dp = 1 / (resolution sqrt(particles_per_cell)) and the liquid's seeds: a
// lattice of dp in the scene's [[shape]]s, with each point's u, v (m/s) those of the last shape
// it lies in. Without a scene (empty()): the dam break's column, a = 0.25 by 2a on the left wall.
float latticeSpacing(const sf::app::Registry& params);
void seedLattice(const sf::app::Scene& scene, float spacing, Points* positions, Points* velocities);

// The WCSPH's constants for these parameters and seeds. V, the speed scale, is the fall from the
// liquid's height, sqrt(2 g H) (H = max y - min y + dp of the seeds), or the fastest seed where
// that is faster. wcsph: c0 = c0_factor V, gamma 7, h = smoothing dp. fluidcs11: the sample's
// constants carried to this scene by its own scales: c0 / V, gamma and h / dp as in the sample,
// dt at most its 0.005 s in units of sqrt(H / g). Both: m = latticeMass (the seeded lattice at rho0), the walls' push 10 V^2 / dp.
Constants constantsOf(const sf::app::Registry& params, const Points& positions, const Points& velocities);

sf::app::Chapter chapter();

}  // namespace measuring
