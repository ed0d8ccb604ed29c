#version 430 core
// The counting sort, pass 2 of 3: the exclusive prefix sum start[c] = counts[0] + ... +
// counts[c - 1] (start[cells] = the particles), by one work group: each of its 256 threads sums
// a run of cells, thread 0 scans the runs' totals in shared memory, and each thread writes the
// starts of its run.
// [listing scan]
layout(local_size_x = 256) in;
#include "09_measuring/sph.glsl"

shared int runStart[256];

void main() {
    int t = int(gl_LocalInvocationID.x);
    int cells = u_across * u_across;
    int run = (cells + 255) / 256;
    int first = min(t * run, cells), last = min(first + run, cells);
    int total = 0;
    for (int c = first; c < last; ++c) total += counts[c];
    runStart[t] = total;
    barrier();
    if (t == 0) {
        int sum = 0;
        for (int k = 0; k < 256; ++k) {
            int here = runStart[k];
            runStart[k] = sum;
            sum += here;
        }
        start[cells] = sum;
    }
    barrier();
    int offset = runStart[t];
    for (int c = first; c < last; ++c) {
        start[c] = offset;
        offset += counts[c];
    }
}
// [/listing]
