// Chapter 04's kernel shapes (04_splatting/kernels.glsl: f, 1 at r = 0 and 0 from r = l) made 3D:
// normalised over the ball of radius l, W3(r, l) = sigma3 / l^3 f(r, l) in 1 / cells^3, so that a
// particle's splat sums to 1 over the cells. sigma3 and where it comes from: splat_3d_cpu.h.
#include "04_splatting/kernels.glsl"

// 1 over the integral of f(|q|, 1) over the unit ball: 0 the paper's exponential, 1 the cubic spline.
float kernelNormalisation3d(int kernel) {
    const float e = 2.718281828459045, pi = 3.141592653589793;
    return kernel == 0 ? 3.0 * (e - 1.0) / (8.0 * pi * (3.0 * e - 8.0)) : 8.0 / pi;
}

float kernelW3d(int kernel, float r, float l) {
    return kernelNormalisation3d(kernel) / (l * l * l) * kernelW(kernel, r, l);
}
