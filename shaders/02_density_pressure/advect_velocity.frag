#version 410 core
// The velocity carried by itself for one step: chapter 01's semi-Lagrangian step (RK2
// backtrace, bilinear sample, shaders/01_advection/advect.glsl) on both components. Also the
// forward (u_h > 0) and backward (u_h < 0) steps of MacCormack.
#include "01_advection/advect.glsl"

uniform sampler2D u_field;     // what is carried (the velocity, or MacCormack's forward step)
uniform sampler2D u_velocity;  // the velocity that carries it: u^n
uniform float u_h;             // dt / dx
out vec2 value;

void main() {
    value = advect(u_field, u_velocity, ivec2(gl_FragCoord.xy), u_h).xy;
}
