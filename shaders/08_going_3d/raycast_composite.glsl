// Front-to-back compositing, one sample at a time (raycast_smoke.frag's march calls it for each
// sample, nearest first). Exercise 08.1 asks for it (exercises/08_going_3d/); its CPU twin is
// compositeFrontToBack in chapters/08_going_3d/ray_caster_cpu.cpp. kOpaque is raycast.glsl's.

// [listing composite]
// Adds one sample to what the ray has gathered from the samples in front of it: `colour`, the
// light they send to the eye, and `transmittance`, the share of the light from behind them that
// still gets through. The sample absorbs `alpha` of the light that reaches it from behind and
// sends out `emitted` in proportion. Returns whether the march should go on: false once nothing
// behind can show any more (the transmittance below kOpaque).
bool compositeSample(inout vec3 colour, inout float transmittance, float alpha, vec3 emitted) {
    colour += transmittance * alpha * emitted;
    transmittance *= 1.0 - alpha;
    return transmittance >= kOpaque;
}
// [/listing]
