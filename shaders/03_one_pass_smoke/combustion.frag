#version 410 core
// The combustion pass, one draw per field it changes (fuel, temperature, smoke), each reading
// the fields as they were before the pass: target + gain burned, with gain -1 for the fuel,
// heat_per_fuel for the temperature and soot_per_fuel for the smoke.
#include "03_one_pass_smoke/combustion.glsl"

uniform sampler2D u_fuel;
uniform sampler2D u_temperature;
uniform sampler2D u_target;
uniform float u_fraction;  // 1 - exp(-burn_rate dt)
uniform float u_ignition;
uniform float u_gain;
out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float b = burned(texelFetch(u_fuel, c, 0).r, texelFetch(u_temperature, c, 0).r, u_fraction, u_ignition);
    value = texelFetch(u_target, c, 0).r + u_gain * b;
}
