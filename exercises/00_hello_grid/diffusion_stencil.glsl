// Exercise 00.1: the diffusion stencil. (This file stands in for
// shaders/00_hello_grid/diffusion_stencil.glsl when you run with --learner or ./course check.)
// exercises/00_hello_grid/README.md says what to do; ./course hint 00 helps, a little more each
// time you ask.
// [listing diffusion-stencil]
// One explicit step of the heat equation  du/dt = D (d2u/dx2 + d2u/dy2)  at cell c, with the
// five-point Laplacian; alpha = D dt / dx^2. The value lives in the red channel (.r).
// The walls: a neighbour outside the grid counts as the cell itself (no heat crosses a wall);
// fetchClamped(field, cell) from lib/sampling.glsl, already included, reads cells that way.
float diffuse(sampler2D field, ivec2 c, float alpha) {
    float u = fetchClamped(field, c).r;
    // TODO: read the four neighbours and return the diffused value instead of u.
    return u;
}
// [/listing]
