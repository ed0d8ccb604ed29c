#version 410 core
// Exercise 02.3's check pass (exercises/02_density_pressure/checks.cpp): acousticEdge() of the
// number of dimensions each texel of u_inputs holds. Not part of the exercise: nothing to edit here.
#include "02_density_pressure/acoustic_edge.glsl"
uniform sampler2D u_inputs;
out float edge;
void main() {
    edge = acousticEdge(int(texelFetch(u_inputs, ivec2(gl_FragCoord.xy), 0).r + 0.5));
}
