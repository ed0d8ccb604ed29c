#version 410 core
// The rasterizer splat, stage 1: each particle (position in domain units, velocity) goes to
// the geometry shader, its position now in cells.
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform float u_cells;  // n: cells across the unit square
out vec2 v_centre;      // cells
out vec2 v_velocity;

void main() {
    v_centre = position * u_cells;
    v_velocity = velocity;
}
