#version 410 core
// The liquid's safety net after the move (transform feedback, one vertex a particle;
// obstacles_cpu.h's pushOut): a particle closer to an obstacle than PUSH_MARGIN cells (or in
// it) goes along the normal to phi = margin, in up to PUSH_ITERATIONS Newton steps (one for an
// exact distance), and loses the part of its velocity heading into the obstacle relative to it.
// The distances are the shapes' own, not the grid's, so a thin wall cannot be skipped between
// cells. With PUSHED, the attribute "pushed" (quantity 2) says who was moved (1) or not (0).
#include "05_pic_flip_liquid/move_particle.glsl"
#include "07_obstacles/obstacles.glsl"

layout(location = 0) in vec2 position;
layout(location = 1) in vec2 velocity;
uniform float u_cells;
out vec2 newPosition;
out vec2 newVelocity;
#if PUSHED
out float newPushed;
#endif

void main() {
    float margin = PUSH_MARGIN / u_cells;
    vec2 x = position, u = velocity;
    ObstacleSample o = sampleObstacles(x);
    bool pushed = o.phi < margin;
    if (pushed) {
        for (int k = 0; k < PUSH_ITERATIONS && o.phi < margin; ++k) {  // Newton along n
            float g = length(o.gradient);
            if (g == 0.0) break;
            x = clampToDomain(x + (margin - o.phi) / g * o.gradient, u_cells);
            o = sampleObstacles(x);
        }
        // no velocity into the obstacle, relative to it, at the point it now sits
        float g = length(o.gradient);
        if (g > 0.0) {
            vec2 n = o.gradient / g;
            float approach = dot(u - o.velocity, n);
            if (approach < 0.0) u -= approach * n;
        }
    }
    newPosition = x;
    newVelocity = u;
#if PUSHED
    newPushed = pushed ? 1.0 : 0.0;
#endif
}
