#version 410 core
// The 3D grid-to-particle transfer (transform feedback, one vertex a particle): chapter 05's
// blend pass in 3D. The grid's velocity before the forces (u^n, the 3D splat's "grid") and
// after them (u^{n+1}) sampled trilinearly at the particle, then the paper's PIC/FLIP rule:
//   u_p <- r u^{n+1}(x_p) + (1 - r) (u_p + u^{n+1}(x_p) - u^n(x_p))
// r the PIC share (1 pure PIC, 0 pure FLIP; 0.5 the paper's 3D liquid). The position passes
// through unchanged.
#include "08_going_3d/sample_volume.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform sampler3D u_grid;      // the splat's grid: (u^n, v^n, w^n, density)
uniform sampler3D u_velocity;  // u^{n+1} in .xyz
uniform float u_cells;         // n
uniform float u_r;
out vec3 newPosition;
out vec3 newVelocity;

void main() {
    vec3 cell = position * u_cells;
    vec3 before = sampleVolume(u_grid, cell).xyz;
    vec3 after = sampleVolume(u_velocity, cell).xyz;
    vec3 pic = after;
    vec3 flip = velocity + (after - before);
    newPosition = position;
    newVelocity = u_r * pic + (1.0 - u_r) * flip;
}
