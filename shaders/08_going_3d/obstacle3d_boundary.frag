#version 410 core
// "obstacle boundary" on u^{n+1} (chapter 07's liquid boundary in 3D; twin liquidBoundary3d):
// inside an obstacle (phi < 0) the obstacle's velocity; in the band 0 <= phi < dx the normal part
// relative to the obstacle removed, (u - u_o) . n = 0 (free slip); elsewhere u unchanged. The
// distance is the shapes' own, evaluated at the cell centre: one texel read.
#include "lib/volume.glsl"
#include "08_going_3d/obstacle3d.glsl"

uniform sampler3D u_velocity;  // u^{n+1} in .xyz
uniform float u_dx;
out vec4 value;

void main() {
    vec4 u = texelFetch(u_velocity, volumeCell(), 0);
    ObstacleSample3 s = sampleObstacles3(volumeCentre() * u_dx);
    if (s.phi < 0.0) {
        u.xyz = s.velocity;
    } else if (s.phi < u_dx) {
        float g = length(s.gradient);
        if (g > 0.0) {
            vec3 n = s.gradient / g;
            u.xyz -= dot(u.xyz - s.velocity, n) * n;
        }
    }
    value = u;
}
