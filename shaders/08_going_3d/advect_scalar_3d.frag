#version 410 core
// One semi-Lagrangian step of a passive scalar of the 3D smoke: the scalar read trilinearly at
// the RK2 backtrace's departure point through the new velocity (gas_3d.glsl), times keep =
// exp(-cooling dt) (the temperature's cooling, 1 for smoke: it rides here because this pass
// writes every cell anyway). Reads 17 texels: the velocity at the cell, eight at the midpoint,
// and the scalar's eight at the departure point.
#include "lib/volume.glsl"
#include "08_going_3d/gas_3d.glsl"

uniform sampler3D u_field;
uniform sampler3D u_state;  // .xyz: the velocity in domain/s
uniform float u_h;          // dt / dx
uniform float u_keep;       // exp(-cooling dt); 1 without cooling
out float value;

void main() {
    vec3 from = backtrace3(u_state, volumeCentre(), texelFetch(u_state, volumeCell(), 0).xyz, u_h);
    value = sampleVolume(u_field, from).r * u_keep;
}
