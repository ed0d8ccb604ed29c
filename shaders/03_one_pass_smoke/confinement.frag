#version 410 core
// The confinement force pass: u += dt f with f = epsilon dx (N x w) (confinement_force.glsl),
// N from the central differences of |w| (beyond a wall: the edge cell, zero normal gradient).
// Writes the whole texel back (the one-pass state keeps .zw).
#include "lib/sampling.glsl"
#include "03_one_pass_smoke/confinement_force.glsl"

uniform sampler2D u_velocity;
uniform sampler2D u_curl;
uniform float u_epsilon;
uniform float u_dx;
uniform float u_dt;
out vec4 state;

float swirl(ivec2 c) { return abs(fetchClamped(u_curl, c).r); }

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec2 gradient = 0.5 * vec2(swirl(c + ivec2(1, 0)) - swirl(c - ivec2(1, 0)), swirl(c + ivec2(0, 1)) - swirl(c - ivec2(0, 1)));
    vec4 s = texelFetch(u_velocity, c, 0);
    s.xy += u_dt * confinementForce(gradient, texelFetch(u_curl, c, 0).r, u_epsilon, u_dx);
    state = s;
}
