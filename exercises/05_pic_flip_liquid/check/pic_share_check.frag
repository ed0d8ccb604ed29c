#version 410 core
// Exercise 05.3's check pass (exercises/05_pic_flip_liquid/checks.cpp): picShareForHalfLife() of
// the number of steps each texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "05_pic_flip_liquid/pic_share.glsl"
uniform sampler2D u_inputs;
out float share;
void main() {
    share = picShareForHalfLife(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r);
}
