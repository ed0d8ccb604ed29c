#version 410 core
// The volume pass's test (volume_test.cpp): each cell writes the cell it was told it is and the z
// of its centre, (i, j, k, k + 0.5).
#include "lib/volume.glsl"

out vec4 value;

void main() {
    ivec3 c = volumeCell();
    value = vec4(vec3(c), volumeCentre().z);
}
