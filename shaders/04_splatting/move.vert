#version 410 core
// The move pass (transform feedback, one vertex a particle): one step along chapter 01's
// velocity texture by the midpoint rule, positions in domain units. The new velocity is the
// one the particle moved with, the velocity at the midpoint (move-cpu in splatting_cpu.cpp).
#include "01_advection/advect.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform sampler2D u_velocity;
uniform float u_h;      // dt / dx
uniform float u_cells;  // n
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    vec2 cell = position * u_cells;
    vec2 mid = cell + 0.5 * u_h * sampleField(u_velocity, cell).xy;
    newVelocity = sampleField(u_velocity, mid).xy;
    newPosition = (cell + u_h * newVelocity) / u_cells;
}
