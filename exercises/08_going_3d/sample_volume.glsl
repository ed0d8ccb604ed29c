// Exercise 08.2: the trilinear sample, with its clamp at the walls. (This file stands in for
// shaders/08_going_3d/sample_volume.glsl when you run with --learner or ./course check: every pass
// of chapter 08 that reads a field between cell centres reads through it.)
// exercises/08_going_3d/README.md says what to do; ./course hint 08 helps, a little more each
// time you ask.
#include "lib/volume_sampling.glsl"

// [listing sample-volume]
// A 3D field at any position p (in cells): cell (i, j, k) has its centre at
// (i + 0.5, j + 0.5, k + 0.5). Read each cell with fetchClamped3(field, ivec3(...)): beyond a wall
// it gives the edge cell, so the field beyond a wall is the field at the wall.
vec4 sampleVolume(sampler3D field, vec3 p) {
    // TODO: blend the eight cell centres around p. As shipped: the nearest cell, wrong between centres.
    return fetchClamped3(field, ivec3(floor(p)));
}
// [/listing]
