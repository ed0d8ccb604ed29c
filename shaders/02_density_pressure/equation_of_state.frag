#version 410 core
// The pressure of every cell from its density (equation_of_state.glsl).
#include "02_density_pressure/equation_of_state.glsl"

uniform sampler2D u_density;
uniform float u_k;
uniform float u_rho0;
uniform int u_gamma;
uniform bool u_clamp;
out float value;

void main() {
    value = pressureOf(texelFetch(u_density, ivec2(gl_FragCoord.xy), 0).r, u_k, u_rho0, u_gamma, u_clamp);
}
