#version 430 core
// The counting sort, pass 1 of 3: each particle finds its cell and adds 1 to that cell's count
// with an atomic add, whose old value is its rank among the particles counted into the cell so
// far (the order the threads happen to run in: the lists hold the same particles in any order).
layout(local_size_x = 64) in;
#include "09_measuring/sph.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    ivec2 c = cellOf(positionOf(p));
    int cell = c.y * u_across + c.x;
    cellOfParticle[p] = cell;
    rank[p] = atomicAdd(counts[cell], 1);
}
