// Exercise 01.2: MacCormack's correction with its limiter. (This file stands in for
// shaders/01_advection/maccormack.glsl when you run with --learner or ./course check.)
//
// maccormack.frag calls this once per cell with:
//   phiN     the field at the start of the step
//   phiHat   the forward semi-Lagrangian step of phiN (what the plain scheme would keep)
//   phiBack  phiHat traced back again by a backward step: phiN itself, if advection were exact
//   lo, hi   the smallest and largest of the four phiN cells around the departure point
//            (only filled when limit is true; zero otherwise)
//   limit    the `limiter` parameter
//
// TODO: phiN - phiBack is twice the error of one step: add half of it to phiHat,
//     corrected = phiHat + (phiN - phiBack) / 2
// and, when limit is true, clamp the result to [lo, hi] so that no new maximum or minimum
// appears near sharp edges. When limit is false, return the corrected value as it is.
vec4 maccormack(vec4 phiN, vec4 phiHat, vec4 phiBack, vec4 lo, vec4 hi, bool limit) {
    return phiHat;  // TODO: no correction yet, the plain semi-Lagrangian step
}
