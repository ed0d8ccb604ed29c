#version 410 core
// The obstacles over the picture (blended), in both fluids: each shaded by its normal, a dark
// line on phi = 0 about LINE pixels wide whatever the window's size, and, over a liquid, the
// contact line: the outline drawn light and wider where the liquid touches the obstacle.
//   normal   grad phi (the field's, analytic or differenced) tilts the normal outward in a rim
//            BEVEL cells wide, n = normalize(TILT s grad phi / |grad phi|, 1) with s from 1 on
//            phi = 0 to 0 BEVEL cells in: a stone rounded at its edge, lit by LIGHT (from the
//            upper left, 45 degrees above the picture, as the liquid's look by default) with an
//            ambient share and a Lambert term.
//   contact  where the liquid's density (u_liquid, channel 0) CONTACT cells outside along
//            grad phi is at or above u_threshold.
// phi and its gradient between cell centres bilinearly.
#include "lib/sampling.glsl"

in vec2 v_uv;
uniform sampler2D u_obstacle;  // (phi, grad phi, rho_obstacle)
uniform float u_pixel;         // one pixel of the viewport in domain units
uniform int u_hasLiquid;       // 1: u_liquid and u_threshold are the liquid's
uniform sampler2D u_liquid;    // the liquid's density (the look's smoothed one, or the splat's) in channel 0
uniform float u_threshold;
out vec4 colour;

const float LINE = 1.5;
const float BEVEL = 3.0, TILT = 1.5, CONTACT = 1.5;
const vec3 LIGHT = vec3(-0.5, 0.5, 0.70710678);

void main() {
    vec2 size = vec2(textureSize(u_obstacle, 0));
    vec4 o = sampleBilinear(u_obstacle, v_uv * size);
    float phi = o.r, cell = 1.0 / size.x;
    vec2 outward = length(o.gb) > 1e-6 ? normalize(o.gb) : vec2(0.0);
    float rim = clamp(1.0 + phi / (BEVEL * cell), 0.0, 1.0);
    vec3 n = normalize(vec3(TILT * rim * outward, 1.0));
    vec3 stone = vec3(0.60, 0.57, 0.52) * (0.35 + 0.75 * max(dot(n, LIGHT), 0.0));
    vec4 fill = phi < 0.0 ? vec4(stone, 1.0) : vec4(0.0);

    bool contact = false;
    if (u_hasLiquid == 1) {
        vec2 beside = v_uv * vec2(textureSize(u_liquid, 0)) + (CONTACT - phi / cell) * outward * vec2(textureSize(u_liquid, 0)) / size;
        contact = sampleBilinear(u_liquid, beside).r >= u_threshold;
    }
    float width = contact ? 2.0 * LINE : LINE;
    float line = 1.0 - smoothstep(0.5 * width, width, abs(phi) / u_pixel);
    colour = mix(fill, contact ? vec4(0.88, 0.96, 1.0, 1.0) : vec4(0.1, 0.1, 0.1, 1.0), line);
}
