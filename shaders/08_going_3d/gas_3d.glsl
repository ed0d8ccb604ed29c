// The 3D gas's building blocks (chapter 08's smoke_3d; chapters/08_going_3d/smoke_3d_cpu.h says
// each in C++): the walls' mirror rule of chapter 02 on the six faces, the RK2 backtrace of
// chapter 01 through a trilinear velocity, and the one pass's continuity and pressure lines with
// the 7-point stencil. Positions in cells; a 3D state texel is (u, v, w, rho).
#include "08_going_3d/sample_volume.glsl"
// chapter 02's mirrorIndex:
#include "02_density_pressure/gas.glsl"

const ivec3 AXIS_X = ivec3(1, 0, 0), AXIS_Y = ivec3(0, 1, 0), AXIS_Z = ivec3(0, 0, 1);

// The texel a stencil reads for c: c itself inside, its mirror image beyond a wall.
vec4 mirroredTexel3(sampler3D field, ivec3 c) {
    ivec3 n = textureSize(field, 0);
    return texelFetch(field, ivec3(mirrorIndex(c.x, n.x), mirrorIndex(c.y, n.y), mirrorIndex(c.z, n.z)), 0);
}

// A velocity read from mirroredTexel3(field, c): the component normal to each wall crossed flips
// (no flow through the wall), the tangential ones do not (free slip).
vec3 wallMirrored3(vec3 u, ivec3 c, ivec3 n) {
    if (c.x < 0 || c.x >= n.x) u.x = -u.x;
    if (c.y < 0 || c.y >= n.y) u.y = -u.y;
    if (c.z < 0 || c.z >= n.z) u.z = -u.z;
    return u;
}

// Where the fluid now at p was one step ago, by the midpoint rule: half a step back with uP (the
// velocity at p, which the caller has read), then a whole step with the trilinear velocity there.
vec3 backtrace3(sampler3D velocity, vec3 p, vec3 uP, float h) {
    vec3 mid = p - 0.5 * h * uP;
    return p - h * sampleVolume(velocity, mid).xyz;
}

// The mass flux through the face between a cell (rho, velocity component u along the axis) and
// its neighbour along the axis (rhoNext, uNext): the face velocity, the mean of the two, times
// the density upwind of the face (donor cell). A wall's face velocity is 0 by the mirror rule.
float donorFlux(float rho, float rhoNext, float u, float uNext) {
    float face = 0.5 * (u + uNext);
    return face * (face > 0.0 ? rho : rhoNext);
}

// -grad(P) / rho by centred differences over the six neighbours' pressures (east, west along x;
// north, south along y; front, back along z), rho guarded as chapter 02 guards it.
vec3 pressureForce3(float pe, float pw, float pn, float ps, float pf, float pb, float rho, float rho0, float dx) {
    vec3 gradP = vec3(pe - pw, pn - ps, pf - pb) / (2.0 * dx);
    return -gradP / max(rho, 1e-6 * rho0);
}
