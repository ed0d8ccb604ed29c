// Exercise 02.3: the largest stable time step of the sound, in one, two and three dimensions.
// (This file stands in for shaders/02_density_pressure/acoustic_edge.glsl when you run
// ./course check.) exercises/02_density_pressure/README.md says what to derive; ./course hint
// 02.3 helps, a little more each time you ask.

// [listing acoustic-edge]
// The largest acoustic Courant number c dt / dx at which the chapter's sound step (the
// continuity, then the push of the new density's pressure, central differences) stays stable on
// a grid of `dims` dimensions (1, 2 or 3: the same step on a line, a plane, a volume).
//
// TODO: derive it from the book's analysis of the step. As shipped: the rule of thumb dt = dx / c.
float acousticEdge(int dims) {
    return 1.0;  // TODO
}
// [/listing]
