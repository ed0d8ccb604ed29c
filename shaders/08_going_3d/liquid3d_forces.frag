#version 410 core
// "forces" of the 3D liquid (chapter 05's forces and walls passes in one volume pass; twin
// applyForces3d, liquid_3d_cpu.h): u^{n+1} = u^n + dt (a + g) in every cell, air included, the
// pressure's acceleration a from rho_t = rho + rho_walls + rho_obstacle (each when its effect
// runs), read clamped beyond the walls:
//   u_pressure 0 (paper)  a = -k grad(rho_t)
//   u_pressure 1 (eos)    a = -grad(P(rho_t)) / max(rho_t, rho0)   chapter 02's P; a cell thinner
//                         than rho0 is pushed as one at rest density (chapter 05's forces.frag says why)
// central differences over two cells; then the walls: no normal velocity in a face's edge cells.
// Reads the grid at the cell (once: its velocity and density) and at its six neighbours, and each
// density it adds at the six neighbours, and with eos at the cell too.
#include "lib/volume.glsl"
#include "08_going_3d/sample_volume.glsl"
#include "02_density_pressure/equation_of_state.glsl"

uniform sampler3D u_grid;      // the splat's grid: u, v, w, density
uniform sampler3D u_walls;     // rho_walls (.r), read when u_wallDensity
uniform bool u_wallDensity;
uniform sampler3D u_obstacle;  // rho_obstacle (.r), read when u_obstacleDensity
uniform bool u_obstacleDensity;
uniform int u_pressure;
uniform float u_k;
uniform float u_rho0;
uniform int u_gamma;
uniform bool u_pressureClamp;
uniform float u_gravity;
uniform float u_dt;
uniform float u_dx;
out vec4 value;

// rho + rho_walls + rho_obstacle at c, the grid's density rho given.
float densityWith(float rho, ivec3 c) {
    if (u_wallDensity) rho += fetchClamped3(u_walls, c).r;
    if (u_obstacleDensity) rho += fetchClamped3(u_obstacle, c).r;
    return rho;
}

float totalDensity(ivec3 c) {
    return densityWith(fetchClamped3(u_grid, c).w, c);
}

float pressureTerm(ivec3 c) {
    float rho = totalDensity(c);
    return u_pressure == 0 ? rho : pressureOf(rho, u_k, u_rho0, u_gamma, u_pressureClamp);
}

void main() {
    ivec3 c = volumeCell();
    ivec3 last = textureSize(u_grid, 0) - 1;
    vec3 gradient = vec3(pressureTerm(c + ivec3(1, 0, 0)) - pressureTerm(c - ivec3(1, 0, 0)),
                         pressureTerm(c + ivec3(0, 1, 0)) - pressureTerm(c - ivec3(0, 1, 0)),
                         pressureTerm(c + ivec3(0, 0, 1)) - pressureTerm(c - ivec3(0, 0, 1))) / (2.0 * u_dx);
    vec4 here = texelFetch(u_grid, c, 0);  // u^n and rho at the cell, read once
    vec3 a = u_pressure == 0 ? -u_k * gradient : -gradient / max(densityWith(here.w, c), u_rho0);
    vec3 u = here.xyz + u_dt * (a + vec3(0.0, -u_gravity, 0.0));
    // the walls: no velocity through a face in the cells along it
    if (c.x == 0 || c.x == last.x) u.x = 0.0;
    if (c.y == 0 || c.y == last.y) u.y = 0.0;
    if (c.z == 0 || c.z == last.z) u.z = 0.0;
    value = vec4(u, 0.0);
}
