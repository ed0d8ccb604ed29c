#version 430 core
// Gather, pass 3: each particle takes the next free place of its bin's run. Which place is a
// race between the threads; pass 4 gives each particle its place in index order.
layout(local_size_x = 64) in;
#include "04_splatting/gather.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    int b = bins[p];
    sorted[offsets[b] + atomicAdd(counts[b], 1)] = p;
}
