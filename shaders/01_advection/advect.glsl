// [listing advect]
// Semi-Lagrangian advection, the building block of every scheme of chapter 01 and of the
// later chapters' solvers: go back along the flow from a cell centre for one time step, and
// read the field where the fluid came from. Positions are in cells (cell (i, j) has its centre
// at (i + 0.5, j + 0.5)); h = dt / dx turns a velocity in domain units per second into cells
// per step, and a negative h steps forward in time instead.
#include "lib/sampling.glsl"

// A field between cell centres: explicit bilinear from texelFetch (exact, the default) or the
// texture unit's filter (faster; the texture must use Filter::Linear). Outside the grid both
// see the edge cell: dye beyond a wall is the dye at the wall.
vec4 sampleField(sampler2D field, vec2 p) {
#ifdef SF_HARDWARE_FILTER
    return sampleHardware(field, p);
#else
    return sampleBilinear(field, p);
#endif
}

// Where the fluid now at p was one step ago, by the midpoint rule (RK2): half a step back with
// the velocity here, uP, then a whole step with the velocity found there. A plain Euler step
// leaves the circle of a rotation on its tangent, so every cell reads its dye from a little
// too far out and the picture spirals inwards by O(dt) a turn; the midpoint rule's error is
// O(dt^2) and costs one more velocity read. The caller passes uP: from a cell centre it is
// the cell's own texel, one read where a bilinear sample there would blend four for the same
// value (its weights at a centre are 1, 0, 0, 0).
vec2 backtrace(sampler2D velocity, vec2 p, vec2 uP, float h) {
    vec2 mid = p - 0.5 * h * uP;
    return p - h * sampleField(velocity, mid).xy;
}

// The field advected by one step, at the centre of `cell`.
vec4 advect(sampler2D field, sampler2D velocity, ivec2 cell, float h) {
    vec2 p = vec2(cell) + 0.5;
    return sampleField(field, backtrace(velocity, p, texelFetch(velocity, cell, 0).xy, h));
}
// [/listing]
