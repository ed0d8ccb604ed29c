#version 430 core
// The atomics splat (OpenGL 4.3): one invocation per particle adds its kernel into every cell of
// its disk in a storage buffer of 4 values a cell (weight, momentum u, v; the fourth is left for
// resolve.comp, which makes the density m * weight: one atomic fewer a cell, and no overflow of
// a heavy particle's density in fixed point), x fastest.
// PARTICLE_MASS 1: each particle has a mass factor m_p (masses[], SplatOptions::massQuantity),
// and the fourth value sums m_p W, in the units of the others; resolve.comp multiplies it by m.
// (m_p W, not m m_p W: a large m still cannot overflow it.)
// FIXED_POINT 0: float atomicAdd (GL_NV_shader_atomic_float). FIXED_POINT 1: each contribution
// rounded to a multiple of 1 / FIXED_SCALE and added as an int32 (splatting_cpu.h: the error
// and the overflow bound). The order of float additions is whatever the threads make it: the
// sums agree with any other order to rounding only. Integer sums do not depend on the order.
#if FIXED_POINT == 0
#extension GL_NV_shader_atomic_float : require
#endif
#include "04_splatting/kernels.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Velocities { float velocities[]; };
#if PARTICLE_MASS == 1
layout(std430, binding = 2) readonly buffer Masses { float masses[]; };
#endif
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
    vec2 centre = vec2(positions[2 * p], positions[2 * p + 1]) * float(u_cells);
    vec2 u = vec2(velocities[2 * p], velocities[2 * p + 1]);
#if PARTICLE_MASS == 1
    float mass = masses[p];  // read once, not in every cell of the disk
#endif
    // The cells whose centres (i + 0.5, j + 0.5) can lie within l of the particle, clipped to the grid.
    ivec2 lo = max(ivec2(floor(centre - u_radius - 0.5)), ivec2(0));
    ivec2 hi = min(ivec2(ceil(centre + u_radius - 0.5)), ivec2(u_cells - 1));
    for (int j = lo.y; j <= hi.y; ++j)
        for (int i = lo.x; i <= hi.x; ++i) {
            float w = kernelW(u_kernel, distance(vec2(i, j) + 0.5, centre), u_radius);
            if (w <= 0.0) continue;
            int cell = 4 * (j * u_cells + i);
            add(cell, w);
            add(cell + 1, w * u.x);
            add(cell + 2, w * u.y);
#if PARTICLE_MASS == 1
            add(cell + 3, w * mass);
#endif
        }
}
