#version 410 core
// The 3D normalise pass (a full-volume pass, gl/volume.h): the splat sums (W3, W3 u,
// W3 v, W3 w) of a cell become the "grid" the later passes read, (u, v, w, density): the
// velocity the momentum over the weight where the weight is at least u_guard (chapter 04's
// guard in W3's units, going3d::weightGuard3d), none below it; the density m times the weight.
#include "lib/volume.glsl"

uniform sampler3D u_splat;
uniform float u_mass;   // m, every particle's
uniform float u_guard;
out vec4 grid;

void main() {
    vec4 sums = texelFetch(u_splat, volumeCell(), 0);
    vec3 velocity = sums.x >= u_guard ? sums.yzw / sums.x : vec3(0.0);
    grid = vec4(velocity, u_mass * sums.x);
}
