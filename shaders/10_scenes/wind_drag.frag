#version 410 core
// The wind effect's second pass (chapters/10_scenes/wind.h): the gas's velocity relaxed toward
// the wind's by windPush (wind_push.glsl, exercise 10.1). Writes the whole texel back: in the
// one-pass solver the velocity is the state (u, v, rho, 0), whose .zw this pass must keep.
#include "10_scenes/wind_push.glsl"

uniform sampler2D u_velocity;
uniform sampler2D u_wind;
uniform float u_drag;  // 1/s
uniform float u_dt;
out vec4 state;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    vec4 s = texelFetch(u_velocity, c, 0);
    s.xy = windPush(s.xy, texelFetch(u_wind, c, 0).xy, u_drag, u_dt);
    state = s;
}
