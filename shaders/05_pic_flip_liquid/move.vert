#version 410 core
// The move pass (transform feedback, one vertex a particle): moveParticle (move_particle.glsl)
// through u^{n+1}, clamped inside the box at every stage. The velocity is the blend's, unchanged.
#include "05_pic_flip_liquid/move_particle.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform sampler2D u_velocity;  // u^{n+1}
uniform float u_dt;
uniform float u_cells;
uniform int u_integrator;      // 0 rk2, 1 euler
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    newPosition = moveParticle(u_velocity, position, u_dt, u_cells, u_integrator);
    newVelocity = velocity;
}
