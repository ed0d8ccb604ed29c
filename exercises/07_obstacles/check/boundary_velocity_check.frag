#version 410 core
// Exercise 07.2's check pass (exercises/07_obstacles/checks.cpp): boundaryVelocity() for every
// case the check uploads, one case a texel. Not part of the exercise: nothing to edit here.
#include "07_obstacles/boundary_velocity.glsl"
uniform sampler2D u_velocities;  // (u, obstacle velocity): the fluid's in .xy, the obstacle's in .zw
uniform sampler2D u_normals;     // (n, 0, 0): a unit vector
out vec2 velocity;
void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 both = texelFetch(u_velocities, c, 0);
    velocity = boundaryVelocity(both.xy, both.zw, texelFetch(u_normals, c, 0).xy);
}
