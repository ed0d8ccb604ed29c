// Exercise 03.1: the continuity and pressure lines of the one-pass step. (This file stands in for
// shaders/03_one_pass_smoke/one_pass_update.glsl when you run with --learner or ./course check.)
// exercises/03_one_pass_smoke/README.md says what to do; ./course hint 03.1 helps, a little more
// each time you ask. one_pass.frag reads the cell and its four neighbours, mirrored at the walls,
// and calls these two functions with what it read.

// [listing one-pass-continuity]
// The density of the cell one step of dt later, from the continuity equation (the paper's eq. 1).
//   rho      the cell's density now
//   u        the cell's velocity now
//   gradRho  the centred gradient of the density, (rho_east - rho_west) / (2 dx), likewise y
//   divU     the centred divergence of the velocity
//
// TODO: return the new density (one explicit Euler step).
float densityStep(float rho, vec2 u, vec2 gradRho, float divU, float dt) {
    return rho;  // TODO: as shipped the density never changes
}
// [/listing]

// [listing one-pass-pressure]
// The acceleration the pressure gives the cell's gas (the paper's eq. 2, its pressure term).
//   pe, pw, pn, ps  the pressures of the east, west, north and south neighbours (chapter 02's
//                   equation of state of their densities), the neighbours dx from the cell
//   rho             the cell's new density (what densityStep returned)
//   rho0            the rest density; a density below 1e-6 rho0 must divide as 1e-6 rho0
//
// TODO: return the acceleration, with a centred difference of the pressure.
vec2 pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx) {
    return vec2(0.0);  // TODO: as shipped the pressure does not push
}
// [/listing]
