// Chapter 09's WCSPH passes share this (OpenGL 4.3 compute): the particle buffers, the neighbour
// grid's buffers, the kernel and the cell a position falls in. wcsph_cpu.h writes each out as
// its CPU twin. Storage (std430, one entry a particle unless said): positions and velocities as
// the particle set binds them (x0 y0 x1 y1 ...), the counting sort's counts and start (a cell's
// each; start has cells + 1), each particle's cell and rank, the sorted indices, the density and
// the acceleration (two floats a particle).
layout(std430, binding = 0) buffer Positions { float positions[]; };
layout(std430, binding = 1) buffer Velocities { float velocities[]; };
layout(std430, binding = 4) buffer Counts { int counts[]; };
layout(std430, binding = 5) buffer Start { int start[]; };
layout(std430, binding = 6) buffer CellOf { int cellOfParticle[]; };
layout(std430, binding = 7) buffer Rank { int rank[]; };
layout(std430, binding = 8) buffer Sorted { int sorted[]; };
layout(std430, binding = 9) buffer Density { float density[]; };
layout(std430, binding = 10) buffer Acceleration { float acceleration[]; };

uniform int u_count;   // particles
uniform int u_across;  // the neighbour grid's cells across (and up); each 1 / u_across wide, >= 2h

vec2 positionOf(int p) { return vec2(positions[2 * p], positions[2 * p + 1]); }
vec2 velocityOf(int p) { return vec2(velocities[2 * p], velocities[2 * p + 1]); }

// The cell of x, clamped to the grid: a particle outside the box is binned at the nearest edge.
ivec2 cellOf(vec2 x) { return clamp(ivec2(floor(x * float(u_across))), ivec2(0), ivec2(u_across - 1)); }

// Wendland's C2 kernel with its 2D normalisation 7 / (4 pi h^2), support 2h, and dW/dr.
const float kSigma = 7.0 / (4.0 * 3.14159265358979);
float kernelW(float r, float h) {
    float q = r / h;
    if (q >= 2.0) return 0.0;
    float t = 1.0 - 0.5 * q;
    return kSigma / (h * h) * t * t * t * t * (2.0 * q + 1.0);
}
float kernelDW(float r, float h) {
    float q = r / h;
    if (q >= 2.0) return 0.0;
    float t = 1.0 - 0.5 * q;
    return kSigma / (h * h * h) * (-5.0 * q) * t * t * t;
}
