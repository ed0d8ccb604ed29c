// Exercise 04.3: how close a lone particle must be for a cell to pass the weight guard. (This
// file stands in for shaders/04_splatting/guard_reach.glsl when you run ./course check.)
// exercises/04_splatting/README.md says what to derive; ./course hint 04.3 helps, a little more
// each time you ask.

// [listing guard-reach]
// A cell that one particle alone reaches gets the particle's weight W(r, l) of exercise 04.1, and
// a velocity only if that weight reaches the guard of exercise 04.2.
//
// TODO: return the distance r, as a share r / l of the splat radius, at which the paper's kernel
// falls to `guard` (0 < guard <= 1). As shipped: the whole radius, whatever the guard.
float guardReach(float guard) {
    return 1.0;  // TODO
}
// [/listing]
