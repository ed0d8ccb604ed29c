// The splat as a plain CPU loop written for speed: the benchmark's `cpu-loop` row, the peer every
// GPU method is timed against (book/04-splatting.md, "What it costs"). On llvmpipe the GPU
// methods run on the same CPU cores, so a method slower than this loop pays for the way its
// work is laid out, not for the work itself.
//
// The same sums as splatDirect (splatting_cpu.h: weight, momentum u and v, density m W), but
// each particle adds its kernel into the cells of its disk only, in flat arrays, and the
// particles are split among threads, each with a grid of its own, summed at the end. The twins
// are written to be read; this one to be fast, and checked against them (tests/04_splatting).
#pragma once

#include <vector>

#include "splatting_cpu.h"

namespace splatting {

class CpuLoopSplat {
 public:
  // An n x n grid, split over `threads` threads (0: every core the machine has).
  explicit CpuLoopSplat(int n, int threads = 0);

  // Positions and velocities as splatDirect takes them; the sums stay in the splatter for
  // splat() or for reading back.
  void run(const Points& positions, const Points& velocities, Kernel kernel, float l);
  // The last run's sums, density m times the weight (every particle of mass m).
  Splat splat(float mass) const;
  int threads() const { return int(partial_.size()); }

 private:
  int n_;
  std::vector<std::vector<float>> partial_;  // per thread: weight, momentum u, momentum v a cell, x fastest
  std::vector<float> sum_;                   // the threads' grids added
};

}  // namespace splatting
