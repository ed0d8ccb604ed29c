// The kernels of chapter 04 (splatting_cpu.h has their formulas and their CPU twins), chosen by
// `kernel`: 0 the paper's exponential (kernel.glsl, exercise 04.1), 1 the cubic B-spline. Both are
// written without branches (a choice of two values, not of two paths).
#include "04_splatting/kernel.glsl"

// Monaghan's cubic spline stretched to support l, W(0) = 1: q = r / l,
//   1 - 6 q^2 + 6 q^3 for q <= 1/2,  2 (1 - q)^3 for 1/2 < q < 1,  0 beyond.
float cubicSplineW(float r, float l) {
    float q = r / l;
    float s = max(1.0 - q, 0.0);
    return q <= 0.5 ? 1.0 - 6.0 * q * q + 6.0 * q * q * q : 2.0 * s * s * s;
}

float kernelW(int kernel, float r, float l) {
    return kernel == 0 ? exponentialW(r, l) : cubicSplineW(r, l);
}
