#version 430 core
// The counting sort, pass 3 of 3: each particle writes its index into its cell's list, at the
// cell's start plus its rank. The 3 x 3 cells around a particle then hold all its neighbours.
layout(local_size_x = 64) in;
#include "09_measuring/sph.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    sorted[start[cellOfParticle[p]] + rank[p]] = p;
}
