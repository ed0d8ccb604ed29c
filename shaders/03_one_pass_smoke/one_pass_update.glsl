// The two lines of the one pass that make the gas a gas (exercise 03.1 stands in for this file):
// the density follows the flow, and its pressure pushes back. Centred differences over the
// four neighbours; one_pass.frag reads them, mirrored at the walls, and calls these.

// [listing one-pass-continuity]
// The continuity equation, one explicit step: d rho/dt = -(u.grad(rho) + rho div(u)).
// divU and (centred transport) gradRho are centred differences of the step's input, rho the
// cell's density; with the semi-Lagrangian transport rho is the density fetched from x - dt u,
// which has been carried already, and gradRho is 0.
float densityStep(float rho, vec2 u, vec2 gradRho, float divU, float dt) {
    return rho - dt * (dot(u, gradRho) + rho * divU);
}
// [/listing]

// [listing one-pass-pressure]
// The pressure's acceleration, -grad(P) / rho: pe, pw, pn, ps the pressures of the east, west,
// north and south neighbours (chapter 02's equation of state of their densities), rho the
// cell's new density, guarded as chapter 02 guards it against a cell the gas emptied.
vec2 pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx) {
    vec2 gradP = vec2(pe - pw, pn - ps) / (2.0 * dx);
    return -gradP / max(rho, 1e-6 * rho0);
}
// [/listing]
