#version 410 core
// The particles display: each particle a point, coloured by its speed through the part of the
// colormap from u_mapFrom to its top (the bright part: the points lie on a near-black background).
#include "lib/colormap.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform float u_pointSize;   // pixels
uniform float u_speedMax;    // the speed at the top of the colormap
uniform int u_colormap;
uniform float u_mapFrom;     // where a particle at rest sits on the colormap
out vec3 v_colour;

void main() {
    v_colour = colormap(u_colormap, mix(u_mapFrom, 1.0, clamp(length(velocity) / u_speedMax, 0.0, 1.0)));
    gl_PointSize = u_pointSize;
    gl_Position = vec4(position * 2.0 - 1.0, 0.0, 1.0);
}
