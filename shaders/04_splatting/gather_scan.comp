#version 430 core
// Gather, pass 2: the exclusive prefix sum of the counts, offsets[b] = counts[0] + ... +
// counts[b - 1], by one work group: each of its 256 threads sums a run of bins, the runs'
// totals are scanned in shared memory (in order, by thread 0: 256 additions), and each thread
// writes its run's offsets. The counts are zeroed for the scatter's cursors.
layout(local_size_x = 256) in;
#include "04_splatting/gather.glsl"

shared int runTotal[256];

void main() {
    int t = int(gl_LocalInvocationID.x);
    int bins = u_cells * u_cells;
    int run = (bins + 255) / 256;
    int first = t * run, last = min(first + run, bins);
    int total = 0;
    for (int b = first; b < last; ++b) total += counts[b];
    runTotal[t] = total;
    barrier();
    if (t == 0) {
        int sum = 0;
        for (int k = 0; k < 256; ++k) {
            int here = runTotal[k];
            runTotal[k] = sum;
            sum += here;
        }
        offsets[bins] = sum;
    }
    barrier();
    int offset = runTotal[t];
    for (int b = first; b < last; ++b) {
        offsets[b] = offset;
        offset += counts[b];
        counts[b] = 0;
    }
}
