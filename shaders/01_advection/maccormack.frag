#version 410 core
// MacCormack's last pass: phi_n, the forward step phi_hat and its backward step phi_back
// become the corrected, limited phi_(n+1).
#include "01_advection/advect.glsl"
#include "01_advection/maccormack.glsl"

uniform sampler2D u_field;     // phi_n
uniform sampler2D u_forward;   // phi_hat
uniform sampler2D u_backward;  // phi_back
uniform sampler2D u_velocity;
uniform float u_h;
uniform bool u_limiter;
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 lo = vec4(0.0), hi = vec4(0.0);
    if (u_limiter) cellRange(u_field, backtrace(u_velocity, gl_FragCoord.xy, texelFetch(u_velocity, c, 0).xy, u_h), lo, hi);
    value = maccormack(texelFetch(u_field, c, 0), texelFetch(u_forward, c, 0), texelFetch(u_backward, c, 0),
                       lo, hi, u_limiter).r;
}
