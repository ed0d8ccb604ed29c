// Exercise 00.1: the diffusion stencil. (This file stands in for
// shaders/00_hello_grid/diffusion_stencil.glsl when you run with --learner or ./course check.)
//
// Compute one explicit step of the heat equation  du/dt = D (d2u/dx2 + d2u/dy2)  at cell c:
//
//     u' = u + alpha (u_east + u_west + u_north + u_south - 4 u),   alpha = D dt / dx^2
//
// - u is the value of cell c; east/west are c + (1, 0) and c - (1, 0), north/south are
//   c + (0, 1) and c - (0, 1). The value lives in the red channel: texelFetch(...).r.
// - The walls: a neighbour outside the grid must count as the cell itself (no heat crosses a
//   wall). fetchClamped(field, cell) from lib/sampling.glsl, already included, does that.
//
// Check your answer with ./course check 00; stuck? ./course hint 00.
float diffuse(sampler2D field, ivec2 c, float alpha) {
    float u = fetchClamped(field, c).r;
    // TODO: fetch the four neighbours and return the diffused value instead of u.
    return u;
}
