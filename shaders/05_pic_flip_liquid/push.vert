#version 410 core
// The mouse (transform feedback): chapter 04's push (the particles under the brush move with
// it, (1 - (d/R)^2)^2 of its motion, and take its velocity), kept inside the box like the move.
#include "05_pic_flip_liquid/move_particle.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform vec2 u_brush;   // domain units
uniform vec2 u_motion;  // domain units since the last frame
uniform float u_brushRadius;
uniform float u_dt;
uniform float u_cells;
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    float q = min(1.0, dot(position - u_brush, position - u_brush) / (u_brushRadius * u_brushRadius));
    float share = (1.0 - q) * (1.0 - q);
    newPosition = clampToDomain(position + share * u_motion, u_cells);
    newVelocity = mix(velocity, u_motion / u_dt, share);
}
