#include "splat_3d_cpu.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace going3d {

double kernelNormalisation3d(Kernel kernel) {
  const double pi = 3.141592653589793, e = 2.718281828459045;
  // Exponential: the integral of 4 pi q^2 (e^(1 - q) - 1) / (e - 1) over [0, 1], with that of
  // q^2 e^(1 - q) = 2e - 5 (twice by parts) and of q^2 = 1/3, is 4 pi (2e - 16/3) / (e - 1).
  // Cubic spline: 4 pi (19/960 + 11/960) = pi / 8 over the two pieces.
  return kernel == Kernel::Exponential ? 3 * (e - 1) / (8 * pi * (3 * e - 8)) : 8 / pi;
}

float kernelW3d(Kernel kernel, float r, float l) {
  return float(kernelNormalisation3d(kernel)) / (l * l * l) * splatting::kernelW(kernel, r, l);
}

float weightGuard3d(Kernel kernel, float l) { return splatting::kWeightGuard * kernelW3d(kernel, 0.0f, l); }

namespace {

Splat3d zeros(int n) { return {Volume(n, n, n), Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)}; }

void checkShapes(const Points& x, const Points& u) {
  if (x.cols() != 3 || u.cols() != 3 || u.rows() != x.rows())
    throw std::invalid_argument("splat 3D: positions and velocities must both be N x 3 (got " + std::to_string(x.rows()) + " x " +
                                std::to_string(x.cols()) + " and " + std::to_string(u.rows()) + " x " + std::to_string(u.cols()) + ")");
}

// Every cell (i, j, k) of the box around particle p (centre in cells) that W3 can reach, with
// its distance in cells: a cell more than l + 1 cells away along an axis is beyond the support.
template <class Visit>
void eachCellNear(const float centre[3], float l, int n, const Visit& visit) {
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, int(std::floor(centre[a] - l - 1)));
    hi[a] = std::min(n - 1, int(std::ceil(centre[a] + l)));
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const float dx = (float(i) + 0.5f) - centre[0], dy = (float(j) + 0.5f) - centre[1], dz = (float(k) + 0.5f) - centre[2];
        visit(i, j, k, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
}

}  // namespace

Splat3d splatDirect3d(const Points& x, const Points& u, Kernel kernel, float l, int n) {
  checkShapes(x, u);
  Splat3d s = zeros(n);
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float centre[3] = {x(p, 0) * float(n), x(p, 1) * float(n), x(p, 2) * float(n)};
    eachCellNear(centre, l, n, [&](int i, int j, int k, float r) {
      const float w = kernelW3d(kernel, r, l);
      s.weight(i, j, k) += w;
      s.momentumU(i, j, k) += w * u(p, 0);
      s.momentumV(i, j, k) += w * u(p, 1);
      s.momentumW(i, j, k) += w * u(p, 2);
    });
  }
  return s;
}

Grid3d normalise3d(const Splat3d& s, float mass, float guard) {
  const int n = s.weight.nx;
  Grid3d g{Volume(n, n, n), Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)};
  for (Eigen::Index c = 0; c < s.weight.values.size(); ++c) {
    const float w = s.weight.values[c];
    g.density.values[c] = mass * w;
    if (w < guard) continue;  // too little weight to say: no velocity
    g.u.values[c] = s.momentumU.values[c] / w;
    g.v.values[c] = s.momentumV.values[c] / w;
    g.w.values[c] = s.momentumW.values[c] / w;
  }
  return g;
}

std::int32_t toFixed3d(float value) { return std::int32_t(std::floor(value * float(kFixedScale3d) + 0.5f)); }

Splat3d splatFixed3d(const Points& x, const Points& u, Kernel kernel, float l, int n) {
  checkShapes(x, u);
  std::vector<std::int64_t> sums(size_t(4) * n * n * n, 0);  // 64 bits: an overflow of 32 shows as a mismatch
  Splat3d s = zeros(n);
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float centre[3] = {x(p, 0) * float(n), x(p, 1) * float(n), x(p, 2) * float(n)};
    eachCellNear(centre, l, n, [&](int i, int j, int k, float r) {
      const float w = kernelW3d(kernel, r, l);
      if (w <= 0.0f) return;
      std::int64_t* c = &sums[size_t(s.weight.index(i, j, k)) * 4];
      c[0] += toFixed3d(w);
      c[1] += toFixed3d(w * u(p, 0));
      c[2] += toFixed3d(w * u(p, 1));
      c[3] += toFixed3d(w * u(p, 2));
    });
  }
  Volume* channel[4] = {&s.weight, &s.momentumU, &s.momentumV, &s.momentumW};
  for (size_t c = 0; c < s.weight.size(); ++c)
    for (int q = 0; q < 4; ++q) channel[q]->values[Eigen::Index(c)] = float(double(sums[4 * c + size_t(q)]) / kFixedScale3d);
  return s;
}

}  // namespace going3d
