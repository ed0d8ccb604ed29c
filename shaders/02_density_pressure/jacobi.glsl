// One Jacobi iteration of the projection's Poisson equation L phi = div, where L = D G is the
// divergence of the central gradient: on this collocated grid, the five-point stencil over
// cells two apart, (phi[i+2] + phi[i-2] + phi[j+2] + phi[j-2] - 4 phi) / (4 dx^2), phi mirrored
// beyond the walls (chapters/02_density_pressure/density_pressure_cpu.h says why).
#include "02_density_pressure/gas.glsl"

// [listing jacobi]
// Solve the stencil for the middle cell, with the neighbours' current values.
float jacobiStep(sampler2D phi, sampler2D divergence, ivec2 c, float dx) {
    float far = scalarAt(phi, c + 2 * EAST) + scalarAt(phi, c + 2 * WEST) + scalarAt(phi, c + 2 * NORTH) +
                scalarAt(phi, c + 2 * SOUTH);
    return 0.25 * far - dx * dx * texelFetch(divergence, c, 0).r;
}
// [/listing]
