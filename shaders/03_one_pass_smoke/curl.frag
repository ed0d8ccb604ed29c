#version 410 core
// The vorticity of the flow, w = dv/dx - du/dy, by central differences over two cells. Beyond a
// wall each difference reads the edge cell: the tangential component there is its own mirror
// image (chapter 02's free-slip rule), and only tangential components enter the curl.
#include "lib/sampling.glsl"

uniform sampler2D u_velocity;  // .xy in domain/s
uniform float u_cells;         // 1 / dx
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float dv = fetchClamped(u_velocity, c + ivec2(1, 0)).y - fetchClamped(u_velocity, c - ivec2(1, 0)).y;
    float du = fetchClamped(u_velocity, c + ivec2(0, 1)).x - fetchClamped(u_velocity, c - ivec2(0, 1)).x;
    value = 0.5 * u_cells * (dv - du);
}
