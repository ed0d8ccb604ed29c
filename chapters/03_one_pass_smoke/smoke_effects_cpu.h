// Chapter 03's effects on the CPU: the twin of every effect pass (shaders/03_one_pass_smoke/),
// plain loops on Eigen grids in the same float arithmetic and order as the shaders, so that the
// GPU and the CPU agree to rounding. Grids as in chapter 00: g(j, i), row j is y.
//
// Two grids: the velocity grid, n cells across (dx = 1/n), and the finer smoke grid of the
// passive scalars (smoke, temperature, fuel), m >= n cells across (dx_s = 1/m), over the same
// unit square. Velocity in domain/s, time in s, scalars in their own units (smoke density,
// temperature above ambient, fuel density).
//
//   emit          q <- q keep + dt sum_e rate_e coverage_e(cell); keep = exp(-cooling dt) for the
//                 temperature, 1 for smoke and fuel; coverage: emitterCoverage()
//   transport     chapter 01's schemes on the smoke grid, the backtrace taken on the velocity
//                 grid at the same point (departure()); semi-Lagrangian, MacCormack, BFECC
//   buoyancy      v += dt (beta T - alpha s), T and s bilinear at the velocity cell's centre
//   curl          w = dv/dx - du/dy, central differences, edge cells beyond the walls
//   confinement   u += dt epsilon dx (N x w), N = grad|w| / (|grad|w|| + 1e-5) (per-cell units)
//   combustion    b = fuel (1 - exp(-rate dt)) where T >= ignition; fuel -= b,
//                 T += heat_per_fuel b, smoke += soot_per_fuel b
#pragma once

#include <string>
#include <vector>

#include "advection_cpu.h"  // chapter 01: Grid, Vec2, Velocity, sampleBilinear, backtrace
#include "smoke_effects.h"

namespace one_pass_smoke {

using advection::Grid;
using advection::Vec2;
using advection::Velocity;

// The transport schemes of a passive scalar, in the order of `scalar_scheme`'s choices.
enum class ScalarScheme { SemiLagrangian, MacCormack, Bfecc };
ScalarScheme parseScalarScheme(const std::string& name);  // "semi-lagrangian" | "maccormack" | "bfecc"

// emitter.glsl: the part of the cell centred at p covered by the disk (centre, radius), all in cells.
float emitterCoverage(Vec2 p, Vec2 centre, float radius);
// emit.frag on a grid of q.cols() cells across: `rate` picks the emitter's amount (&Emitter::smoke ...).
Grid emit(const Grid& q, const std::vector<Emitter>& emitters, double Emitter::*rate, float dt, float keep);

// advect_scalar.glsl: where the fluid at p (smoke cells) was a step ago; h = dt / dx_smoke,
// toVelocity = n / m.
Vec2 departure(const Velocity& vel, Vec2 p, float h, float toVelocity);
// One step of transport on the smoke grid (advect_scalar.frag, correct_scalar.frag,
// chapter 01's bfecc_compensate.frag, bfecc_scalar.frag).
Grid transport(const Grid& phi, const Velocity& vel, float h, float toVelocity, ScalarScheme scheme, bool limiter);

// buoyancy.frag: toScalar = m / n.
Velocity buoyancy(const Velocity& vel, const Grid& smoke, const Grid& temperature, float toScalar, float dt,
                  float alpha, float beta);

// curl.frag: cells = n.
Grid curl(const Velocity& vel, float cells);
// confinement_force.glsl and confinement.frag.
Vec2 confinementForce(Vec2 gradient, float curl, float epsilon, float dx);
Velocity confine(const Velocity& vel, const Grid& w, float epsilon, float dx, float dt);
// The enstrophy 1/2 sum w^2 dx^2 of a curl w on the unit box: what confinement raises, and the
// solver's "enstrophy" stat (curl() reads the walls as chapter 02's mirror does: for the curl the
// two rules agree, as only tangential components cross a wall in it).
double enstrophy(const Grid& w);

// combustion.glsl and combustion.frag: fraction = 1 - exp(-burn_rate dt).
float burned(float fuel, float temperature, float fraction, float ignition);
struct Burnt {
  Grid fuel, temperature, smoke;
};
Burnt combust(const Grid& fuel, const Grid& temperature, const Grid& smoke, float fraction, float ignition,
              float heatPerFuel, float sootPerFuel);

}  // namespace one_pass_smoke
