// Exercise 05.2: the RK2 step and its domain clamp. (This file stands in for
// shaders/05_pic_flip_liquid/move_particle.glsl when you run with --learner or ./course check.)
// exercises/05_pic_flip_liquid/README.md says what to do; ./course hint 05 helps, a little more
// each time you ask.
// [listing move]
// One particle through the grid's velocity for one step, kept inside the box. Positions in
// domain units, the velocity texture cell-centred in domain/s (chapter 01's sampleField reads it
// between centres). WALL_GAP (pic_flip::kWallGap, cells) is how near a wall a particle may come.
#include "01_advection/advect.glsl"

// x kept inside the box [0, 1] x [0, 1], no nearer to a wall than WALL_GAP cells (the grid has
// `cells` cells a side).
vec2 clampToDomain(vec2 x, float cells) {
    // TODO: as shipped nothing is kept inside.
    return x;
}

// The grid's velocity at x (domain units): sampleField reads positions in cells. Given.
vec2 velocityAtPoint(sampler2D velocity, vec2 x, float cells) {
    return sampleField(velocity, x * cells).xy;
}

// Where the particle at x is after dt. integrator 0: the midpoint rule (RK2); 1: one Euler step.
// Every position this function computes, the midpoint as well as the end, must lie in the box.
vec2 moveParticle(sampler2D velocity, vec2 x, float dt, float cells, int integrator) {
    // TODO: both integrators. As shipped the particle does not move.
    return x;
}
// [/listing]
