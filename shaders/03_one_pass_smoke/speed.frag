#version 410 core
// Shows the speed |(u, v)| of a velocity field (.xy) through a colormap, as lib/display.frag
// shows one channel (u_channel is not read); non-finite values show magenta.
#include "lib/colormap.glsl"

uniform sampler2D u_field;
uniform float u_min;
uniform float u_max;
uniform int u_colormap;
in vec2 v_uv;
out vec4 color;

void main() {
    ivec2 size = textureSize(u_field, 0);
    ivec2 cell = min(ivec2(v_uv * vec2(size)), size - 1);
    float value = length(texelFetch(u_field, cell, 0).xy);
    if (isnan(value) || isinf(value)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    color = vec4(colormap(u_colormap, (value - u_min) / (u_max - u_min)), 1.0);
}
