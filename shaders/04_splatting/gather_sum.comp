#version 430 core
// Gather, pass 5: each cell sums the kernel of every particle in the bins that can hold one
// within l of its centre, bins in row order and particles in index order, and writes (weight,
// momentum u, v, density) into the "splat" field: the same sums as the other methods, added in a
// fixed order. A particle binned by an edge cell may lie beyond the edge, but never farther from
// the grid's cells than its bin: clamping only brings it nearer, so the bins searched hold every
// particle that can reach the cell. PARTICLE_MASS 1: each particle's density term has its mass
// factor m_p (SplatOptions::massQuantity).
// How it reads (each part measured in ./course bench 04; book/04-splatting.md):
//   - the bins of one row that a cell searches are neighbours in the sorted order, so a row is
//     one run of records, from the offset of its first bin to the offset after its last;
//   - each invocation sums two cells, one above the other: their rows of bins overlap in all but
//     one, so each record read serves both;
//   - the offsets and records are read as buffer textures over the buffers the sort wrote;
//   - the kernel is KERNEL_W (kernels.glsl), chosen when the program is built, and every record
//     adds its term, zero beyond l, without a branch. (A particle with a non-finite velocity in
//     the bins searched but beyond l makes the cell's momentum non-finite, where the twin skips
//     it; the run is non-finite by then in any case.)
layout(local_size_x = 8, local_size_y = 8) in;
#include "04_splatting/kernels.glsl"

layout(IMAGE_FORMAT, binding = 0) uniform writeonly image2D u_splat;
uniform isamplerBuffer u_offsets;  // gather.glsl's offsets, records and sorted mass factors
uniform samplerBuffer u_records;
#if PARTICLE_MASS == 1
uniform samplerBuffer u_masses;
float massFactor(int k) { return texelFetch(u_masses, k).x; }
#else
float massFactor(int k) { return 1.0; }
#endif
uniform int u_cells;
uniform float u_radius;
uniform float u_mass;

void main() {
    ivec2 c = ivec2(gl_GlobalInvocationID.x, 2 * gl_GlobalInvocationID.y);  // and the cell above it
    if (any(greaterThanEqual(c, ivec2(u_cells)))) return;
    vec2 below = vec2(c) + 0.5, above = below + vec2(0.0, 1.0);
    // A particle of bin b lies in [b, b + 1) cells, at least |c - b| - 1/2 from the centre of
    // cell c along each axis: bins with |c - b| < l + 1/2 can reach it.
    int reach = int(ceil(u_radius + 0.5)) - 1;
    ivec2 lo = max(c - reach, ivec2(0)), hi = min(c + ivec2(0, 1) + reach, ivec2(u_cells - 1));
    vec4 sumBelow = vec4(0.0), sumAbove = vec4(0.0);
    for (int j = lo.y; j <= hi.y; ++j) {
        int row = j * u_cells;
        int last = texelFetch(u_offsets, row + hi.x + 1).x;
        for (int k = texelFetch(u_offsets, row + lo.x).x; k < last; ++k) {
            vec4 record = texelFetch(u_records, k);  // x, y, u, v
            vec2 p = record.xy * float(u_cells);
            float m = u_mass * massFactor(k);
            float w = KERNEL_W(distance(below, p), u_radius);
            sumBelow += vec4(w, w * record.zw, m * w);
            w = KERNEL_W(distance(above, p), u_radius);
            sumAbove += vec4(w, w * record.zw, m * w);
        }
    }
    imageStore(u_splat, c, sumBelow);
    if (c.y + 1 < u_cells) imageStore(u_splat, c + ivec2(0, 1), sumAbove);
}
