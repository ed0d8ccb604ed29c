#version 410 core
// One step of the weakly compressible gas in one draw (Guay, Colin & Egli 2011; the paper's
// §3.3). The state texel is (u, v, rho, 0); every value on a right-hand side is the step's input.
//   1. the four neighbours, mirrored at the walls (chapter 02's gas.glsl)
//   2. the state fetched semi-Lagrangian at x - dt u (chapter 01's advect.glsl, RK2 backtrace),
//      read bilinear, or (state_fetch = cubic) by the Catmull-Rom cubic clamped to the four
//      cells bilinear blends (lib/sampling.glsl)
//   3. continuity: rho' = rho - dt (u.grad rho + rho div u) by centred differences (GCE11 as
//      written, density_transport = centred), or rho' = rho* - dt rho* div u with rho* the
//      fetched density (semi-lagrangian, the default: centred transport with an explicit step
//      amplifies every wave by (|u| dt/dx)^2 a step, and a fast plume blows up), then GCE11's
//      clamp [0.5, 3] rho0
//   4. u' = u(x - dt u) + nu dt lap(u) - dt grad(P) / rho', P chapter 02's equation of state
//   5. walls: no velocity into a wall in the edge cells
// It reads each texel it needs once, 13 a cell (the solver declares it, a test counts it): its
// own, the four neighbours (velocity and density from one texel), and four at each of the
// backtrace's midpoint and departure point; the backtrace starts from this cell's centre, whose
// velocity is its own texel's. The cubic fetch reads 16 and its clamp's four at the departure.
#include "01_advection/advect.glsl"
#include "02_density_pressure/equation_of_state.glsl"
#include "03_one_pass_smoke/one_pass_update.glsl"

uniform sampler2D u_state;  // (u, v, rho, 0), domain/s and units of rho0
uniform float u_dt;
uniform float u_dx;
uniform float u_alpha;      // nu dt / dx^2, as the host computes it
uniform float u_k;
uniform float u_rho0;
uniform int u_gamma;
uniform bool u_pressureClamp;
uniform bool u_densityClamp;
uniform bool u_centredTransport;  // density_transport = centred
uniform bool u_cubicFetch;        // state_fetch = cubic
out vec4 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    // [listing one-pass-stencil]
    vec4 here = texelFetch(u_state, c, 0);
    vec2 u = here.xy;
    float rho = here.z;
    // Each neighbour's texel once, for its velocity and its density.
    ivec2 n = textureSize(u_state, 0);
    vec4 east = mirroredTexel(u_state, c + EAST), west = mirroredTexel(u_state, c + WEST);
    vec4 north = mirroredTexel(u_state, c + NORTH), south = mirroredTexel(u_state, c + SOUTH);
    vec2 ue = wallMirrored(east.xy, c + EAST, n), uw = wallMirrored(west.xy, c + WEST, n);
    vec2 un = wallMirrored(north.xy, c + NORTH, n), us = wallMirrored(south.xy, c + SOUTH, n);
    float re = east.z, rw = west.z, rn = north.z, rs = south.z;
    // [/listing]

    // [listing one-pass-step]
    // The state fetched from x - dt u: its velocity is the carried u, its density the carried rho.
    // Bilinear (GCE11), or the cubic kept within the four cells bilinear would blend (state_fetch).
    // The backtrace starts at this cell's centre with its own velocity u, read above.
    vec2 from = backtrace(u_state, gl_FragCoord.xy, u, u_dt / u_dx);
    vec4 carried;
    if (u_cubicFetch) {
        vec4 lo, hi;
        cellRange(u_state, from, lo, hi);
        carried = clamp(sampleCatmullRom(u_state, from), lo, hi);
    } else {
        carried = sampleField(u_state, from);
    }
    float divU = (ue.x - uw.x + un.y - us.y) / (2.0 * u_dx);
    // Centred (GCE11 as written): rho - dt (u.grad rho + rho div u). Semi-Lagrangian: the carried
    // rho already holds the transport, rho* - dt (0 + rho* div u).
    float rhoNext = u_centredTransport ? densityStep(rho, u, vec2(re - rw, rn - rs) / (2.0 * u_dx), divU, u_dt)
                                       : densityStep(carried.z, u, vec2(0.0), divU, u_dt);
    if (u_densityClamp) rhoNext = clamp(rhoNext, 0.5 * u_rho0, 3.0 * u_rho0);

    float pe = pressureOf(re, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pw = pressureOf(rw, u_k, u_rho0, u_gamma, u_pressureClamp);
    float pn = pressureOf(rn, u_k, u_rho0, u_gamma, u_pressureClamp);
    float ps = pressureOf(rs, u_k, u_rho0, u_gamma, u_pressureClamp);
    vec2 laplacian = ue + uw + un + us - 4.0 * u;
    vec2 next = carried.xy + u_alpha * laplacian + u_dt * pressureForce(pe, pw, pn, ps, rhoNext, u_rho0, u_dx);

    ivec2 last = n - 1;
    if (c.x == 0 || c.x == last.x) next.x = 0.0;
    if (c.y == 0 || c.y == last.y) next.y = 0.0;
    // [/listing]
    value = vec4(next, rhoNext, 0.0);
}
