#version 410 core
// The continuity equation, one explicit step with central differences (paper eq. 1):
//   advective     rho' = rho - dt (u . grad rho + rho div u)
//   conservative  rho' = rho - dt div(rho u)
// The conservative form's fluxes cancel pairwise between neighbours, and the mirror rule makes
// the flux through each wall zero, so the total mass changes only by rounding.
#include "02_density_pressure/gas.glsl"

uniform sampler2D u_density;
uniform sampler2D u_velocity;
uniform float u_dt;
uniform float u_dx;
uniform bool u_conservative;
uniform bool u_clamp;   // GCE11's [0.5, 3] rho0
uniform float u_rho0;
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float rho = scalarAt(u_density, c);
    float re = scalarAt(u_density, c + EAST), rw = scalarAt(u_density, c + WEST);
    float rn = scalarAt(u_density, c + NORTH), rs = scalarAt(u_density, c + SOUTH);
    vec2 ue = velocityAt(u_velocity, c + EAST), uw = velocityAt(u_velocity, c + WEST);
    vec2 un = velocityAt(u_velocity, c + NORTH), us = velocityAt(u_velocity, c + SOUTH);
    float change;
    if (u_conservative) {
        change = (re * ue.x - rw * uw.x + rn * un.y - rs * us.y) / (2.0 * u_dx);
    } else {
        vec2 u = velocityAt(u_velocity, c);
        float advection = (u.x * (re - rw) + u.y * (rn - rs)) / (2.0 * u_dx);
        float divergence = (ue.x - uw.x + un.y - us.y) / (2.0 * u_dx);
        change = advection + rho * divergence;
    }
    float next = rho - u_dt * change;
    value = u_clamp ? clamp(next, 0.5 * u_rho0, 3.0 * u_rho0) : next;
}
