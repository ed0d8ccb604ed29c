// Reading the gas's fields with the walls' mirror rule (chapters/02_density_pressure/
// density_pressure_cpu.h says it in full). The box's walls are the outer faces of the edge
// cells; a stencil that reaches beyond one reads the grid's mirror image in it: index -1 is
// cell 0, -2 is cell 1, n is n-1, n+1 is n-2.
// [listing mirror]
int mirrorIndex(int k, int n) {
    return k < 0 ? -1 - k : (k >= n ? 2 * n - 1 - k : k);
}

// The texel of the cell a stencil reads for c: c itself inside, its mirror image beyond a wall.
vec4 mirroredTexel(sampler2D field, ivec2 c) {
    ivec2 n = textureSize(field, 0);
    return texelFetch(field, ivec2(mirrorIndex(c.x, n.x), mirrorIndex(c.y, n.y)), 0);
}

// A scalar (density, pressure, phi): the mirrored cell as it is, so no gradient crosses a wall.
float scalarAt(sampler2D field, ivec2 c) {
    return mirroredTexel(field, c).r;
}

// The velocity: the component normal to the wall crossed changes sign (no flow through the
// wall face), the tangential one does not (free slip). wallMirrored applies that rule to a
// velocity u already read from mirroredTexel(field, c) of an n-cell grid (the one pass reads
// each neighbour's texel once, for its velocity and its density); velocityAt reads and applies it.
vec2 wallMirrored(vec2 u, ivec2 c, ivec2 n) {
    if (c.x < 0 || c.x >= n.x) u.x = -u.x;
    if (c.y < 0 || c.y >= n.y) u.y = -u.y;
    return u;
}
vec2 velocityAt(sampler2D velocity, ivec2 c) {
    return wallMirrored(mirroredTexel(velocity, c).xy, c, textureSize(velocity, 0));
}
// [/listing]

const ivec2 EAST = ivec2(1, 0), WEST = ivec2(-1, 0), NORTH = ivec2(0, 1), SOUTH = ivec2(0, -1);
