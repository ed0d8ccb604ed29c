// The weakly compressible gas's pressure, straight from its density (paper §3.2), and the
// acceleration it gives the gas.
#include "02_density_pressure/gas.glsl"

// [listing equation-of-state]
// P = k ((rho / rho0)^gamma - 1): gamma = 1 is the paper's eq. (4), an odd gamma of 3 to 7 Becker
// and Teschner's stiffer law. With clampNegative, max(P, 0): thin gas does not pull.
float pressureOf(float rho, float k, float rho0, int gamma, bool clampNegative) {
    float r = rho / rho0;
    float power = r;
    for (int n = 1; n < gamma; ++n) power *= r;  // r^gamma by multiplication, exact at r = 1
    float p = k * (power - 1.0);
    return clampNegative ? max(p, 0.0) : p;
}

// -grad(P) / rho at cell c: central differences, the pressure mirrored beyond the walls. A
// density below 1e-6 rho0 divides as 1e-6 rho0 (the gas may empty a cell when dt is too big).
vec2 pressureAcceleration(sampler2D pressure, ivec2 c, float rho, float rho0, float dx) {
    float pe = scalarAt(pressure, c + EAST), pw = scalarAt(pressure, c + WEST);
    float pn = scalarAt(pressure, c + NORTH), ps = scalarAt(pressure, c + SOUTH);
    vec2 gradient = vec2(pe - pw, pn - ps) / (2.0 * dx);
    return -gradient / max(rho, 1e-6 * rho0);
}
// [/listing]
