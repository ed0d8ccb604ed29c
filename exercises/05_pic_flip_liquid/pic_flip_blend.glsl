// Exercise 05.1: the PIC/FLIP blend. (This file stands in for
// shaders/05_pic_flip_liquid/pic_flip_blend.glsl when you run with --learner or ./course check.)
// exercises/05_pic_flip_liquid/README.md says what to do; ./course hint 05 helps, a little more
// each time you ask.
// [listing blend]
// The new velocity of one particle after the grid's forces (the paper's §3.4). up: the velocity
// the particle carries; oldGrid: the grid's velocity at the particle as the splat made it, before
// the forces (u^n); newGrid: the grid's velocity there after the forces (u^{n+1}). r is the PIC
// share, from 0 (pure FLIP) to 1 (pure PIC); the paper's liquid takes 0.05.
vec2 picFlipBlend(vec2 up, vec2 oldGrid, vec2 newGrid, float r) {
    // TODO: the blend of PIC and FLIP. As shipped the particle keeps its velocity: the grid's
    // forces (gravity, pressure) never reach it.
    return up;
}
// [/listing]
