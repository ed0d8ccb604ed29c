#version 430 core
// The 3D atomics splat (OpenGL 4.3), chapter 04's splat_atomics.comp in 3D: one invocation per
// particle adds W3, W3 u, W3 v, W3 w into every cell of its ball, in a storage buffer of 4 values
// a cell, x fastest, then y, then z (the 3D texture's order); splat3d_resolve.comp copies it
// into the "splat" field.
// FIXED_POINT 0: float atomicAdd (GL_NV_shader_atomic_float): the sums agree with any other
// order of addition to rounding only. FIXED_POINT 1: each contribution rounded to a multiple of
// 1 / FIXED_SCALE and added as an int32, order-free (splat_3d_cpu.h: the error and the bound).
#if FIXED_POINT == 0
#extension GL_NV_shader_atomic_float : require
#endif
#include "08_going_3d/splat3d_kernel.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Velocities { float velocities[]; };
#if FIXED_POINT == 0
layout(std430, binding = 4) buffer Sums { float sums[]; };
#else
layout(std430, binding = 4) buffer Sums { int sums[]; };
#endif
uniform int u_count;
uniform int u_cells;
uniform float u_radius;
uniform int u_kernel;

void add(int index, float value) {
#if FIXED_POINT == 0
    atomicAdd(sums[index], value);
#else
    atomicAdd(sums[index], int(floor(value * FIXED_SCALE + 0.5)));
#endif
}

void main() {
    int p = int(gl_GlobalInvocationID.x);
    if (p >= u_count) return;
    vec3 centre = vec3(positions[3 * p], positions[3 * p + 1], positions[3 * p + 2]) * float(u_cells);
    vec3 u = vec3(velocities[3 * p], velocities[3 * p + 1], velocities[3 * p + 2]);
    // The cells whose centres (i, j, k) + 0.5 can lie within l of the particle, clipped to the grid.
    ivec3 lo = max(ivec3(floor(centre - u_radius - 0.5)), ivec3(0));
    ivec3 hi = min(ivec3(ceil(centre + u_radius - 0.5)), ivec3(u_cells - 1));
    for (int k = lo.z; k <= hi.z; ++k)
        for (int j = lo.y; j <= hi.y; ++j)
            for (int i = lo.x; i <= hi.x; ++i) {
                float w = kernelW3d(u_kernel, distance(vec3(i, j, k) + 0.5, centre), u_radius);
                if (w <= 0.0) continue;
                int cell = 4 * ((k * u_cells + j) * u_cells + i);
                add(cell, w);
                add(cell + 1, w * u.x);
                add(cell + 2, w * u.y);
                add(cell + 3, w * u.z);
            }
}
