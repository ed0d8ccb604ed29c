#version 410 core
// lib/display.frag's picture of one channel of a field through a colormap (values outside
// [u_min, u_max] saturate, non-finite values show magenta), with a choice of how the field is
// read between its cells: u_smooth = 0 shows each cell as one flat colour, the texel as it is
// (a picture of cells, for the diagnostic views); u_smooth = 1 reads the value bilinearly between
// the four nearest cell centres before colouring it, so that a picture many pixels a cell is
// drawn at its size rather than enlarged into blocks (the parameter display_filter = smooth).
#include "lib/colormap.glsl"

uniform sampler2D u_field;
uniform int u_channel;
uniform float u_min;
uniform float u_max;
uniform int u_colormap;
uniform int u_smooth;
in vec2 v_uv;
out vec4 color;

float valueAt(ivec2 cell, ivec2 size) { return texelFetch(u_field, clamp(cell, ivec2(0), size - 1), 0)[u_channel]; }

void main() {
    ivec2 size = textureSize(u_field, 0);
    float value;
    if (u_smooth == 0) {
        value = valueAt(min(ivec2(v_uv * vec2(size)), size - 1), size);
    } else {
        // Cell centres sit at half-integers: p is the position in cells from the first centre.
        vec2 p = v_uv * vec2(size) - 0.5;
        ivec2 c = ivec2(floor(p));
        vec2 f = p - vec2(c);
        float bottom = mix(valueAt(c, size), valueAt(c + ivec2(1, 0), size), f.x);
        float top = mix(valueAt(c + ivec2(0, 1), size), valueAt(c + ivec2(1, 1), size), f.x);
        value = mix(bottom, top, f.y);
    }
    if (isnan(value) || isinf(value)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    color = vec4(colormap(u_colormap, (value - u_min) / (u_max - u_min)), 1.0);
}
