// Exercise 01.1: the backtrace and the bilinear sample. (This file stands in for
// shaders/01_advection/advect.glsl when you run with --learner or ./course check. It replaces
// the WHOLE file for every pass of the chapter, so it keeps all three functions: you write
// sampleField's bilinear branch and backtrace(); advect() and the hardware branch stay as given.)
// exercises/01_advection/README.md says what to do; ./course hint 01.1 helps, a little more each
// time you ask.
// [listing advect]
// Positions are in cells: cell (i, j) has its centre at (i + 0.5, j + 0.5). h = dt / dx turns a
// velocity (texture channels .x, .y) into cells per step; a negative h traces forward in time
// (MacCormack's backward step uses it).
#include "lib/sampling.glsl"

// The field at any position p, between cell centres too.
// TODO 1 (the #else branch): blend the four cell centres around p bilinearly. Read each cell
// with fetchClamped(field, ivec2(...)): outside the grid it gives the edge cell, so the dye
// beyond a wall is the dye at the wall.
vec4 sampleField(sampler2D field, vec2 p) {
#ifdef SF_HARDWARE_FILTER
    return sampleHardware(field, p);  // given: the texture unit's filter (--set sampling=hardware)
#else
    return fetchClamped(field, ivec2(floor(p)));  // TODO: the nearest cell, wrong between centres
#endif
}

// Where the fluid now at p was one step ago; uP is the velocity at p (the caller has it).
// TODO 2: the midpoint rule (RK2): half a step back with the velocity at p, then the whole step
// from p with the velocity found there. Read the velocity there with sampleField(velocity, x).xy.
vec2 backtrace(sampler2D velocity, vec2 p, vec2 uP, float h) {
    return p;  // TODO: as if nothing moved
}

// Given, unchanged: the field advected by one step, at the centre of `cell`, where the velocity
// is the cell's own texel.
vec4 advect(sampler2D field, sampler2D velocity, ivec2 cell, float h) {
    vec2 p = vec2(cell) + 0.5;
    return sampleField(field, backtrace(velocity, p, texelFetch(velocity, cell, 0).xy, h));
}
// [/listing]
