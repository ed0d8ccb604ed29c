#version 430 core
// Gather, pass 1: each particle finds its bin and counts itself in.
layout(local_size_x = 64) in;
#include "04_splatting/gather.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    int b = binOf(positionInCells(p));
    bins[p] = b;
    atomicAdd(counts[b], 1);
}
