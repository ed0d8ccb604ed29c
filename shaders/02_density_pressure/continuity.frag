#version 410 core
// The continuity equation, one explicit step (paper eq. 1), in one of two forms:
//   advective     the transport -u.grad(rho) was done by the pass before (chapter 01's
//                 semi-Lagrangian step of rho, as the paper's §3.3 does it); here the compression
//                 rho' = rho - dt rho div(u), div(u) by central differences.
//   conservative  rho' = rho - dt (F_e - F_w + F_n - F_s) / dx, the flux through each face the face
//                 velocity (the mean of the two cells) times the density of the cell upwind of it
//                 (donor cell: stable while |u| dt/dx stays below 1/2 in 2D). Each face's flux
//                 leaves one cell and enters its neighbour, and the mirror rule makes the face
//                 velocity at a wall exactly zero, so the total mass changes only by rounding.
// Central differences for the transport itself would be unstable with an explicit step: they
// amplify every wave a little each step, and a jet at Mach 0.3 blows up in a few hundred steps.
#include "02_density_pressure/gas.glsl"

uniform sampler2D u_density;   // advective: the transported density; conservative: rho^n
uniform sampler2D u_velocity;
uniform float u_dt;
uniform float u_dx;
uniform bool u_conservative;
uniform bool u_clamp;   // GCE11's [0.5, 3] rho0
uniform float u_rho0;
out float value;

// [listing donor-cell]
// The mass flux through the face between a cell (density rho, velocity component u) and its
// neighbour (rhoNext, uNext) in the direction of the axis: positive along the axis.
float faceFlux(float rho, float rhoNext, float u, float uNext) {
    float face = 0.5 * (u + uNext);
    return face * (face > 0.0 ? rho : rhoNext);
}
// [/listing]

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float rho = scalarAt(u_density, c);
    vec2 ue = velocityAt(u_velocity, c + EAST), uw = velocityAt(u_velocity, c + WEST);
    vec2 un = velocityAt(u_velocity, c + NORTH), us = velocityAt(u_velocity, c + SOUTH);
    float next;
    if (u_conservative) {
        vec2 u = velocityAt(u_velocity, c);  // the faces' upwind side needs the cell's own velocity
        float fe = faceFlux(rho, scalarAt(u_density, c + EAST), u.x, ue.x);
        float fw = faceFlux(scalarAt(u_density, c + WEST), rho, uw.x, u.x);
        float fn = faceFlux(rho, scalarAt(u_density, c + NORTH), u.y, un.y);
        float fs = faceFlux(scalarAt(u_density, c + SOUTH), rho, us.y, u.y);
        next = rho - u_dt * (fe - fw + fn - fs) / u_dx;
    } else {
        float divergence = (ue.x - uw.x + un.y - us.y) / (2.0 * u_dx);
        next = rho - u_dt * rho * divergence;
    }
    value = u_clamp ? clamp(next, 0.5 * u_rho0, 3.0 * u_rho0) : next;
}
