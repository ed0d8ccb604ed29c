// [listing move]
// One particle through the grid's velocity for one step, kept inside the box. Positions in
// domain units, the velocity texture cell-centred in domain/s (chapter 01's sampleField reads it
// between centres). WALL_GAP (pic_flip::kWallGap, cells) is how near a wall a particle may come.
#include "01_advection/advect.glsl"

// The domain [0, 1] on both axes, less the gap: a particle never sits on or beyond a wall.
vec2 clampToDomain(vec2 x, float cells) {
    float gap = WALL_GAP / cells;
    return clamp(x, vec2(gap), vec2(1.0 - gap));
}

vec2 velocityAtPoint(sampler2D velocity, vec2 x, float cells) {
    return sampleField(velocity, x * cells).xy;
}

// integrator 0: the midpoint rule (RK2): half a step with the velocity here, then a whole step
// with the velocity found there; 1: one Euler step. Clamped after every stage.
vec2 moveParticle(sampler2D velocity, vec2 x, float dt, float cells, int integrator) {
    if (integrator == 1) return clampToDomain(x + dt * velocityAtPoint(velocity, x, cells), cells);
    vec2 mid = clampToDomain(x + 0.5 * dt * velocityAtPoint(velocity, x, cells), cells);
    return clampToDomain(x + dt * velocityAtPoint(velocity, mid, cells), cells);
}
// [/listing]
