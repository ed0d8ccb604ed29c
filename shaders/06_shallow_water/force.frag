#version 410 core
// The force effect's pass: u^{n+1} += dt f in every cell, f the user's force (the parameters'
// force_x, force_y on their schedule and the left-drag's), the same everywhere. It runs after the
// forces pass, before the walls. shallow_water_cpu.h's userForce is the twin.
uniform sampler2D u_velocity;  // u^{n+1} as the forces pass left it
uniform vec2 u_force;
uniform float u_dt;
out vec2 value;

void main() {
    vec2 u = texelFetch(u_velocity, ivec2(gl_FragCoord.xy), 0).xy;
    value = u + u_dt * u_force;
}
