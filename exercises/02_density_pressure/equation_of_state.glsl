// Exercise 02.1: the equation of state and the push of its pressure gradient. (This file stands
// in for shaders/02_density_pressure/equation_of_state.glsl when you run with --learner or
// ./course check.) exercises/02_density_pressure/README.md says what to do; ./course hint 02.1
// helps, a little more each time you ask.
#include "02_density_pressure/gas.glsl"

// [listing equation-of-state]
// equation_of_state.frag calls this once per cell: the pressure of gas of density rho.
//   k              the stiffness (how hard the gas pushes back)
//   rho0           the rest density, where the pressure is zero
//   gamma          1 (the paper's eq. 4) or an odd 3, 5, 7 (Becker & Teschner's stiffer law)
//   clampNegative  the pressure_clamp parameter: when true, no negative pressure
//
// TODO: return the pressure. Make it exactly 0 at rho = rho0 (a gas at rest must stay at rest).
float pressureOf(float rho, float k, float rho0, int gamma, bool clampNegative) {
    return 0.0;  // TODO
}

// pressure_gradient.frag calls this once per cell and adds dt times the result to the velocity:
// the acceleration the pressure gives the gas at cell c, whose density is rho (dx: the cell size).
// Read the pressure of a cell with scalarAt(pressure, cell) (gas.glsl, included above): beyond a
// wall it reads the mirrored cell, so no pressure gradient pushes through a wall. EAST, WEST,
// NORTH and SOUTH are the ivec2 steps to the neighbours. A density below 1e-6 rho0 must divide
// as 1e-6 rho0 (a cell the gas emptied).
//
// TODO: return the acceleration -grad(P) / rho, with central differences.
vec2 pressureAcceleration(sampler2D pressure, ivec2 c, float rho, float rho0, float dx) {
    return vec2(0.0);  // TODO
}
// [/listing]
