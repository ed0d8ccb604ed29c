// Vorticity confinement (Fedkiw, Stam & Jensen 2001): the grid smears small swirls away, and
// this force puts back what it smeared. N is the unit vector towards stronger swirl (up the
// gradient of |w|); the force, epsilon dx (N x w), turns the flow around the vortex core the
// way the vortex already turns, so the core tightens instead of spreading. In 2D w = (0, 0, w).
// [listing confinement-force]
// gradient: of |w| (any positive scale, only its direction counts); curl: w at this cell.
vec2 confinementForce(vec2 gradient, float curl, float epsilon, float dx) {
    vec2 n = gradient / (length(gradient) + 1e-5);  // N; 0 where |w| is flat
    return epsilon * dx * curl * vec2(n.y, -n.x);    // N x (0, 0, w)
}
// [/listing]
