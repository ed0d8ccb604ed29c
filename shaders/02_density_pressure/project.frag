#version 410 core
// The end of the projection: u = u - G phi (central differences, phi mirrored), whose D is
// the divergence minus L phi: zero once phi solves L phi = D u.
#include "02_density_pressure/gas.glsl"

uniform sampler2D u_velocity;
uniform sampler2D u_phi;
uniform float u_dx;
out vec2 value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float pe = scalarAt(u_phi, c + EAST), pw = scalarAt(u_phi, c + WEST);
    float pn = scalarAt(u_phi, c + NORTH), ps = scalarAt(u_phi, c + SOUTH);
    value = texelFetch(u_velocity, c, 0).xy - vec2(pe - pw, pn - ps) / (2.0 * u_dx);
}
