#version 410 core
// The emitters that push (chapter 03's emit_velocity.frag in 3D): inside the ball of each emitter
// whose (u, v, w) is not zero, the velocity is held at (u, v, w); the density (.w) passes
// through. Positions in cells; reads 1 texel.
const int MAX_EMITTERS = 8;  // smoke_3d.h's kMaxEmitters3
#include "lib/volume.glsl"

uniform sampler3D u_state;
uniform int u_count;
uniform vec4 u_ball[MAX_EMITTERS];   // centre x, y, z and radius, in cells
uniform vec3 u_speed[MAX_EMITTERS];  // u, v, w in domain/s
out vec4 value;

void main() {
    vec3 p = volumeCentre();
    value = texelFetch(u_state, volumeCell(), 0);
    for (int e = 0; e < u_count; ++e)
        if (u_speed[e] != vec3(0.0) && distance(p, u_ball[e].xyz) <= u_ball[e].w) value.xyz = u_speed[e];
}
