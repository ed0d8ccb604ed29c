// [listing diffusion-stencil]
// One explicit step of the heat equation  du/dt = D (d2u/dx2 + d2u/dy2)  at cell c:
//     u' = u + alpha (u_east + u_west + u_north + u_south - 4 u),   alpha = D dt / dx^2.
// Neighbours beyond the grid are the cell itself (fetchClamped): no heat crosses the walls,
// so the total stays the same. Stable (no value leaves the range of its neighbours) for
// alpha <= 1/4.
float diffuse(sampler2D field, ivec2 c, float alpha) {
    float u = fetchClamped(field, c).r;
    float east  = fetchClamped(field, c + ivec2( 1,  0)).r;
    float west  = fetchClamped(field, c + ivec2(-1,  0)).r;
    float north = fetchClamped(field, c + ivec2( 0,  1)).r;
    float south = fetchClamped(field, c + ivec2( 0, -1)).r;
    return u + alpha * (east + west + north + south - 4.0 * u);
}
// [/listing]
