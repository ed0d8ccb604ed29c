#version 410 core
// The pressure pushes the gas: u = u - dt grad(P) / rho (equation_of_state.glsl).
#include "02_density_pressure/equation_of_state.glsl"

uniform sampler2D u_velocity;
uniform sampler2D u_pressure;
uniform sampler2D u_density;
uniform float u_dt;
uniform float u_dx;
uniform float u_rho0;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float rho = texelFetch(u_density, c, 0).r;
    value = texelFetch(u_velocity, c, 0).xy + u_dt * pressureAcceleration(u_pressure, c, rho, u_rho0, u_dx);
}
