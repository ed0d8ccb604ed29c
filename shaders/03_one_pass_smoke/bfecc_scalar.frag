#version 410 core
// BFECC's last pass for a scalar on the smoke grid: the forward step again, from phi_tilde
// (chapter 01's 01_advection/bfecc_compensate.frag made it), clamped with the limiter on.
#include "03_one_pass_smoke/advect_scalar.glsl"

uniform sampler2D u_field;        // phi_n: the range of the limiter
uniform sampler2D u_compensated;  // phi_tilde
uniform sampler2D u_velocity;
uniform float u_h;
uniform bool u_limiter;
out float value;

void main() {
    vec2 from = departure(u_velocity, gl_FragCoord.xy, u_h);
    vec4 v = sampleField(u_compensated, from);
    if (u_limiter) {
        vec4 lo, hi;
        cellRange(u_field, from, lo, hi);
        v = clamp(v, lo, hi);
    }
    value = v.r;
}
