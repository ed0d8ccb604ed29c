#version 410 core
// MacCormack's correction of the velocity (chapter 01's maccormack.glsl, on two components).
#include "01_advection/advect.glsl"
#include "01_advection/maccormack.glsl"

uniform sampler2D u_field;     // u^n: what was carried, and what carries it
uniform sampler2D u_forward;   // its forward step
uniform sampler2D u_backward;  // the forward step carried back
uniform float u_h;
uniform bool u_limiter;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 lo = vec4(0.0), hi = vec4(0.0);
    vec4 here = texelFetch(u_field, c, 0);  // u^n here: the backtrace's start and MacCormack's phi_n
    if (u_limiter) cellRange(u_field, backtrace(u_field, gl_FragCoord.xy, here.xy, u_h), lo, hi);
    value = maccormack(here, texelFetch(u_forward, c, 0), texelFetch(u_backward, c, 0),
                       lo, hi, u_limiter).xy;
}
