#version 410 core
// Viscosity, one explicit step: u = u + alpha lap(u) with alpha = nu dt / dx^2 (stable for
// alpha <= 1/4, the viscous dt limit) and the five-point Laplacian, the velocity mirrored
// beyond the walls (free slip: no tangential stress at a wall).
#include "02_density_pressure/gas.glsl"

uniform sampler2D u_velocity;
uniform float u_alpha;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec2 u = velocityAt(u_velocity, c);
    vec2 sum = velocityAt(u_velocity, c + EAST) + velocityAt(u_velocity, c + WEST) + velocityAt(u_velocity, c + NORTH) +
               velocityAt(u_velocity, c + SOUTH);
    value = u + u_alpha * (sum - 4.0 * u);
}
