#version 410 core
// BFECC, last pass: the forward step again, from phi_tilde. With the limiter on, the result is
// clamped to the range of the phi_n cells around the departure point, as MacCormack's is.
#include "01_advection/advect.glsl"

uniform sampler2D u_field;        // phi_n: the range of the limiter
uniform sampler2D u_compensated;  // phi_tilde
uniform sampler2D u_velocity;
uniform float u_h;
uniform bool u_limiter;
out float value;

void main() {
    vec2 from = backtrace(u_velocity, gl_FragCoord.xy, texelFetch(u_velocity, ivec2(gl_FragCoord.xy), 0).xy, u_h);
    vec4 v = sampleField(u_compensated, from);
    if (u_limiter) {
        vec4 lo, hi;
        cellRange(u_field, from, lo, hi);
        v = clamp(v, lo, hi);
    }
    value = v.r;
}
