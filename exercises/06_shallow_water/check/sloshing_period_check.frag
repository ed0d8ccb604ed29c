#version 410 core
// Exercise 06.3's check pass (exercises/06_shallow_water/checks.cpp): sloshingPeriod() of the
// depth each texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "06_shallow_water/sloshing_period.glsl"
uniform sampler2D u_inputs;
out float period;
void main() {
    period = sloshingPeriod(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r);
}
