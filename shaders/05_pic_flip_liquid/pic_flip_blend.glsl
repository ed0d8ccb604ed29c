// [listing blend]
// The paper's blend of PIC and FLIP (§3.4) for one particle. up: the velocity the particle
// carries; oldGrid and newGrid: the grid's velocity at the particle before the forces (u^n, the
// splat's) and after them (u^{n+1}). PIC takes the grid's new velocity and forgets its own: the
// splat's averaging smooths it every step. FLIP keeps its own and adds only what the grid's
// forces changed. r is the PIC share: 1 pure PIC, 0 pure FLIP, 0.05 the paper's liquid.
vec2 picFlipBlend(vec2 up, vec2 oldGrid, vec2 newGrid, float r) {
    vec2 pic = newGrid;
    vec2 flip = up + (newGrid - oldGrid);  // u_p - du, du = u^n(x_p) - u^{n+1}(x_p)
    return r * pic + (1.0 - r) * flip;
}
// [/listing]
