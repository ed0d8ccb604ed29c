#include "cpu_loop.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace splatting {

CpuLoopSplat::CpuLoopSplat(int n, int threads) : n_(n) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  partial_.assign(size_t(threads), std::vector<float>(size_t(3) * n * n));
  sum_.assign(size_t(3) * n * n, 0.f);
}

void CpuLoopSplat::run(const Points& x, const Points& u, Kernel kernel, float l) {
  const int count = int(x.rows()), n = n_, threads = int(partial_.size());
  // Each thread: a slice of the particles into its own grid, so no two threads write one cell.
  auto splatSlice = [&](int t) {
    std::vector<float>& grid = partial_[size_t(t)];
    std::fill(grid.begin(), grid.end(), 0.f);
    for (int p = count * t / threads, end = count * (t + 1) / threads; p < end; ++p) {
      const float cx = x(p, 0) * n, cy = x(p, 1) * n, up = u(p, 0), vp = u(p, 1);
      // The cells whose centres can lie within l of the particle, clipped to the grid.
      const int i0 = std::max(0, int(std::floor(cx - l - 0.5f))), i1 = std::min(n - 1, int(std::ceil(cx + l - 0.5f)));
      const int j0 = std::max(0, int(std::floor(cy - l - 0.5f))), j1 = std::min(n - 1, int(std::ceil(cy + l - 0.5f)));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const float dx = i + 0.5f - cx, dy = j + 0.5f - cy, r2 = dx * dx + dy * dy;
          if (r2 >= l * l) continue;  // the box's corners, beyond l: no kernel to evaluate
          const float w = kernelW(kernel, std::sqrt(r2), l);
          if (w <= 0.f) continue;
          float* cell = &grid[size_t(3) * (size_t(j) * n + i)];
          cell[0] += w, cell[1] += w * up, cell[2] += w * vp;
        }
    }
  };
  // Then each thread adds a slice of the cells over every thread's grid.
  auto sumSlice = [&](int t) {
    const size_t size = sum_.size(), from = size * t / threads, to = size * (t + 1) / threads;
    for (size_t k = from; k < to; ++k) {
      float s = 0;
      for (const std::vector<float>& grid : partial_) s += grid[k];
      sum_[k] = s;
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < threads; ++t) helpers.emplace_back(splatSlice, t);
  splatSlice(0);
  for (std::thread& h : helpers) h.join();
  helpers.clear();
  for (int t = 1; t < threads; ++t) helpers.emplace_back(sumSlice, t);
  sumSlice(0);
  for (std::thread& h : helpers) h.join();
}

Splat CpuLoopSplat::splat(float mass) const {
  Splat s{Grid::Zero(n_, n_), Grid::Zero(n_, n_), Grid::Zero(n_, n_), Grid::Zero(n_, n_)};
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i) {
      const float* cell = &sum_[size_t(3) * (size_t(j) * n_ + i)];
      s.weight(j, i) = cell[0], s.momentumU(j, i) = cell[1], s.momentumV(j, i) = cell[2];
      s.density(j, i) = mass * cell[0];
    }
  return s;
}

}  // namespace splatting
