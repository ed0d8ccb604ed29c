// Exercise 04.2: the velocity normalisation and its guard. (This file stands in for
// shaders/04_splatting/normalise.glsl when you run with --learner or ./course check.)
// exercises/04_splatting/README.md says what to do; ./course hint 04 helps.
// [listing normalise]
// The velocity of a cell from its splat sums: sums.x is the total weight sum W of the particles
// that reached it, sums.yz their momentum sum W u, sums.w the density. WEIGHT_GUARD is defined
// for you (splatting::kWeightGuard).
vec2 normalisedVelocity(vec4 sums) {
    // TODO: the weighted average of the particles' velocities, and no velocity where the weight
    // is too small to say. As shipped the momentum itself comes out.
    return sums.yz;
}
// [/listing]
