#version 430 core
// Gather, pass 3: each particle takes the next free place of its bin's run and writes its record
// there. Which place is a race between the threads; pass 4 puts each run back in index order.
layout(local_size_x = 64) in;
#include "04_splatting/gather.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    int b = bins[p];
    int k = offsets[b] + atomicAdd(counts[b], 1);
    sorted[k] = p;
    records[k] = vec4(positions[2 * p], positions[2 * p + 1], velocities[2 * p], velocities[2 * p + 1]);
#if PARTICLE_MASS == 1
    sortedMasses[k] = masses[p];
#endif
}
