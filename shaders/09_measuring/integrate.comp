#version 430 core
// The symplectic Euler step: v += dt a, then x += dt v with the new v. With the walls on, a
// particle past a wall is put on it and its velocity into the wall dropped.
layout(local_size_x = 64) in;
#include "09_measuring/sph.glsl"

uniform float u_dt;
uniform int u_walls;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= u_count) return;
    vec2 a = vec2(acceleration[2 * i], acceleration[2 * i + 1]);
    vec2 v = velocityOf(i) + u_dt * a;
    vec2 x = positionOf(i) + u_dt * v;
    if (u_walls != 0) {
        if (x.x < 0.0) { x.x = 0.0; v.x = max(v.x, 0.0); }
        if (x.x > 1.0) { x.x = 1.0; v.x = min(v.x, 0.0); }
        if (x.y < 0.0) { x.y = 0.0; v.y = max(v.y, 0.0); }
        if (x.y > 1.0) { x.y = 1.0; v.y = min(v.y, 0.0); }
    }
    positions[2 * i] = x.x;
    positions[2 * i + 1] = x.y;
    velocities[2 * i] = v.x;
    velocities[2 * i + 1] = v.y;
}
