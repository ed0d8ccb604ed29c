#version 410 core
// The 3D rasterizer splat, stage 1: each particle (position in domain units, velocity) goes to
// the geometry shader with its position in cells.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform float u_cells;  // n: cells along each side of the unit cube
out vec3 v_centre;      // cells
out vec3 v_velocity;

void main() {
    v_centre = position * u_cells;
    v_velocity = velocity;
}
