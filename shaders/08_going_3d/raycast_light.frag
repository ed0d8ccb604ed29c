#version 410 core
// "light volume (smoke)": once a picture, each cell's share of the light that reaches its centre
// through the smoke between it and the cube's exit towards the light, T_light = exp(-sigma sum
// rho h) over u_lightSteps midpoint steps of the chord from the centre to the exit. The view march
// (raycast_smoke.frag) then reads T_light trilinearly at each of its samples, one sample where a
// light march from every sample took u_lightSteps. A volume pass (gl/volume.h: one quad a layer)
// into an R32F field of the density's size. The CPU twin: lightVolume
// (chapters/08_going_3d/ray_caster_cpu.cpp).
#include "lib/volume.glsl"
#include "08_going_3d/raycast.glsl"

uniform int u_lightSteps;      // >= 1 (with none there are no shadows and no light volume)
uniform float u_sigma;         // absorption per unit density per domain unit
uniform vec3 u_towardsLight;   // unit
out vec4 value;

void main() {
    vec3 x = volumeCentre() / vec3(textureSize(u_volume, 0));  // the cell's centre, domain units
    float t0, t1;
    enterCube(x, u_towardsLight, t0, t1);
    // [listing light-volume]
    float h = (t1 - t0) / float(u_lightSteps), depth = 0.0;
    for (int j = 0; j < u_lightSteps; ++j) depth += max(densityAt(x + (t0 + (float(j) + 0.5) * h) * u_towardsLight), 0.0);
    value = vec4(exp(-u_sigma * depth * h), 0.0, 0.0, 0.0);
    // [/listing]
}
