#version 410 core
// The blend pass (transform feedback, one vertex a particle): the grid's old and new velocity
// sampled at the particle and mixed with its own by the paper's PIC/FLIP rule
// (pic_flip_blend.glsl). The position passes through unchanged.
#include "01_advection/advect.glsl"
#include "05_pic_flip_liquid/pic_flip_blend.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform sampler2D u_grid;      // the splat's grid (density, u^n, v^n, weight)
uniform sampler2D u_velocity;  // u^{n+1}
uniform float u_cells;
uniform float u_r;
out vec2 newPosition;
out vec2 newVelocity;

void main() {
    vec2 cell = position * u_cells;
    vec2 before = sampleField(u_grid, cell).yz;
    vec2 after = sampleField(u_velocity, cell).xy;
    newPosition = position;
    newVelocity = picFlipBlend(velocity, before, after, u_r);
}
