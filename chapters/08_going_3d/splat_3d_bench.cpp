#include "splat_3d_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "splat_3d.h"

namespace bench = sf::app::bench;

namespace going3d {

std::vector<SplatBenchSize> splatBenchSizes(bool quick) {
  std::vector<SplatBenchSize> sizes = {{"splat-48-16k", 48, 16384}};
  if (!quick) sizes.push_back({"splat-96-125k", 96, 125000});
  return sizes;
}

namespace {

constexpr float kRadius = 3;  // the paper's splat radius, cells

// `count` particles, one a cell in the corner block of the smallest cube that holds them
// (x fastest), each jittered in its cell; velocities uniform in [-1, 1).
void blockOfParticles(int n, int count, Points* x, Points* u) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> jitter(0, 1), speed(-1, 1);
  const int side = std::min(n, int(std::ceil(std::cbrt(double(count)) - 1e-9)));
  *x = Points(count, 3), *u = Points(count, 3);
  for (int p = 0; p < count; ++p) {
    const int cell[3] = {p % side, (p / side) % side, p / (side * side)};
    for (int a = 0; a < 3; ++a) (*x)(p, a) = (float(cell[a] % n) + jitter(rng)) / float(n), (*u)(p, a) = speed(rng);
  }
}

struct Way {
  std::string name;
  Method method;
  bool fixedPoint;
};

}  // namespace

bench::Table splat3dBenchTable(bench::Bench& b, const std::vector<SplatBenchSize>& sizes) {
  bench::Table table({"config", "grid", "particles", "method", "radius", "splat_ms", "splat_wall_ms", "ns_per_particle", "normalise_ms"});
  const AtomicsSupport atomics = splatting::atomicsSupport(b.context.info());
  std::vector<Way> ways = {{"rasterizer", Method::Rasterizer, false}};
  if (atomics.floatAdd) ways.push_back({"atomics-float", Method::Atomics, false});
  if (atomics.compute && (!atomics.floatAdd || !b.options.quick)) ways.push_back({"atomics-fixed", Method::Atomics, true});
  if (!atomics.compute) table.note("no atomics rows: " + atomics.why);

  for (const SplatBenchSize& size : sizes) {
    Points x, u;
    blockOfParticles(size.grid, size.particles, &x, &u);
    sf::gl::ParticleSet particles({size_t(size.particles), 3, {}, "bench particles"});
    particles.upload(x, u);
    Splatter3d splatter(b.shaders, size.grid, sf::gl::Precision::F32, atomics);
    double normaliseMs = -1;
    std::string fastest;
    double fastestMs = 0;
    for (const Way& way : ways) {
      Splat3dOptions o;
      o.method = way.method, o.fixedPoint = way.fixedPoint, o.radius = kRadius;
      const bench::Timing t = bench::measure([&] { splatter.accumulate(particles, o); }, b.options);
      if (normaliseMs < 0) normaliseMs = bench::measure([&] { splatter.normalise(); }, b.options).gpuMs;
      table.add({size.config, double(size.grid), double(size.particles), way.name, double(kRadius), t.gpuMs, t.wallMs,
                 t.gpuMs * 1e6 / size.particles, normaliseMs});
      if (fastest.empty() || t.wallMs < fastestMs) fastest = way.name, fastestMs = t.wallMs;
    }
    char line[200];
    std::snprintf(line, sizeof line, "%s (%d^3, %d particles, radius %g): fastest %s, %.3g ms wall a splat", size.config.c_str(),
                  size.grid, size.particles, double(kRadius), fastest.c_str(), fastestMs);
    table.note(line);
  }
  return table;
}

}  // namespace going3d
