#version 410 core
// The look (smoke_look.h): the picture of what runs, at the size of the viewport, every field
// read bilinearly so that a small grid drawn large is smooth, not blocky.
//   background  a vertical gradient, u_bottom to u_top
//   smoke       covers the background by alpha = 1 - exp(-u_opacity s); its colour, u_albedo
//               lit by the light that reached it (look_light.frag) and the ambient share
//   emission    the temperature's light: Planck's hue (lib/colormap.glsl) at the temperature the
//               simulated T stands for, u_ambientKelvin + (u_coreKelvin - u_ambientKelvin) T / T_core, and
//               the Stefan-Boltzmann power (K^4 - K_amb^4) / (K_core^4 - K_amb^4), times u_emission,
//               dimmed by the soot at the cell (exp(-u_darkening s)); and the fuel where it burns
//               (T above ignition), a faint blue. Added as light is to film: colour = 1 - (1 -
//               colour) exp(-E), which saturates to white where every channel is bright.
// Non-finite values show magenta, as lib/display.frag does.
#include "lib/colormap.glsl"
#include "lib/sampling.glsl"

uniform sampler2D u_smoke;
uniform sampler2D u_light;
uniform sampler2D u_temperature;
uniform sampler2D u_fuel;
uniform int u_hasSmoke, u_hasTemperature, u_hasFuel;
uniform vec3 u_bottom, u_top;   // the background
uniform vec3 u_albedo;          // the smoke's colour in full light
uniform float u_ambient;        // the share of light that reaches smoke in shadow
uniform float u_opacity;        // kappa of alpha = 1 - exp(-kappa s)
uniform float u_emission;       // the brightness of the core's light (0: no glow)
uniform float u_coreTemperature;  // T that is u_coreKelvin: temperature_display
uniform float u_ambientKelvin, u_coreKelvin;
uniform float u_darkening;      // soot_darkening
uniform float u_fuelGlow;       // the burning fuel's blue
uniform float u_ignition;
in vec2 v_uv;
out vec4 color;

float at(sampler2D field, int present) {
    if (present == 0) return 0.0;
    return sampleBilinear(field, v_uv * vec2(textureSize(field, 0))).r;
}

// [listing look-flame]
// The light hot gas gives at temperature T (above ambient, in the simulation's units).
vec3 flame(float T) {
    float t = max(T, 0.0) / u_coreTemperature;
    float kelvin = mix(u_ambientKelvin, u_coreKelvin, t);
    float k4 = pow(kelvin / u_coreKelvin, 4.0), a4 = pow(u_ambientKelvin / u_coreKelvin, 4.0);
    float power = (k4 - a4) / (1.0 - a4);  // Stefan-Boltzmann, relative to the core's
    return u_emission * power * planckChroma(kelvin, u_coreKelvin);
}
// [/listing]

void main() {
    float s = at(u_smoke, u_hasSmoke), light = u_hasSmoke == 1 ? at(u_light, 1) : 1.0;
    float T = at(u_temperature, u_hasTemperature), fuel = at(u_fuel, u_hasFuel);
    if (isnan(s) || isinf(s) || isnan(T) || isinf(T) || isnan(fuel) || isinf(fuel)) {
        color = vec4(1.0, 0.0, 1.0, 1.0);
        return;
    }
    vec3 c = mix(u_bottom, u_top, v_uv.y);
    float alpha = 1.0 - exp(-u_opacity * max(s, 0.0));
    c = mix(c, u_albedo * (u_ambient + (1.0 - u_ambient) * light), alpha);
    vec3 e = flame(T) * exp(-u_darkening * max(s, 0.0));
    // The fuel's blue where it burns: fading in over the last fifth below the ignition temperature.
    float burning = u_ignition > 0.0 ? smoothstep(0.8 * u_ignition, u_ignition, T) : 1.0;
    e += u_fuelGlow * max(fuel, 0.0) * burning * vec3(0.25, 0.45, 1.0);
    color = vec4(1.0 - (1.0 - c) * exp(-e), 1.0);
}
