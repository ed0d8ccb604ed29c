#version 430 core
// After the atomics splat: its storage buffer into the "splat" field, as floats (the integers of
// fixed point divided by FIXED_SCALE), so that both methods leave the same field.
layout(local_size_x = 8, local_size_y = 8) in;
#if FIXED_POINT == 0
layout(std430, binding = 4) readonly buffer Sums { float sums[]; };
#else
layout(std430, binding = 4) readonly buffer Sums { int sums[]; };
#endif
layout(IMAGE_FORMAT, binding = 0) uniform writeonly image2D u_splat;
uniform int u_cells;

void main() {
    ivec2 c = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(c, ivec2(u_cells)))) return;
    int k = 4 * (c.y * u_cells + c.x);
#if FIXED_POINT == 0
    vec4 value = vec4(sums[k], sums[k + 1], sums[k + 2], sums[k + 3]);
#else
    vec4 value = vec4(float(sums[k]), float(sums[k + 1]), float(sums[k + 2]), float(sums[k + 3])) / FIXED_SCALE;
#endif
    imageStore(u_splat, c, value);
}
