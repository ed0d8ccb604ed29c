// The edge of stability of the chapter's sound step (exercise 02.3's answer; the chapter's own
// dt = auto keeps its safety factor below the rule of thumb dx/c instead, book page 02).
// The continuity and the pressure push form symplectic Euler; central differences make a mode's
// derivatives i sin(kappa dx) / dx, and the worst mode, of period four cells along every axis,
// has sigma = sqrt(dims) / dx. Its amplification stays on the unit circle while c dt sigma <= 2.

// [listing acoustic-edge]
// The largest c dt / dx at which the sound step stays stable on a grid of `dims` dimensions.
float acousticEdge(int dims) {
    return 2.0 / sqrt(float(dims));
}
// [/listing]
