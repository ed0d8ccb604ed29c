#version 410 core
// One semi-Lagrangian step of the whole field: the scheme itself, and the forward and the
// backward (u_h < 0) steps of MacCormack and BFECC.
#include "01_advection/advect.glsl"

uniform sampler2D u_field;
uniform sampler2D u_velocity;
uniform float u_h;  // dt / dx
out float value;

void main() {
    value = advect(u_field, u_velocity, ivec2(gl_FragCoord.xy), u_h).r;
}
