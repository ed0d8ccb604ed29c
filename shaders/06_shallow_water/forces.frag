#version 410 core
// The forces pass (the paper's eq. 6): u^{n+1} = u^n - dt g grad(h + h_ground) in every cell, the
// gradient from heightForce() (height_force.glsl) on the surface pass's s. The user's force f is
// the force effect's own pass (force.frag), after this one. shallow_water_cpu.h's heightForces
// (with f = 0) is the twin.
#include "06_shallow_water/height_force.glsl"

uniform sampler2D u_velocity;  // particles: the splat's grid (u^n in channels 1, 2); eulerian: u* (0, 1)
uniform bool u_fromGrid;
uniform sampler2D u_surface;   // (s, h)
uniform float u_gravity;
uniform float u_dt;
uniform float u_dx;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 texel = texelFetch(u_velocity, c, 0);
    vec2 u = u_fromGrid ? texel.yz : texel.xy;
    value = u + u_dt * heightForce(u_surface, c, u_gravity, u_dx);
}
