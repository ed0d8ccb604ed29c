// Exercise 08.1: front-to-back compositing, with early termination. (This file stands in for
// shaders/08_going_3d/raycast_composite.glsl when you run with --learner or ./course check.)
// exercises/08_going_3d/README.md says what to do; ./course hint 08.1 helps, a little more each
// time you ask.

// [listing composite]
// Adds one sample to what the ray has gathered from the samples in front of it: `colour`, the
// light they send to the eye, and `transmittance`, the share of the light from behind them that
// still gets through. The sample absorbs `alpha` of the light that reaches it from behind and
// sends out `emitted` in proportion. Returns whether the march should go on: false once nothing
// behind can show any more (the transmittance below kOpaque).
bool compositeSample(inout vec3 colour, inout float transmittance, float alpha, vec3 emitted) {
    // TODO: add the sample's light, let it absorb, and say whether to go on. As shipped the
    // sample adds nothing and the march stops at once: the smoke is invisible.
    return false;
}
// [/listing]
