#version 410 core
// Exercise 05.1's check pass (exercises/05_pic_flip_liquid/checks.cpp): picFlipBlend() for every
// texel of two input textures, one particle a texel. Not part of the exercise: nothing to edit here.
#include "05_pic_flip_liquid/pic_flip_blend.glsl"
uniform sampler2D u_particle;  // (up.x, up.y, oldGrid.x, oldGrid.y)
uniform sampler2D u_grid;      // (newGrid.x, newGrid.y, r, 0)
out vec2 blended;
void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(u_particle, c, 0);
    vec4 b = texelFetch(u_grid, c, 0);
    blended = picFlipBlend(a.xy, a.zw, b.xy, b.z);
}
