#version 410 core
// Exercise 07.1's check pass (exercises/07_obstacles/checks.cpp): boxDistance() at every point
// the check uploads, one point a texel. Not part of the exercise: nothing to edit here.
#include "07_obstacles/box_sdf.glsl"
uniform sampler2D u_points;  // (x, y, 0, 0): where to evaluate, relative to the box's centre
uniform vec2 u_half_size;
out vec4 distance;  // (phi, d phi/dx, d phi/dy, 0)
void main() {
    vec2 p = texelFetch(u_points, ivec2(gl_FragCoord.xy), 0).xy;
    distance = vec4(boxDistance(p, u_half_size), 0.0);
}
