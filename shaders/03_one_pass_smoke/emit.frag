#version 410 core
// The sources of a passive scalar on the smoke grid: q <- q keep + dt sum_e rate_e coverage_e,
// with keep = exp(-decay dt) (temperature's cooling; 1 for smoke and fuel). Each emitter adds
// its rate per second on its disk, so a step adds rate dt pi R^2 of the scalar.
#include "03_one_pass_smoke/emitter.glsl"

const int kMaxEmitters = 8;  // smoke_effects.cpp says so too
uniform sampler2D u_field;
uniform vec4 u_emitters[kMaxEmitters];  // centre x, y and radius in cells of this grid, rate per second
uniform int u_count;
uniform float u_dt;
uniform float u_keep;
out float value;

void main() {
    vec2 p = gl_FragCoord.xy;
    float q = texelFetch(u_field, ivec2(p), 0).r * u_keep;
    for (int e = 0; e < u_count; ++e)
        q += u_dt * u_emitters[e].w * emitterCoverage(p, u_emitters[e].xy, u_emitters[e].z);
    value = q;
}
