#version 410 core
// The obstacles over the picture (blended): a grey fill inside and a dark line on phi = 0,
// about LINE pixels wide whatever the window's size. phi between cell centres bilinearly.
#include "lib/sampling.glsl"

in vec2 v_uv;
uniform sampler2D u_obstacle;  // (phi, grad phi, rho_obstacle)
uniform float u_pixel;         // one pixel of the viewport in domain units
out vec4 colour;

const float LINE = 1.5;

void main() {
    float phi = sampleBilinear(u_obstacle, v_uv * vec2(textureSize(u_obstacle, 0))).r;
    float line = 1.0 - smoothstep(0.5 * LINE, LINE, abs(phi) / u_pixel);
    vec4 fill = phi < 0.0 ? vec4(0.55, 0.55, 0.55, 0.85) : vec4(0.0);
    colour = mix(fill, vec4(0.1, 0.1, 0.1, 1.0), line);
}
