// Exercise 02.2: one Jacobi iteration of the projection. (This file stands in for
// shaders/02_density_pressure/jacobi.glsl when you run with --learner or ./course check.)
// exercises/02_density_pressure/README.md says what to do (and why the stencil is not the one
// you may know); ./course hint 02.2 helps, a little more each time you ask.
#include "02_density_pressure/gas.glsl"

// [listing jacobi]
// jacobi.frag calls this once per cell and iteration: the new value of phi at cell c, from the
// current phi and the divergence D u of the velocity (texelFetch(divergence, c, 0).r), so that
// after enough iterations L phi = D u, where L is the divergence of the central gradient.
// Read phi with scalarAt(phi, cell), which mirrors the grid in its walls.
//
// TODO: solve the stencil of L for the middle cell.
float jacobiStep(sampler2D phi, sampler2D divergence, ivec2 c, float dx) {
    return scalarAt(phi, c);  // TODO: phi unchanged
}
// [/listing]
