#version 410 core
// "light volume (smoke)" by the march (light_volume = march; the sweep, raycast_light_sweep.frag,
// is the default): once a picture, each cell's share of the light that reaches its centre
// through the smoke between it and the cube's exit towards the light, T_light = exp(-sigma sum
// rho h) over u_lightSteps midpoint steps of the chord from the centre to the exit. The view march
// (raycast_smoke.frag) then reads T_light trilinearly at each of its samples, one sample where a
// light march from every sample took u_lightSteps. A volume pass (gl/volume.h: one quad a layer)
// into an RG32F field of the density's size and axes: (T_light, the density at the cell), so
// that the view march reads both in one trilinear sample. The CPU twin: lightMarch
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
    // [/listing]
    value = vec4(exp(-u_sigma * depth * h), texelFetch(u_volume, volumeCell(), 0)[u_channel], 0.0, 0.0);
}
