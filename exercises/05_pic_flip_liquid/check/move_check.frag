#version 410 core
// Exercise 05.2's check pass (exercises/05_pic_flip_liquid/checks.cpp): moveParticle() for every
// texel of a texture of positions, one particle a texel. Not part of the exercise: nothing to
// edit here.
//
// The velocity beyond the walls is none of the grid's business: the chapter's sampler happens to
// repeat the edge cell there, which would hide a midpoint left outside the box. This pass's
// sampler answers any read outside the box with OUTSIDE_U, OUTSIDE_V, a velocity no cell holds,
// so that such a read shows in the result. (A right answer reads only at clamped points.)
#include "01_advection/advect.glsl"
vec4 probedField(sampler2D field, vec2 p) {
    if (any(lessThan(p, vec2(0.0))) || any(greaterThan(p, vec2(textureSize(field, 0)))))
        return vec4(OUTSIDE_U, OUTSIDE_V, 0.0, 0.0);
    return sampleField(field, p);
}
#define sampleField probedField
#include "05_pic_flip_liquid/move_particle.glsl"
uniform sampler2D u_velocity;
uniform sampler2D u_positions;
uniform float u_dt;
uniform float u_cells;
uniform int u_integrator;
out vec2 moved;
void main() {
    vec2 x = texelFetch(u_positions, ivec2(gl_FragCoord.xy), 0).xy;
    moved = moveParticle(u_velocity, x, u_dt, u_cells, u_integrator);
}
