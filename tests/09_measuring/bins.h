// The neighbour grid's cell lists as the tests judge them: a brute-force binning (every cell
// tests every particle) and the counting sort's lists as sets, each cell's particles in
// increasing order (the order within a cell is whatever the atomics handed out).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "wcsph_cpu.h"

namespace measuring::test {

// In the float arithmetic the solver's cell uses: x * across, floored, clamped to the grid.
inline std::vector<std::vector<int>> bruteForceBins(const Points& x, int across) {
  std::vector<std::vector<int>> bins(static_cast<size_t>(across) * static_cast<size_t>(across));
  for (int cj = 0; cj < across; ++cj)
    for (int ci = 0; ci < across; ++ci)
      for (int p = 0; p < int(x.rows()); ++p) {
        const float fx = std::floor(x(p, 0) * float(across)), fy = std::floor(x(p, 1) * float(across));
        const int i = fx < 0 ? 0 : fx > float(across - 1) ? across - 1 : int(fx);
        const int j = fy < 0 ? 0 : fy > float(across - 1) ? across - 1 : int(fy);
        if (i == ci && j == cj) bins[size_t(cj * across + ci)].push_back(p);
      }
  return bins;
}

inline std::vector<std::vector<int>> listsOf(const CellLists& l, int cells) {
  std::vector<std::vector<int>> bins(static_cast<size_t>(cells));
  for (int c = 0; c < cells; ++c) {
    for (int s = l.start[size_t(c)]; s < l.start[size_t(c) + 1]; ++s) bins[size_t(c)].push_back(l.sorted[size_t(s)]);
    std::sort(bins[size_t(c)].begin(), bins[size_t(c)].end());
  }
  return bins;
}

inline Points pointsOf(const std::vector<float>& xy) {
  Points p(Eigen::Index(xy.size() / 2), 2);
  std::copy(xy.begin(), xy.end(), p.data());
  return p;
}

}  // namespace measuring::test
