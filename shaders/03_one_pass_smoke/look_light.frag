#version 410 core
// The look's light (smoke_look.h): how much of the light reaches each smoke cell through the
// smoke between it and the domain's edge, towards the light. A march of u_steps equal steps from
// the cell's centre to the edge along u_toLight sums the optical depth tau = sigma int s dl
// (midpoint rule, the smoke read bilinearly), and the light let through is exp(-tau)
// (Beer-Lambert). Drawn on the smoke grid, once a picture.
#include "lib/sampling.glsl"

uniform sampler2D u_smoke;
uniform vec2 u_toLight;       // unit vector towards the light
uniform float u_absorption;   // sigma, per unit smoke density per domain length
uniform int u_steps;
out float light;

// [listing look-light]
void main() {
    vec2 cells = vec2(textureSize(u_smoke, 0));
    vec2 p = gl_FragCoord.xy;  // the cell's centre, in cells
    // The distance to the domain's edge along u_toLight, in cells: the nearer of the two walls it heads for.
    vec2 wall = vec2(u_toLight.x > 0.0 ? cells.x : 0.0, u_toLight.y > 0.0 ? cells.y : 0.0);
    vec2 reach = vec2(abs(u_toLight.x) > 1e-6 ? (wall.x - p.x) / u_toLight.x : 1e30,
                      abs(u_toLight.y) > 1e-6 ? (wall.y - p.y) / u_toLight.y : 1e30);
    float h = min(reach.x, reach.y) / float(u_steps);
    float depth = 0.0;  // int s dl, in smoke density x cells
    for (int k = 0; k < u_steps; ++k) depth += sampleBilinear(u_smoke, p + (float(k) + 0.5) * h * u_toLight).r;
    light = exp(-u_absorption * max(depth, 0.0) * h / cells.x);
}
// [/listing]
