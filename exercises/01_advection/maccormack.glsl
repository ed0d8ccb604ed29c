// Exercise 01.2: MacCormack's correction with its limiter. (This file stands in for
// shaders/01_advection/maccormack.glsl when you run with --learner or ./course check.)
// exercises/01_advection/README.md says what to do; ./course hint 01.2 helps, a little more each
// time you ask.
// [listing maccormack]
// maccormack.frag calls this once per cell with:
//   phiN     the field at the start of the step
//   phiHat   the forward semi-Lagrangian step of phiN (what the plain scheme would keep)
//   phiBack  phiHat traced back again by a backward step: phiN itself, if advection were exact
//   lo, hi   the smallest and largest of the four phiN cells around the departure point
//            (only filled when limit is true; zero otherwise)
//   limit    the `limiter` parameter
//
// TODO: correct phiHat by the error of one step, which phiN and phiBack reveal; then, when limit
// is true, keep the result inside [lo, hi] so that no new maximum or minimum appears near sharp
// edges. When limit is false, return the corrected value as it is.
vec4 maccormack(vec4 phiN, vec4 phiHat, vec4 phiBack, vec4 lo, vec4 hi, bool limit) {
    return phiHat;  // TODO: no correction yet, the plain semi-Lagrangian step
}
// [/listing]
