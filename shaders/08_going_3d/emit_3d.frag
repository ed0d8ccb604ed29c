#version 410 core
// The sources of a passive scalar of the 3D smoke (smoke, temperature): q <- q keep + dt sum_e
// rate_e coverage_e, keep = exp(-cooling dt) (temperature; 1 for smoke). Each emitter is a ball
// that adds its rate per second over its volume, its rim a one-cell linear ramp in the distance
// (chapter 03's emitterCoverage in 3D), so a step adds about rate dt 4/3 pi R^3. Reads 1 texel.
const int MAX_EMITTERS = 8;  // smoke_3d.h's kMaxEmitters3
#include "lib/volume.glsl"

uniform sampler3D u_field;
uniform vec4 u_emitters[MAX_EMITTERS];  // centre x, y, z and radius, in cells
uniform float u_rates[MAX_EMITTERS];    // per second
uniform int u_count;
uniform float u_dt;
uniform float u_keep;
out float value;

void main() {
    vec3 p = volumeCentre();
    float q = texelFetch(u_field, volumeCell(), 0).r * u_keep;
    for (int e = 0; e < u_count; ++e)
        q += u_dt * u_rates[e] * clamp(u_emitters[e].w - length(p - u_emitters[e].xyz) + 0.5, 0.0, 1.0);
    value = q;
}
