#version 410 core
// The placeholder picture of the 3D smoke until the ray caster is wired: one z layer of a 3D
// field through a colormap (lib/colormap.glsl), as lib/display.frag shows a 2D field; non-finite
// values show magenta.
#include "lib/colormap.glsl"

uniform sampler3D u_field;
uniform int u_layer;
uniform int u_channel;
uniform float u_min;
uniform float u_max;
uniform int u_colormap;
in vec2 v_uv;
out vec4 color;

void main() {
    ivec3 size = textureSize(u_field, 0);
    ivec2 cell = min(ivec2(v_uv * vec2(size.xy)), size.xy - 1);
    vec4 texel = texelFetch(u_field, ivec3(cell, clamp(u_layer, 0, size.z - 1)), 0);
    float value = u_channel < 0 ? length(texel.xyz) : texel[u_channel];
    if (isnan(value) || isinf(value)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    color = vec4(colormap(u_colormap, (value - u_min) / (u_max - u_min)), 1.0);
}
