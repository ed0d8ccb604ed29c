#version 410 core
// The volume pass's test (volume_test.cpp): each cell samples u_field trilinearly at its centre
// moved by u_offset (cells), so that the test can set the eight weights it blends.
#include "lib/volume.glsl"
#include "lib/volume_sampling.glsl"

uniform sampler3D u_field;
uniform vec3 u_offset;
out vec4 value;

void main() {
    value = sampleTrilinear(u_field, volumeCentre() + u_offset);
}
