// The gather splat's buffers (OpenGL 4.3), shared by its five compute passes: particles are
// binned by the cell they are in (particles outside the grid by the nearest edge cell), sorted
// into runs by a counting sort, and each cell then sums the particles of the bins around it, in
// a fixed order: the same sums every run, whatever the threads do. The sort carries each
// particle's position and velocity (and its mass factor) along, packed in bin order, so that the
// sum reads one record a particle, in order, and never follows an index.
layout(std430, binding = 0) readonly buffer Positions { float positions[]; };
layout(std430, binding = 1) readonly buffer Velocities { float velocities[]; };
layout(std430, binding = 4) buffer Counts { int counts[]; };    // particles per bin (n * n)
layout(std430, binding = 5) buffer Offsets { int offsets[]; };  // where each bin's run starts (n * n + 1)
layout(std430, binding = 6) buffer Bins { int bins[]; };        // each particle's bin
layout(std430, binding = 7) buffer Sorted { int sorted[]; };    // particle indices, bin by bin (in no order within a bin)
layout(std430, binding = 8) buffer Records { vec4 records[]; }; // x, y, u, v: bin by bin, index order within a bin
#if PARTICLE_MASS == 1
layout(std430, binding = 2) readonly buffer Masses { float masses[]; };
layout(std430, binding = 9) buffer SortedMasses { float sortedMasses[]; };  // the mass factors, as the records
#endif
uniform int u_count;
uniform int u_cells;

vec2 positionInCells(int p) { return vec2(positions[2 * p], positions[2 * p + 1]) * float(u_cells); }

int binOf(vec2 cell) {
    ivec2 b = clamp(ivec2(floor(cell)), ivec2(0), ivec2(u_cells - 1));
    return b.y * u_cells + b.x;
}
