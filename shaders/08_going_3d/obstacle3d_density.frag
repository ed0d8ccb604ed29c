#version 410 core
// "obstacle density": rho_obstacle at every cell centre (chapter 07's obstacleDensity in 3D): half
// the rest density at the surface, all of it a splat radius l inside, growing deeper, so that its
// gradient in the forces pushes the liquid out. Redrawn only when the stone moved. Twin:
// obstacleDensity3d (obstacles_3d_cpu.h).
#include "lib/volume.glsl"
#include "08_going_3d/obstacle3d.glsl"

uniform float u_dx;
uniform float u_rho0;
uniform float u_radius;  // l, cells
out vec4 value;

void main() {
    float phi = sampleObstacles3(volumeCentre() * u_dx).phi;
    float l = u_radius * u_dx;
    value = vec4(max(u_rho0 * (l - phi) / (2.0 * l), 0.0), 0.0, 0.0, 0.0);
}
