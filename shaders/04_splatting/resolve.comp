#version 430 core
// After the atomics splat: its storage buffer into the "splat" field, as floats (the integers of
// fixed point divided by FIXED_SCALE), with the density m * weight (every particle has mass m),
// or with PARTICLE_MASS 1 m times the summed m_p W of the fourth value, so that every method
// leaves the same field.
layout(local_size_x = 8, local_size_y = 8) in;
#if FIXED_POINT == 0
layout(std430, binding = 4) readonly buffer Sums { float sums[]; };
#else
layout(std430, binding = 4) readonly buffer Sums { int sums[]; };
#endif
layout(IMAGE_FORMAT, binding = 0) uniform writeonly image2D u_splat;
uniform int u_cells;
uniform float u_mass;

void main() {
    ivec2 c = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(c, ivec2(u_cells)))) return;
    int k = 4 * (c.y * u_cells + c.x);
#if FIXED_POINT == 0
    vec3 value = vec3(sums[k], sums[k + 1], sums[k + 2]);
#else
    vec3 value = vec3(float(sums[k]), float(sums[k + 1]), float(sums[k + 2])) / FIXED_SCALE;
#endif
#if PARTICLE_MASS == 0
    imageStore(u_splat, c, vec4(value, u_mass * value.x));
#else  // the fourth value, read only where it was summed
#if FIXED_POINT == 0
    float massSum = sums[k + 3];
#else
    float massSum = float(sums[k + 3]) / FIXED_SCALE;
#endif
    imageStore(u_splat, c, vec4(value, u_mass * massSum));
#endif
}
