#version 410 core
// Exercise 07.3's check pass (exercises/07_obstacles/checks.cpp): stiffnessToStop() of the speed
// each texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "07_obstacles/stopping_stiffness.glsl"
uniform sampler2D u_inputs;
out float stiffness;
void main() {
    stiffness = stiffnessToStop(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r);
}
