#version 410 core
// "push out", the particles' safety net after the move (transform feedback; twin pushOut3d): a
// particle closer to an obstacle than PUSH_MARGIN cells (or inside) goes along the normal to
// phi = margin in up to PUSH_ITERATIONS Newton steps, kept in the box less WALL_GAP cells, and
// loses the part of its velocity heading into the obstacle relative to it.
#include "08_going_3d/obstacle3d.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 velocity;
uniform float u_cells;
out vec3 newPosition;
out vec3 newVelocity;

void main() {
    float margin = PUSH_MARGIN / u_cells, gap = WALL_GAP / u_cells;
    vec3 x = position, u = velocity;
    ObstacleSample3 o = sampleObstacles3(x);
    if (o.phi < margin) {
        for (int k = 0; k < PUSH_ITERATIONS && o.phi < margin; ++k) {  // Newton along n
            float g = length(o.gradient);
            if (g == 0.0) break;
            x = clamp(x + (margin - o.phi) / g * o.gradient, vec3(gap), vec3(1.0 - gap));
            o = sampleObstacles3(x);
        }
        float g = length(o.gradient);
        if (g > 0.0) {
            vec3 n = o.gradient / g;
            float approach = dot(u - o.velocity, n);
            if (approach < 0.0) u -= approach * n;
        }
    }
    newPosition = x;
    newVelocity = u;
}
