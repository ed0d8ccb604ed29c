#version 410 core
// The fire picture: the flame's light, the temperature through the black-body map, seen
// through the soot in front of it: colour = blackbody(T / T_max) a + grey (1 - a), where
// a = exp(-darkening s) is how much light the smoke s lets through (Beer-Lambert) and grey the
// colour of lit soot. Non-finite values show magenta, as lib/display.frag does.
#include "lib/colormap.glsl"

uniform sampler2D u_temperature;
uniform sampler2D u_smoke;
uniform float u_max;        // temperature_display
uniform float u_darkening;  // soot_darkening
in vec2 v_uv;
out vec4 color;

void main() {
    ivec2 size = textureSize(u_temperature, 0);
    ivec2 cell = min(ivec2(v_uv * vec2(size)), size - 1);
    float t = texelFetch(u_temperature, cell, 0).r, s = texelFetch(u_smoke, cell, 0).r;
    if (isnan(t) || isinf(t) || isnan(s) || isinf(s)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    float through = exp(-u_darkening * max(s, 0.0));
    color = vec4(blackbody(t / u_max) * through + vec3(0.25) * (1.0 - through), 1.0);
}
