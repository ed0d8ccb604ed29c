#version 410 core
// Exercise 04.3's check pass (exercises/04_splatting/checks.cpp): guardReach() of the guard each
// texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "04_splatting/guard_reach.glsl"
uniform sampler2D u_inputs;
out float reach;
void main() {
    reach = guardReach(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r);
}
