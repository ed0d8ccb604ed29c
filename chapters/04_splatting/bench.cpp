// Chapter 04's benchmark: what a splat costs, by method, radius and particle count.
//
// One splat is the accumulation pass of a method — every particle's kernel added into the
// "splat" field — timed alone (GL_TIME_ELAPSED, median of several runs); the normalise pass
// after it is a full-grid pass whose cost does not depend on the particles, timed once per grid
// and reported beside it (normalise_ms). The methods:
//   rasterizer     a geometry-shader quad of (2l + 1)^2 cells per particle, additive blending:
//                  bounded by fill rate, the fragments shaded and blended (~(2l + 1)^2 N)
//   atomics-float  a compute invocation per particle, float atomicAdd into every cell of its disk
//   atomics-fixed  the same with int32 atomics (fixed point, 1/65536): order-free sums
//   gather         a counting sort of the particles into bins (one a cell), then an invocation
//                  per two cells summing the particles of the (2 ceil(l + 1/2) - 1)^2 bins around them
//   cpu-loop       not a GPU method: the same sums by a plain loop on the CPU, threaded over its
//                  cores (cpu_loop.h), timed on the same particles in the same run. Its splat_ms
//                  is its wall time; every row's vs_cpu_loop is its splat_wall_ms over the loop's.
//                  On llvmpipe both run on the same cores, so a ratio above 1 is what a method's
//                  layout of the work costs on them; on a GPU it is what the GPU buys.
//   gather:sort    the gather's two stages timed alone at the paper's configuration: the
//   gather:sum     counting sort (four passes) and the sum of each cell's bins (wall time only)
// Atomics are bounded by the atomic adds (4 per cell reached, ~pi l^2 N) and by contention:
// invocations that add to the same cell at once wait for each other, so a dense clump of
// particles may cost more than the same number spread out. The gather pays for its sort at
// every radius, and tests ~(2l + 1)^2 particles a cell for the ~pi l^2 that count. The `layout` column says which:
//   uniform   particles uniform over the whole domain (N / n^2 per cell on average)
//   clump     the same number in a disk of radius 0.1 at the centre (~32 a cell at 65,536)
//
//   ./course bench 04            256^2; radius 1 to 5 at 16k, 65k, 262k and 1M particles
//   ./course bench 04 --quick    256^2; radius 1, 3 and 5 at 16k particles, radius 3 at 65k,
//                                the median of 3 runs: under a minute on llvmpipe
//
// The notes under the table say, for each particle count, which method is the fastest at each
// radius and where one overtakes another, and the time of the paper's configuration (65,536
// particles at radius 3 on 256^2) against chapter 05's budget of 15 ms a splat, which lets the
// liquid run at 30 steps a second. A target, measured here and never asserted by a test.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "app/bench.h"
#include "cpu_loop.h"
#include "splatting.h"

namespace bench = sf::app::bench;
using splatting::Points;

namespace {

constexpr int kGrid = 256;             // the paper's 2D liquid grid
constexpr double kBudgetMs = 15;       // chapter 05's splat budget at 30 steps a second
constexpr int kPaperParticles = 65536; // the paper's 2D liquid: 65k particles, radius 3
constexpr double kPaperRadius = 3;

struct Way {
  std::string name;  // the `method` column
  splatting::Method method;
  std::string atomics;  // the `atomics` parameter ("" for the rasterizer)
};

// The chapter's solver, as `./course run 04` builds it, with no scene: the benchmark gives it its
// particles (setParticles) and calls the accumulation pass of the method alone.
struct Solver {
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<splatting::Splatting> sim;

  Solver(bench::Bench& b, const Way& way) {
    splatting::declareParameters(params);
    params.setNumber("resolution", kGrid);
    params.set("motion", "still");
    params.set("method", splatting::name(way.method));
    if (!way.atomics.empty()) params.set("atomics", way.atomics);
    sim = std::make_unique<splatting::Splatting>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
  const sf::gl::Pass& accumulate() const { return bench::findPass(sim->passes(), std::string("splat ") + splatting::name(sim->method())); }
};

// N particles from a fixed generator: uniform over the domain, or in a disk of radius 0.1 about
// the centre; velocities uniform in [-1, 1) (they cost the same whatever they are).
void particles(const std::string& layout, int n, Points* x, Points* u) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> unit(0, 1), speed(-1, 1);
  *x = Points(n, 2), *u = Points(n, 2);
  for (int p = 0; p < n; ++p) {
    if (layout == "uniform") {
      (*x)(p, 0) = unit(rng), (*x)(p, 1) = unit(rng);
    } else {  // uniform in the disk: radius sqrt(uniform) keeps the density flat
      const float r = 0.1f * std::sqrt(unit(rng)), a = 6.2831853f * unit(rng);
      (*x)(p, 0) = 0.5f + r * std::cos(a), (*x)(p, 1) = 0.5f + r * std::sin(a);
    }
    (*u)(p, 0) = speed(rng), (*u)(p, 1) = speed(rng);
  }
}

struct Row {
  std::string way, layout;
  int count;
  double radius, ms, wallMs;
};

// For each count (uniform layout), the fastest method at each radius, and the radii where the
// fastest changes: "65536 particles: atomics-fixed fastest at radius 1-2, rasterizer from 3 on".
void noteCrossovers(bench::Table& table, const std::vector<Row>& rows) {
  std::map<int, std::map<double, std::pair<std::string, double>>> fastest;  // count -> radius -> (way, ms)
  for (const Row& r : rows) {
    if (r.layout != "uniform") continue;
    auto& best = fastest[r.count][r.radius];
    if (best.first.empty() || r.ms < best.second) best = {r.way, r.ms};
  }
  for (const auto& [count, byRadius] : fastest) {
    std::string line = std::to_string(count) + " particles, fastest:";
    std::string current;
    double from = 0, last = 0;
    auto close = [&] {
      char span[64];
      if (from == last) std::snprintf(span, sizeof span, " %s at radius %g;", current.c_str(), from);
      else std::snprintf(span, sizeof span, " %s at radius %g-%g;", current.c_str(), from, last);
      line += span;
    };
    for (const auto& [radius, best] : byRadius) {
      if (best.first != current) {
        if (!current.empty()) close();
        current = best.first, from = radius;
      }
      last = radius;
    }
    close();
    line.pop_back();
    table.note(line);
  }
}

// The paper's configuration against the budget: the fastest method's time, and every method's.
void noteBudget(bench::Table& table, const std::vector<Row>& rows) {
  std::string each, best;
  double bestMs = 0;
  for (const Row& r : rows) {
    if (r.layout != "uniform" || r.count != kPaperParticles || r.radius != kPaperRadius) continue;
    char ms[64];
    std::snprintf(ms, sizeof ms, "%s%s %.3g ms", each.empty() ? "" : ", ", r.way.c_str(), r.ms);
    each += ms;
    if (best.empty() || r.ms < bestMs) best = r.way, bestMs = r.ms;
  }
  if (best.empty()) return;
  char line[320];
  std::snprintf(line, sizeof line, "65536 particles at radius 3 on 256^2: fastest %s, %.3g ms a splat, %s the %g ms budget (%s)",
                best.c_str(), bestMs, bestMs <= kBudgetMs ? "within" : "over", kBudgetMs, each.c_str());
  table.note(line);
}

// The paper's configuration against the plain CPU loop: "cpu-loop 7.5 ms on 2 threads; fastest
// GPU method gather 7.1 ms wall, 0.95 of it". (Wall times: the loop has no other.)
void noteCpuLoop(bench::Table& table, int threads, const std::vector<Row>& rows,
                 const std::map<std::tuple<std::string, int, double>, double>& cpuLoopMs) {
  const auto loop = cpuLoopMs.find({"uniform", kPaperParticles, kPaperRadius});
  if (loop == cpuLoopMs.end()) return;
  const Row* best = nullptr;
  for (const Row& r : rows)
    if (r.layout == "uniform" && r.count == kPaperParticles && r.radius == kPaperRadius && (!best || r.wallMs < best->wallMs)) best = &r;
  char line[320];
  std::snprintf(line, sizeof line, "65536 particles at radius 3 on 256^2: cpu-loop %.3g ms on %d threads; fastest GPU method %s, %.3g ms wall, %.2f of it",
                loop->second, threads, best ? best->way.c_str() : "none", best ? best->wallMs : 0.0, best ? best->wallMs / loop->second : 0.0);
  table.note(line);
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table({"method", "layout", "particles", "radius", "grid", "splat_ms", "splat_wall_ms", "ns_per_particle",
                      "normalise_ms", "vs_cpu_loop"});
  const bool quick = b.options.quick;
  // The uniform layout: every radius at every count (quick: at 16k, and the paper's radius at
  // 65k); the clump at the paper's count and radius, where contention shows.
  const std::vector<std::tuple<std::string, int, double>> cases = [&] {
    std::vector<std::tuple<std::string, int, double>> list;
    for (int count : quick ? std::vector<int>{16384} : std::vector<int>{16384, 65536, 262144, 1048576})
      for (double radius : quick ? std::vector<double>{1, 3, 5} : std::vector<double>{1, 2, 3, 4, 5})
        list.push_back({"uniform", count, radius});
    if (quick) list.push_back({"uniform", kPaperParticles, kPaperRadius});
    list.push_back({"clump", kPaperParticles, kPaperRadius});
    return list;
  }();

  std::vector<Way> ways = {{"rasterizer", splatting::Method::Rasterizer, ""}};
  const splatting::AtomicsSupport atomics = splatting::atomicsSupport(b.context.info());
  if (atomics.floatAdd) ways.push_back({"atomics-float", splatting::Method::Atomics, "float"});
  if (atomics.compute) ways.push_back({"atomics-fixed", splatting::Method::Atomics, "fixed"});
  if (atomics.compute) ways.push_back({"gather", splatting::Method::Gather, ""});
  if (!atomics.compute) std::printf("bench04: no atomics or gather rows: %s\n", atomics.why.c_str());

  // The plain CPU loop first, on every case the methods time.
  std::map<std::tuple<std::string, int, double>, double> cpuLoopMs;
  splatting::CpuLoopSplat cpuLoop(kGrid);
  for (const auto& c : cases) cpuLoopMs[c] = 0;
  for (auto& [c, ms] : cpuLoopMs) {
    const auto& [layout, count, radius] = c;
    Points x, u;
    particles(layout, count, &x, &u);
    bench::Options options = b.options;
    if (quick) options.repeats = std::min(options.repeats, 5);
    ms = bench::measure([&] { cpuLoop.run(x, u, splatting::Kernel::Exponential, float(radius)); }, options).wallMs;
  }

  std::vector<Row> rows;
  std::vector<std::vector<bench::Cell>> cells;
  std::string reads;  // each method's splat pass's read budget at the paper's configuration
  for (const auto& [c, ms] : cpuLoopMs) {
    const auto& [layout, count, radius] = c;
    cells.push_back({std::string("cpu-loop"), layout, double(count), radius, double(kGrid), ms, ms, ms * 1e6 / count, std::string("-"), 1.0});
  }
  for (const Way& way : ways) {
    Solver solver(b, way);
    splatting::Splatting& sim = *solver.sim;

    int loaded = -1;
    std::string loadedLayout;
    double normaliseMs = 0;
    bool first = true;  // quick mode warms up once a method: its shaders compile on the first run
    for (const auto& [layout, count, radius] : cases) {
      if (count != loaded || layout != loadedLayout) {
        Points x, u;
        particles(layout, count, &x, &u);
        sim.setParticles(x, u);
        loaded = count, loadedLayout = layout;
        normaliseMs = bench::measure(bench::findPass(sim.passes(), "normalise").run, b.options).gpuMs;  // ~1 ms: cheap
      }
      solver.params.setNumber("radius", radius);
      // A million particles at radius 5 take seconds a splat on a CPU renderer: the largest
      // counts are timed fewer times (the median of 5 after 1 warm-up run) to keep the full run
      // within minutes, and quick mode takes the median of 3. Splats that long vary little.
      bench::Options options = b.options;
      if (count > kPaperParticles) options.repeats = std::min(options.repeats, 5), options.warmup = std::min(options.warmup, 1);
      if (quick) options.repeats = std::min(options.repeats, 3), options.warmup = first ? options.warmup : 0;
      first = false;
      const bench::Timing t = bench::measure(solver.accumulate().run, options);
      if (layout == "uniform" && count == kPaperParticles && radius == kPaperRadius)
        reads += (reads.empty() ? "" : "; ") + way.name + " " + sf::gl::readsNote(solver.accumulate()).substr(6);  // less "reads "
      rows.push_back({way.name, layout, count, radius, t.gpuMs, t.wallMs});
      const double loopMs = cpuLoopMs.at({layout, count, radius});
      cells.push_back({way.name, layout, double(count), radius, double(kGrid), t.gpuMs, t.wallMs, t.gpuMs * 1e6 / count, normaliseMs,
                       t.wallMs / loopMs});
    }
  }
  if (atomics.compute) {
    // The gather's two stages, each timed alone at the paper's configuration: what its time is spent on.
    Points x, u;
    particles("uniform", kPaperParticles, &x, &u);
    splatting::Splatter splatter(b.shaders, kGrid, sf::gl::Precision::F32, atomics);
    sf::gl::ParticleSet set({size_t(kPaperParticles), 2, {}, "bench particles"});
    set.upload(x, u);
    splatting::SplatOptions o;
    o.method = splatting::Method::Gather, o.radius = float(kPaperRadius);
    const double loopMs = cpuLoopMs.at({"uniform", kPaperParticles, kPaperRadius});
    for (const splatting::GatherStage& stage : splatter.gatherStages(set, o)) {
      const bench::Timing t = bench::measure(stage.run, b.options);
      // Wall time only: llvmpipe's timer query does not see compute work dispatched outside a pass.
      cells.push_back({"gather:" + stage.name, std::string("uniform"), double(kPaperParticles), kPaperRadius, double(kGrid),
                       std::string("-"), t.wallMs, std::string("-"), std::string("-"), t.wallMs / loopMs});
    }
  }
  for (auto& row : cells) table.add(std::move(row));
  table.note("the splat pass's reads by method, uniform " + std::to_string(kPaperParticles) + " at radius " + bench::fmt("%g", kPaperRadius) +
             " (gl::Reads, as --describe prints them): " + reads);
  noteCpuLoop(table, cpuLoop.threads(), rows, cpuLoopMs);
  noteCrossovers(table, rows);
  noteBudget(table, rows);
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"04", "chapter 04, what a splat costs: each method against radius and particle count"},
                    measureAll);
}
