#version 410 core
// The passive particles' move (transform feedback, one vertex a particle): the midpoint rule
// (RK2) through the trilinear velocity of the state, clamped after each stage to the box less
// WALL_GAP cells (smoke_3d.h's kWallGap3: the outer cell centres). Positions in domain units; the
// velocity written back is the one the particle moved with (the midpoint's).
#include "08_going_3d/gas_3d.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform sampler3D u_state;  // .xyz: the velocity in domain/s
uniform float u_dt;
uniform float u_cells;
out vec3 newPosition;
out vec3 newVelocity;

vec3 clampToBox(vec3 x) {
    float gap = WALL_GAP / u_cells;
    return clamp(x, vec3(gap), vec3(1.0 - gap));
}

vec3 velocityAt(vec3 x) {
    return sampleVolume(u_state, x * u_cells).xyz;
}

void main() {
    vec3 mid = clampToBox(position + 0.5 * u_dt * velocityAt(position));
    newVelocity = velocityAt(mid);
    newPosition = clampToBox(position + u_dt * newVelocity);
}
