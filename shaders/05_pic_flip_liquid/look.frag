#version 410 core
// The liquid's look (display = look), drawn per pixel into the window or the PNG:
//   surface  the liquid is where the smoothed density (look_blur.frag, display-only) is at or
//            above u_threshold, its edge antialiased over the pixel the density crosses it in;
//   normal   the smoothed density read as a height field RELIEF cells high at the threshold:
//            n = normalize(-RELIEF grad(rho) / threshold, 1), so it tilts outward at the
//            surface (the density falls outward) and faces the viewer inside;
//   shading  an ambient share, a Lambert term n . l and a Blinn-Phong specular (n . h)^SHININESS
//            for a light l, the viewer along +z;
//   tint     shallow to deep blue by the depth below the surface (look_depth.frag) over
//            u_depthCells, or slow to fast by the speed over u_speedMax;
//   foam     white where the liquid is fast (smoothstep from u_foamSpeed to twice it) and spray
//            where the surface leaves particles out: outside the smoothed surface, where the raw
//            splat stands above the smoothed one by a tenth of one particle's peak density
//            (m W(0)), fully at three tenths: a drop or a lone particle, which the blur flattens
//            (the foot of the bulk's surface, which the blur fills, never does). No spray with
//            look_blur = 0.
// The background is a dark slate gradient, against which the blue and the foam both stand out.
#include "lib/sampling.glsl"

uniform sampler2D u_surface;   // (rho smoothed, its gradient per cell, depth in cells), n x n, filtered
uniform sampler2D u_smoothed;  // (rho, rho |u|) smoothed, n x n, filtered: the speed
uniform sampler2D u_grid;      // the splat's grid (raw rho in channel 0)
uniform float u_threshold;     // surface_threshold
uniform vec3 u_light;          // unit vector toward the light
uniform int u_tint;            // 0 depth, 1 speed
uniform float u_depthCells;    // the depth drawn deepest
uniform float u_speedMax;      // the speed drawn deepest (display_max)
uniform float u_foam;          // foam's strength, 0 none
uniform float u_foamSpeed;     // domain/s where foam begins
uniform float u_particlePeak;  // one isolated particle's density at its centre, m W(0)
in vec2 v_uv;
out vec4 color;

const float RELIEF = 6.0;
const float SHININESS = 48.0;

void main() {
    // The look's fields by the texture unit's bilinear filter (a picture, not a value any test
    // compares: the filter's 8-bit weights on a real GPU do not matter here); the raw splat exactly.
    vec4 s = texture(u_surface, v_uv);
    vec3 background = mix(vec3(0.06, 0.07, 0.09), vec3(0.17, 0.19, 0.23), v_uv.y);
    // Air far from any particle (the blur reaches past the splat, so the raw splat is empty
    // wherever the smoothed density is): the background alone, the rest not worked out. Most of
    // a picture is air, and a software renderer pays for every pixel it shades.
    if (s.r <= 1e-4 * u_threshold) {
        color = vec4(background, 1.0);
        return;
    }
    vec2 m = texture(u_smoothed, v_uv).rg;
    float rho = s.r, speed = m.g / max(m.r, 1e-6);
    vec2 grad = s.gb;
    // [listing look-shading]
    vec3 n = normalize(vec3(-RELIEF * grad / u_threshold, 1.0));
    float diffuse = max(dot(n, u_light), 0.0);
    float specular = pow(max(dot(n, normalize(u_light + vec3(0.0, 0.0, 1.0))), 0.0), SHININESS);

    float t = u_tint == 0 ? clamp(s.a / max(u_depthCells, 1e-6), 0.0, 1.0) : clamp(speed / max(u_speedMax, 1e-6), 0.0, 1.0);
    vec3 shallow = vec3(0.28, 0.66, 0.90), deep = vec3(0.04, 0.22, 0.52);
    vec3 water = mix(shallow, deep, sqrt(t)) * (0.3 + 0.7 * diffuse) + vec3(0.55) * specular;
    water = mix(water, vec3(0.93, 0.96, 0.98), u_foam * smoothstep(u_foamSpeed, 2.0 * u_foamSpeed, speed));

    float inside = clamp((rho - u_threshold) / max(fwidth(rho), 1e-6) + 0.5, 0.0, 1.0);
    float raw = sampleBilinear(u_grid, v_uv * vec2(textureSize(u_grid, 0))).r;
    float spray = u_foam * (1.0 - inside) * smoothstep(0.1 * u_particlePeak, 0.3 * u_particlePeak, raw - rho);
    vec3 c = mix(mix(background, water, inside), vec3(0.85, 0.9, 0.94), spray);
    // [/listing]
    color = vec4(c, 1.0);
}
