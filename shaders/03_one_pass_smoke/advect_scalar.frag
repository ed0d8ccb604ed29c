#version 410 core
// One semi-Lagrangian step of a scalar on the smoke grid: the scheme itself, and MacCormack's
// and BFECC's forward and backward (u_h < 0) steps.
#include "03_one_pass_smoke/advect_scalar.glsl"

uniform sampler2D u_field;
uniform sampler2D u_velocity;  // .xy: (u, v) in domain/s on the velocity grid
uniform float u_h;             // dt / dx_smoke
out float value;

void main() {
    value = sampleField(u_field, departure(u_velocity, gl_FragCoord.xy, u_h)).r;
}
