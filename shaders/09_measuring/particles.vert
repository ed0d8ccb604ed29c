#version 430 core
// Chapter 09's displays of the SPH particles (wcsph.cpp's draw): each particle a point, coloured
// by its speed (u_mode 0) or by its density error |rho - rho0| / rho0 (u_mode 1), through the
// colormap from u_mapFrom to its top; or in the liquid's colours (u_mode 2, the surface: deeper
// where the particle is compressed, as chapter 05's surface is deeper where denser, which under
// the liquid's own weight is deeper down). The
// density is the last density pass's summation, read from the storage buffer at binding 9
// (sph.glsl's layout), one float a particle, in the order of the positions.
#include "lib/colormap.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
layout(std430, binding = 9) readonly buffer Density { float density[]; };
uniform int u_mode;          // 0 speed, 1 density error, 2 the liquid's colours
uniform float u_pointSize;   // pixels
uniform float u_valueMax;    // the speed (m/s) or the density error at the colormap's top (the surface: the deepest)
uniform float u_rho0;        // kg/m^3
uniform int u_colormap;
uniform float u_mapFrom;     // where a value of 0 sits on the colormap
out vec3 v_colour;

void main() {
    float error = density[gl_VertexID] / u_rho0 - 1.0;
    float value = u_mode == 0 ? length(velocity) : abs(error);
    vec3 shallow = vec3(0.35, 0.62, 0.86), deep = vec3(0.05, 0.22, 0.48);  // chapter 05's surface.frag
    v_colour = u_mode == 2 ? mix(shallow, deep, clamp(error / u_valueMax, 0.0, 1.0))
                           : colormap(u_colormap, mix(u_mapFrom, 1.0, clamp(value / u_valueMax, 0.0, 1.0)));
    gl_PointSize = u_pointSize;
    gl_Position = vec4(position * 2.0 - 1.0, 0.0, 1.0);
}
