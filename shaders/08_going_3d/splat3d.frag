#version 410 core
// The 3D rasterizer splat, stage 3: one fragment per cell of a particle's square on one layer.
// It computes W3 from the 3D distance between the cell centre (gl_FragCoord.xy and the layer's
// z, in cells) and the particle, discards the cells beyond the support, and additive blending
// (GL_ONE, GL_ONE into the RGBA32F "splat") sums every particle's (W3, W3 u, W3 v, W3 w).
#include "08_going_3d/splat3d_kernel.glsl"

uniform float u_radius;
uniform int u_kernel;
flat in vec3 g_centre;
flat in vec3 g_velocity;
flat in float g_layerZ;
out vec4 sums;

void main() {
    vec3 cell = vec3(gl_FragCoord.xy, g_layerZ);
    float w = kernelW3d(u_kernel, distance(cell, g_centre), u_radius);
    if (w <= 0.0) discard;  // beyond the ball: adds nothing, and saves the blend
    sums = vec4(w, w * g_velocity);
}
