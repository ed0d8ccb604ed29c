#version 410 core
// Shows one channel of a field through a colormap; values outside [u_min, u_max] saturate and
// non-finite values show magenta, so a blow-up is visible at once.
#include "lib/colormap.glsl"

uniform sampler2D u_field;
uniform int u_channel;
uniform float u_min;
uniform float u_max;
uniform int u_colormap;
in vec2 v_uv;
out vec4 color;

void main() {
    ivec2 size = textureSize(u_field, 0);
    ivec2 cell = min(ivec2(v_uv * vec2(size)), size - 1);
    float value = texelFetch(u_field, cell, 0)[u_channel];
    if (isnan(value) || isinf(value)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    color = vec4(colormap(u_colormap, (value - u_min) / (u_max - u_min)), 1.0);
}
