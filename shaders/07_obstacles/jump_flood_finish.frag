#version 410 core
// phi from the seeds the flood found, as obstacles_cpu.h's exactDistance computes it: in a fluid
// cell the distance to the nearest solid cell's centre less half a cell, in a solid one minus the
// distance to the nearest fluid cell's centre less half a cell. Domain units.
uniform sampler2D u_seeds;
uniform sampler2D u_mask;
uniform float u_dx;
out float phi;

const float NONE = -1.0;
const float FAR = 2.0;  // no cell of the other kind anywhere: beyond any distance in the unit square

float distanceTo(vec2 seed, ivec2 c) {
    if (seed.x == NONE) return FAR;
    ivec2 d = ivec2(seed) - c;
    return (sqrt(float(d.x * d.x + d.y * d.y)) - 0.5) * u_dx;
}

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 s = texelFetch(u_seeds, c, 0);
    bool solid = texelFetch(u_mask, c, 0).r > 0.5;
    phi = solid ? -distanceTo(s.zw, c) : distanceTo(s.xy, c);
}
