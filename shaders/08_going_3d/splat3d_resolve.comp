#version 430 core
// After the 3D atomics splat: its storage buffer (4 values a cell, x fastest) into the RGBA32F
// "splat" field, as floats (fixed point's integers divided by FIXED_SCALE), so that both
// methods leave the same field.
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
#if FIXED_POINT == 0
layout(std430, binding = 4) readonly buffer Sums { float sums[]; };
#else
layout(std430, binding = 4) readonly buffer Sums { int sums[]; };
#endif
layout(rgba32f, binding = 0) uniform writeonly image3D u_splat;
uniform int u_cells;

void main() {
    ivec3 c = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(c, ivec3(u_cells)))) return;
    int k = 4 * ((c.z * u_cells + c.y) * u_cells + c.x);
#if FIXED_POINT == 0
    vec4 value = vec4(sums[k], sums[k + 1], sums[k + 2], sums[k + 3]);
#else
    vec4 value = vec4(float(sums[k]), float(sums[k + 1]), float(sums[k + 2]), float(sums[k + 3])) / FIXED_SCALE;
#endif
    imageStore(u_splat, c, value);
}
