#version 410 core
// Buoyancy in 3D (Fedkiw, Stam & Jensen 2001, as chapter 03): v += dt (beta T - alpha s), y up.
// The smoke and temperature share the velocity's grid in 3D, so each is read at the cell itself:
// 3 texels a cell. Writes the whole state texel back, its density (.w) unchanged.
#include "lib/volume.glsl"

uniform sampler3D u_state;
uniform sampler3D u_smoke;
uniform sampler3D u_temperature;
uniform float u_dt;
uniform float u_alpha;
uniform float u_beta;
out vec4 value;

void main() {
    ivec3 c = volumeCell();
    vec4 s = texelFetch(u_state, c, 0);
    s.y += u_dt * (u_beta * texelFetch(u_temperature, c, 0).r - u_alpha * texelFetch(u_smoke, c, 0).r);
    value = s;
}
