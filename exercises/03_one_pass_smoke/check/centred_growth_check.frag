#version 410 core
// Exercise 03.3's check pass (exercises/03_one_pass_smoke/checks.cpp): stepsToDouble() of the
// Courant number each texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "03_one_pass_smoke/centred_growth.glsl"
uniform sampler2D u_inputs;
out float steps;
void main() {
    steps = stepsToDouble(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r);
}
