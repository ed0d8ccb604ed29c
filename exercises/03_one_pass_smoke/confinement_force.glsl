// Exercise 03.2: the vorticity confinement force (Fedkiw, Stam & Jensen 2001). (This file stands
// in for shaders/03_one_pass_smoke/confinement_force.glsl when you run with --learner or
// ./course check.) exercises/03_one_pass_smoke/README.md says what to do; ./course hint 03.2
// helps, a little more each time you ask. In 2D the vorticity is a vector along z, (0, 0, w).
// [listing confinement-force]
// confinement.frag calls this once per cell and adds dt times the result to the velocity.
//   gradient  the centred gradient of |w| at the cell (any positive scale: only its direction
//             counts); (0, 0) where |w| is flat
//   curl      w = dv/dx - du/dy at the cell (positive: the gas turns counter-clockwise)
//   epsilon   the `confinement` parameter, the force's strength
//   dx        the cell size, so that the same epsilon looks the same at every resolution
//
// TODO: return the force. Where |w| is flat it must be 0, never NaN: guard the division by
// adding 1e-5 to the length you divide by (the chapter's choice, which the check follows).
vec2 confinementForce(vec2 gradient, float curl, float epsilon, float dx) {
    return vec2(0.0);  // TODO: as shipped there is no force
}
// [/listing]
