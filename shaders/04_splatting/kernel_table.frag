#version 410 core
// exponentialW (kernel.glsl) evaluated on a table, for exercise 04.1's check and the tests:
// row j has l = 1 + 0.5 j cells, column i has r = i * 1.5 l / (width - 1), from 0 to 1.5 l, so
// every row crosses r = l, where the kernel must reach 0 and stay there.
#include "04_splatting/kernel.glsl"

out float value;

void main() {
    ivec2 c = ivec2(gl_FragCoord.xy);
    float l = 1.0 + 0.5 * float(c.y);
    float r = float(c.x) * (1.5 * l / float(WIDTH - 1));
    value = exponentialW(r, l);
}
