#version 410 core
// One Jacobi iteration of the projection (jacobi.glsl).
#include "02_density_pressure/jacobi.glsl"

uniform sampler2D u_phi;
uniform sampler2D u_divergence;
uniform float u_dx;
out float value;

void main() {
    value = jacobiStep(u_phi, u_divergence, ivec2(gl_FragCoord.xy), u_dx);
}
