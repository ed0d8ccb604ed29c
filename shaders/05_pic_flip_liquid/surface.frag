#version 410 core
// The surface display: the splatted density read between cell centres; where it passes the
// threshold the picture is liquid, shaded a little deeper where it is denser, with an edge
// smoothed over a tenth of the threshold so the surface is not a staircase of cells.
#include "lib/sampling.glsl"

uniform sampler2D u_grid;     // density in channel 0
uniform float u_threshold;    // in units of a uniform fill's density
uniform float u_densityMax;   // the density drawn deepest
in vec2 v_uv;
out vec4 color;

void main() {
    float rho = sampleBilinear(u_grid, v_uv * vec2(textureSize(u_grid, 0))).r;
    vec3 air = vec3(0.93, 0.95, 0.97);
    vec3 shallow = vec3(0.35, 0.62, 0.86), deep = vec3(0.05, 0.22, 0.48);
    float edge = smoothstep(0.95 * u_threshold, 1.05 * u_threshold, rho);
    float depth = clamp((rho - u_threshold) / max(u_densityMax - u_threshold, 1e-6), 0.0, 1.0);
    color = vec4(mix(air, mix(shallow, deep, depth), edge), 1.0);
}
