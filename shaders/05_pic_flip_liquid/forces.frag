#version 410 core
// The forces on the splatted grid (the paper's §3.4): u^{n+1} = u^n + dt (a + g) in every cell,
// air included, with the pressure's acceleration a from rho_t = rho + rho_walls (the density the
// walls stand in for, when the wall_density effect runs) + rho_extra (a later chapter's: chapter
// 07's obstacles, when set), read with chapter 02's mirror beyond the walls:
//   u_pressure 0 (paper)  a = -k grad(rho_t)                      the paper's form for liquids
//   u_pressure 1 (eos)    a = -grad(P(rho_t)) / max(rho_t, rho0)   chapter 02's P
// Central differences over two cells. A cell thinner than rho0 (the surface, spray, an empty
// cell beside the liquid) is pushed as a cell at rest density would be: divided by its own
// density, near zero, an empty cell beside compressed liquid (a splat radius of one cell makes
// that edge) took a push without bound, and the blend handed a share of it to every particle
// within reach (tests/stability/cases.toml: ch05_radius_one_cell). pic_flip_cpu.h's applyForces is the twin.
#include "02_density_pressure/equation_of_state.glsl"

uniform sampler2D u_grid;   // the splat's grid: density, u, v, weight
uniform sampler2D u_walls;  // rho_walls (channel 0), read when u_wallDensity
uniform bool u_wallDensity;
uniform sampler2D u_extra;  // rho_extra (channel u_extraChannel), read when u_extraDensity
uniform bool u_extraDensity;
uniform int u_extraChannel;
uniform int u_pressure;
uniform float u_k;
uniform float u_rho0;
uniform int u_gamma;
uniform bool u_pressureClamp;
uniform float u_gravity;
uniform float u_dt;
uniform float u_dx;
out vec2 value;

float totalDensity(ivec2 c) {
    float rho = scalarAt(u_grid, c);
    if (u_wallDensity) rho += scalarAt(u_walls, c);
    if (u_extraDensity) rho += mirroredTexel(u_extra, c)[u_extraChannel];
    return rho;
}

// What the pressure form sees of rho_t: rho_t itself (paper) or its pressure (eos).
float pressureTerm(ivec2 c) {
    float rho = totalDensity(c);
    return u_pressure == 0 ? rho : pressureOf(rho, u_k, u_rho0, u_gamma, u_pressureClamp);
}

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec2 gradient = vec2(pressureTerm(c + EAST) - pressureTerm(c + WEST), pressureTerm(c + NORTH) - pressureTerm(c + SOUTH)) / (2.0 * u_dx);
    vec2 a = u_pressure == 0 ? -u_k * gradient : -gradient / max(totalDensity(c), u_rho0);
    value = texelFetch(u_grid, c, 0).yz + u_dt * (a + vec2(0.0, -u_gravity));
}
