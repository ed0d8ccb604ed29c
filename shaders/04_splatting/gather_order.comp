#version 430 core
// Gather, pass 4: each particle's record (and mass factor) written at its place in index order
// within its bin's run, the place counted from the run the scatter left in whatever order the
// threads made: the particles of the run with a smaller index go first. Each particle counts on
// its own (no sort in one invocation, whose loop a crowded bin would make long), and pass 5 then
// adds in the same order every time.
layout(local_size_x = 64) in;
#include "04_splatting/gather.glsl"

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    int b = bins[p];
    int first = offsets[b], last = offsets[b + 1], place = first;  // the run's end read once, not at every turn
    for (int k = first; k < last; ++k) place += sorted[k] < p ? 1 : 0;
    records[place] = vec4(positions[2 * p], positions[2 * p + 1], velocities[2 * p], velocities[2 * p + 1]);
#if PARTICLE_MASS == 1
    sortedMasses[place] = masses[p];
#endif
}
