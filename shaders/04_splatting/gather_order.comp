#version 430 core
// Gather, pass 4: each bin's run sorted by particle index, the records moving with their
// indices (insertion sort: runs are a few particles long), so that pass 5 adds in the same
// order every time.
layout(local_size_x = 8, local_size_y = 8) in;
#include "04_splatting/gather.glsl"

void main() {
    ivec2 c = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(c, ivec2(u_cells)))) return;
    int b = c.y * u_cells + c.x;
    for (int k = offsets[b] + 1; k < offsets[b + 1]; ++k) {
        int p = sorted[k];
        vec4 record = records[k];
#if PARTICLE_MASS == 1
        float mass = sortedMasses[k];
#endif
        int m = k - 1;
        while (m >= offsets[b] && sorted[m] > p) {
            sorted[m + 1] = sorted[m];
            records[m + 1] = records[m];
#if PARTICLE_MASS == 1
            sortedMasses[m + 1] = sortedMasses[m];
#endif
            --m;
        }
        sorted[m + 1] = p;
        records[m + 1] = record;
#if PARTICLE_MASS == 1
        sortedMasses[m + 1] = mass;
#endif
    }
}
