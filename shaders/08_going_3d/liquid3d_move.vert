#version 410 core
// "move" of the 3D liquid (transform feedback, one vertex a particle; twin moveParticle3d):
// through u^{n+1} by the midpoint rule (u_integrator 0) or one Euler step (1), the trilinear
// velocity between centres, clamped after each stage into the box less WALL_GAP cells (chapter
// 05's kWallGap). The velocity passes through: it is the blend's.
#include "08_going_3d/sample_volume.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform sampler3D u_velocity;  // u^{n+1} in .xyz
uniform float u_dt;
uniform float u_cells;
uniform int u_integrator;
out vec3 newPosition;
out vec3 newVelocity;

vec3 clampToBox(vec3 x) {
    float gap = WALL_GAP / u_cells;
    return clamp(x, vec3(gap), vec3(1.0 - gap));
}

vec3 velocityAt(vec3 x) {
    return sampleVolume(u_velocity, x * u_cells).xyz;
}

void main() {
    vec3 v0 = velocityAt(position);
    if (u_integrator == 1) {
        newPosition = clampToBox(position + u_dt * v0);
    } else {
        vec3 mid = clampToBox(position + 0.5 * u_dt * v0);
        newPosition = clampToBox(position + u_dt * velocityAt(mid));
    }
    newVelocity = velocity;
}
