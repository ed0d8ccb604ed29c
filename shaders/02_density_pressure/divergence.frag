#version 410 core
// D u: the central divergence, the velocity mirrored beyond the walls. The right-hand side of
// the projection's Poisson equation, and the divergence the stats report.
#include "02_density_pressure/gas.glsl"

uniform sampler2D u_velocity;
uniform float u_dx;
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec2 ue = velocityAt(u_velocity, c + EAST), uw = velocityAt(u_velocity, c + WEST);
    vec2 un = velocityAt(u_velocity, c + NORTH), us = velocityAt(u_velocity, c + SOUTH);
    value = (ue.x - uw.x + un.y - us.y) / (2.0 * u_dx);
}
