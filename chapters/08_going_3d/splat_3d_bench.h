// Chapter 08's 3D splat timed per method: rows for the chapter's benchmark (./course bench 08,
// whose program calls splat3dBenchTable). Timings are the benchmark's, never a test's.
//
// One splat is the accumulation of a method (every particle's W3 added into "splat"), timed
// alone (bench::measure: the medians of GL_TIME_ELAPSED and of the wall clock to glFinish); the
// normalise pass after it is a full-grid layered pass whose cost does not depend on the
// particles, timed once a size and reported beside it. The particles: about one a cell (the
// course's heuristic) in a block in the corner of the box, as a dam break starts, jittered in
// their cells, velocities uniform in [-1, 1); the paper's radius 3 and kernel.
//   rasterizer     the layered quads (2 ceil(l) + 1 layers a particle), additive blending
//   atomics-float  an invocation a particle, float atomicAdd (where GL_NV_shader_atomic_float)
//   atomics-fixed  the same in int32 (where there is compute, beside the float one in a full run)
// Sizes (config): splat-48-16k, 48^3 with 16,384 particles (the liquid's llvmpipe target) and
// splat-96-125k, 96^3 with 125,000 (the paper's 3D liquid); --quick times the first alone.
#pragma once

#include <string>
#include <vector>

#include "app/bench.h"

namespace going3d {

struct SplatBenchSize {
  std::string config;  // the `config` column
  int grid = 0;        // n: the grid is n^3
  int particles = 0;
};
std::vector<SplatBenchSize> splatBenchSizes(bool quick);

// Columns: config, grid, particles, method, radius, splat_ms, splat_wall_ms, ns_per_particle,
// normalise_ms; one row per size and method the context has, and a note per size naming the
// fastest method by wall time.
sf::app::bench::Table splat3dBenchTable(sf::app::bench::Bench& b, const std::vector<SplatBenchSize>& sizes);

}  // namespace going3d
