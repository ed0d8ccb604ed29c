// Exercise 04.1: the splatting kernel. (This file stands in for shaders/04_splatting/kernel.glsl
// when you run with --learner or ./course check.) exercises/04_splatting/README.md says what to
// do; ./course hint 04 helps, a little more each time you ask.
// [listing kernel]
// The paper's splatting kernel (Guay & Vennier 2012, eq. 8): the weight a particle gives a cell
// centre at distance r from it, for a splat radius l (both in cells). It must be 1 at r = 0,
// fall smoothly to 0 at r = l, and be 0 at and beyond r = l.
float exponentialW(float r, float l) {
    // TODO: the paper's formula. As shipped every cell within the square gets the same weight.
    return 1.0;
}
// [/listing]
