#version 410 core
// The chapter's pass: every texel of the target gets one diffusion step of its cell.
#include "lib/sampling.glsl"
#include "00_hello_grid/diffusion_stencil.glsl"

uniform sampler2D u_field;
uniform float u_alpha;
out float value;

void main() {
    value = diffuse(u_field, ivec2(gl_FragCoord.xy), u_alpha);
}
