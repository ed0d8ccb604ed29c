#version 430 core
// Exercise 09.1: the counting sort's scan. (This file stands in for
// shaders/09_measuring/scan.comp when you run with --learner or ./course check.)
// exercises/09_measuring/README.md says what to do; ./course hint 09 helps, a little more each
// time you ask.
// [listing scan]
// The counting sort, pass 2 of 3: from counts[c], the particles the count pass put in each cell
// c, write start[c], where cell c's list begins in sorted[] (start[cells] = all the particles),
// by the one work group of 256 threads this pass is dispatched as.
layout(local_size_x = 256) in;
#include "09_measuring/sph.glsl"

shared int runStart[256];

void main() {
    int t = int(gl_LocalInvocationID.x);
    int cells = u_across * u_across;
    // TODO: the exclusive prefix sum of counts[] into start[]. As shipped every list begins at
    // the first sorted particle: every cell seems to hold the same particles.
    for (int c = t; c < cells; c += 256) start[c] = 0;
    if (t == 0) start[cells] = 0;
}
// [/listing]
