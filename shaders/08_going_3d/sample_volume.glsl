// How every pass of chapter 08 reads a 3D field between cell centres (the one pass's fetch, the
// scalars' transport, the particles' moves, the liquid's blend, the ray caster's samples):
// positions in cells, cell (i, j, k) centred at (i + 0.5, j + 0.5, k + 0.5), cells beyond the
// walls read as the nearest edge cell. Exercise 08.2 is this function (exercises/08_going_3d/).
#include "lib/volume_sampling.glsl"

// [listing sample-volume]
// A 3D field at any position p (in cells): the trilinear blend of the eight cell centres
// around p, each read clamped to the volume (a wall across which the field does not change).
vec4 sampleVolume(sampler3D field, vec3 p) {
    return sampleTrilinear(field, p);
}
// [/listing]
