#version 410 core
// Chapter 03's one pass in 3D (Guay, Colin & Egli 2011; the paper's §3.3 and §5): one draw of the
// full-volume pass (gl/volume.h) steps the state texel (u, v, w, rho); every value on a
// right-hand side is the step's input. The equations and their order are chapter 03's
// (shaders/03_one_pass_smoke/one_pass.frag), each stencil in 3D:
//   1. the six neighbours, mirrored at the walls (gas_3d.glsl)
//   2. the state fetched at x - dt u by the RK2 backtrace, read trilinearly
//   3. continuity: advective, rho' = rho* - dt rho* div u with rho* the fetched density (chapter
//      03's default), or conservative, rho' = rho - dt sum of the six donor-cell face fluxes / dx
//      (chapter 02's, which loses no mass); then GCE11's clamp [0.5, 3] rho0 when asked
//   4. u' = u(x - dt u) + nu dt lap7(u) - dt grad(P) / rho', P chapter 02's equation of state
//   5. walls: no velocity into a wall in the edge cells
// It reads 23 texels a cell: its own, the six neighbours, eight at the backtrace's midpoint and
// eight at the departure point. The state's fourth channel holds rho - u_densityOffset (the rest
// density the solver was built with: smoke_3d.h), so that an fp16 state keeps the small density
// differences near rest; every density is made whole as it is read and the offset taken off as
// it is written.
#include "lib/volume.glsl"
#include "02_density_pressure/equation_of_state.glsl"
#include "08_going_3d/gas_3d.glsl"

uniform sampler3D u_state;  // (u, v, w, rho - u_densityOffset), domain/s and density
uniform float u_densityOffset;
uniform float u_dt;
uniform float u_dx;
uniform float u_alpha;      // nu dt / dx^2, as the host computes it
uniform float u_k;
uniform float u_rho0;
uniform int u_gamma;
uniform bool u_pressureClamp;
uniform bool u_densityClamp;
uniform bool u_conservative;
out vec4 value;

void main() {
    ivec3 c = volumeCell();
    ivec3 n = textureSize(u_state, 0);
    vec4 here = texelFetch(u_state, c, 0);
    here.w += u_densityOffset;
    vec3 u = here.xyz;
    float rho = here.w;
    vec4 east = mirroredTexel3(u_state, c + AXIS_X), west = mirroredTexel3(u_state, c - AXIS_X);
    vec4 north = mirroredTexel3(u_state, c + AXIS_Y), south = mirroredTexel3(u_state, c - AXIS_Y);
    vec4 front = mirroredTexel3(u_state, c + AXIS_Z), back = mirroredTexel3(u_state, c - AXIS_Z);
    east.w += u_densityOffset, west.w += u_densityOffset, north.w += u_densityOffset;
    south.w += u_densityOffset, front.w += u_densityOffset, back.w += u_densityOffset;
    vec3 ue = wallMirrored3(east.xyz, c + AXIS_X, n), uw = wallMirrored3(west.xyz, c - AXIS_X, n);
    vec3 un = wallMirrored3(north.xyz, c + AXIS_Y, n), us = wallMirrored3(south.xyz, c - AXIS_Y, n);
    vec3 uf = wallMirrored3(front.xyz, c + AXIS_Z, n), ub = wallMirrored3(back.xyz, c - AXIS_Z, n);

    vec3 from = backtrace3(u_state, volumeCentre(), u, u_dt / u_dx);
    vec4 carried = sampleVolume(u_state, from);
    carried.w += u_densityOffset;

    float rhoNext;
    if (u_conservative) {
        float fluxes = donorFlux(rho, east.w, u.x, ue.x) - donorFlux(west.w, rho, uw.x, u.x)
                     + donorFlux(rho, north.w, u.y, un.y) - donorFlux(south.w, rho, us.y, u.y)
                     + donorFlux(rho, front.w, u.z, uf.z) - donorFlux(back.w, rho, ub.z, u.z);
        rhoNext = rho - u_dt * fluxes / u_dx;
    } else {
        float divU = (ue.x - uw.x + un.y - us.y + uf.z - ub.z) / (2.0 * u_dx);
        rhoNext = carried.w - u_dt * carried.w * divU;
    }
    if (u_densityClamp) rhoNext = clamp(rhoNext, 0.5 * u_rho0, 3.0 * u_rho0);

    float pe = pressureOf(east.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pw = pressureOf(west.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pn = pressureOf(north.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    float ps = pressureOf(south.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pf = pressureOf(front.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pb = pressureOf(back.w, u_k, u_rho0, u_gamma, u_pressureClamp);
    vec3 laplacian = ue + uw + un + us + uf + ub - 6.0 * u;
    vec3 next = carried.xyz + u_alpha * laplacian + u_dt * pressureForce3(pe, pw, pn, ps, pf, pb, rhoNext, u_rho0, u_dx);

    ivec3 last = n - 1;
    if (c.x == 0 || c.x == last.x) next.x = 0.0;
    if (c.y == 0 || c.y == last.y) next.y = 0.0;
    if (c.z == 0 || c.z == last.z) next.z = 0.0;
    value = vec4(next, rhoNext - u_densityOffset);
}
