// Chapter 05's benchmark: steps per second of the paper's 2D liquid, the 65,536-particle dam break
// on 256^2 (scenes/dam_break.toml: 8 particles a cell in the a x 2a column, splat radius 3), split
// by pass and by splat method, and what r, the splat radius, the particles per cell and the
// Jacobi iterations cost.
//
// Each row is a fresh solver built as `./course run 05 --scene dam_break` builds it (the chapter's
// parameters and effects at their defaults, the scene's [params], then the row's settings), run
// `warmup` steps, then `repeats` steps timed one by one: step_wall_ms is the median wall-clock time
// of PicFlip::step() up to glFinish (the dt limits pass reads the grid back, so this is what a run
// pays), step_ms the median of the GPU time its passes' own timers give (the PassList's, as the
// panel shows them), each <pass>_ms the median of that pass alone, and steps_per_s = 1000 /
// step_wall_ms. step_cpu_ms is the CPU time the process spent in the step, all its threads: on
// llvmpipe, whose rendering threads are the process's, the step's work whatever else the machine
// runs; on a shared machine the wall time grows with the load and this does not. The liquid moves while it is timed: a few steps from the column at rest, where
// every particle is still in the column.
//
// Rows (the `config` column):
//   dam-break-65k                 the fastest splat method at the scene's settings: the row
//   splat-<method>                the other methods (rasterizer-instanced, rasterizer-geometry,
//                                 atomics-float or atomics-fixed, gather: those the context has)
//   r-<r>                         the blend's PIC share r = 0, 1 (0.05 is dam-break-65k)
//   radius-<l>                    the splat radius l = 1, 2, 4, 5, 6 cells (3 is dam-break-65k)
//   ppc-<n>                       1, 2, 4 particles a cell in the same column (8 is dam-break-65k)
//   jacobi-<n>                    the projection effect with 10, 40 iterations (off is dam-break-65k)
// All sweeps use the fastest method. Columns: config, method, particles, grid, radius,
// particles_per_cell, r, jacobi (0: the projection off), steps (timed), texture_bytes, step_ms,
// step_wall_ms, step_cpu_ms, steps_per_s, then dt_limits_ms, splat_ms (the accumulation of whichever method),
// normalise_ms, forces_ms, walls_ms, projection_ms (its divergence, jacobi and project passes;
// '-' when off), blend_ms, move_ms; then look_ms, the median GPU time of the look's picture passes
// (display = look: blur x, blur y, depth, shade; PicFlip::picturePasses) drawing the row's state
// at kLookPixels^2 after its timed steps, and look_over_step = look_ms / step_ms: what a picture
// costs beside a step (the method rows only; '-' in the sweeps, whose picture is the same).
//
// And OUT/05-compressibility.csv, what compressibility buys (bench::sweepStiffness): k swept on
// the dam break (quick: on 64^2 to Martin & Moyce's T = 1.219; full: on 128^2 to T = 1.997), each
// run's realtime factor beside its density error, Mach number and front against the experiment;
// then the real-time frontier.
//
// The target, dam-break-65k at 30 steps/s or more on llvmpipe, is printed as met or
// missed under the table, never asserted (on llvmpipe the GPU timer measures its CPU threads).
//
//   ./course bench 05            every row above; 3 warm-up and 20 timed steps a row (--warmup, --repeats)
//   ./course bench 05 --quick    the methods (atomics in one kind only), then the cheaper end of each
//                                sweep: r 1, radius 1, ppc 1, jacobi 10 (a 65k step takes about half a
//                                second on a loaded 2-core llvmpipe); 1 warm-up and 5 timed steps a
//                                row, --warmup 0 --repeats 1 for a smoke run of seconds
//   bench05_pic_flip_liquid --atlas [--quick]   the dam break for ./course atlas (tools/atlas): OUT/05-atlas.csv
#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/scene.h"
#include "gl/canvas.h"
#include "gl/paths.h"
#include "pic_flip.h"

namespace bench = sf::app::bench;
using bench::fmt;

namespace {

const char* kScene = "chapters/05_pic_flip_liquid/scenes/dam_break.toml";
constexpr double kTargetStepsPerS = 30;  // the issue's, on llvmpipe
const std::string kNone = "-";

// The per-pass columns, in pass order, and which passes each sums.
const std::vector<std::string> kPassColumns = {"dt_limits_ms", "splat_ms", "normalise_ms", "forces_ms",
                                               "walls_ms",     "projection_ms", "blend_ms", "move_ms"};
std::string passColumn(const std::string& pass) {
  if (pass == "dt limits") return "dt_limits_ms";
  if (pass.rfind("splat ", 0) == 0) return "splat_ms";
  if (pass == "normalise" || pass == "forces" || pass == "walls" || pass == "blend" || pass == "move") return pass + "_ms";
  if (pass == "divergence" || pass == "jacobi" || pass == "project") return "projection_ms";
  // A pass the table has no column for would vanish from the split unseen: say so instead.
  throw std::logic_error("bench05: no column for the pass '" + pass + "'");
}

using Method = splatting::MethodSettings;  // a splat method and the --sets that choose it

// The look's picture is timed at this size, a square window's (the box is square).
constexpr int kLookPixels = 1024;

// One row's solver: chapter 05 as its program builds it for the dam-break scene.
struct Solver {
  sf::app::Chapter chapter = pic_flip::chapter();
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<pic_flip::PicFlip> sim;

  Solver(bench::Bench& b, const std::vector<std::string>& sets) : scene(sf::app::Scene::load(sf::sourceRoot() / kScene)) {
    chapter.declareAll(params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    sim = std::make_unique<pic_flip::PicFlip>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

struct Row {
  std::string config, method;
  double particles = 0, radius = 0, perCell = 0, r = 0;
  int jacobi = 0;
  bench::StepTiming t;
  double lookMs = -1;  // the look's picture passes; < 0: not measured
};

std::vector<std::string> columns() {
  std::vector<std::string> c = {"config", "method", "particles", "grid", "radius", "particles_per_cell", "r", "jacobi",
                                "steps",  "texture_bytes", "step_ms", "step_wall_ms", "step_cpu_ms", "steps_per_s"};
  c.insert(c.end(), kPassColumns.begin(), kPassColumns.end());
  c.insert(c.end(), {"look_ms", "look_over_step"});
  return c;
}

Row measureRow(bench::Bench& b, const std::string& config, const Method& method, const std::vector<std::string>& sets,
               bench::Table& table, bool withLook = false) {
  std::vector<std::string> all = method.sets;
  all.insert(all.end(), sets.begin(), sets.end());
  if (withLook) all.push_back("display=look");
  Solver s(b, all);
  Row row{config, method.name};
  row.t = bench::timeSteps(*s.sim, b.options.warmup, b.options.repeats, passColumn);
  if (withLook) row.lookMs = bench::pictureMs(*s.sim, kLookPixels, kLookPixels, b.options.repeats);
  row.particles = double(s.sim->particles().size());
  row.radius = s.params.number("radius");
  row.perCell = s.params.number("particles_per_cell");
  row.r = s.params.number("r");
  row.jacobi = s.params.b("projection") ? s.params.i("jacobi") : 0;

  std::vector<bench::Cell> cells = {config, method.name, row.particles, double(s.sim->width()), row.radius, row.perCell, row.r,
                                    double(row.jacobi), double(row.t.steps),
                                    std::to_string(s.sim->textureBytes()),  // whole: %g would round it
                                    row.t.gpuMs, row.t.wallMs, row.t.cpuMs, 1000 / row.t.wallMs};
  for (const std::string& c : kPassColumns) {
    const auto it = row.t.passMs.find(c);
    cells.push_back(it == row.t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
  }
  cells.push_back(row.lookMs < 0 ? bench::Cell(kNone) : bench::Cell(row.lookMs));
  cells.push_back(row.lookMs < 0 ? bench::Cell(kNone) : bench::Cell(row.lookMs / row.t.gpuMs));
  table.add(cells);
  return row;
}

// "label v1 / v2 / v3: step a / b / c ms" over the rows of one sweep, the base row among them.
void noteSweep(bench::Table& table, const std::string& what, std::vector<std::pair<double, const Row*>> rows, const char* extra) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string values, wall, gpu, split;
  for (const auto& [v, row] : rows) {
    const bool first = values.empty();
    values += (first ? "" : " / ") + fmt("%g", v);
    wall += (first ? "" : " / ") + fmt("%.3g", row->t.wallMs);
    gpu += (first ? "" : " / ") + fmt("%.3g", row->t.gpuMs);
    if (extra) {
      const auto it = row->t.passMs.find(extra);
      split += (first ? "" : " / ") + (it == row->t.passMs.end() ? kNone : fmt("%.3g", it->second));
    }
  }
  std::string line = what + " " + values + ": step " + wall + " ms wall, " + gpu + " ms GPU";
  if (extra) line += ", " + std::string(extra) + " " + split;
  table.note(line);
}

// ---- what compressibility buys: k swept on the dam break against Martin & Moyce ----

// Two of Martin & Moyce's points (figure 3 for n^2 = 2, validation.md; tests/05 physics_test.cpp
// has the whole table): at T = t sqrt(2 g / a) the front is at Z = x_front / a. The column's
// width a is the scene's (a = 0.25, so the band surgeFront looks in is kFrontBand = a / 4).
struct MartinMoycePoint {
  double T, Z;
};
constexpr MartinMoycePoint kEarlyPoint = {1.219, 1.474}, kLatePoint = {1.997, 2.292};
constexpr double kColumnWidth = 0.25;

// The dam break from its start at stiffness k on an n^2 grid, by the splat method `method` (the
// fastest), on scenes/dam_break.toml with its grid set to n (64: dam_break_small.toml).
std::shared_ptr<sf::app::Simulation> damBreakAt(bench::Bench& b, const Method& method, double k, int n) {
  std::vector<std::string> sets = method.sets;
  sets.insert(sets.end(), {"k=" + fmt("%.17g", k), "resolution=" + std::to_string(n)});
  auto solver = std::make_shared<Solver>(b, sets);
  return std::shared_ptr<sf::app::Simulation>(solver, solver->sim.get());
}

// k on the dam break, each run to a point of Martin & Moyce's; the accuracy figures at its end:
// front_z (surgeFront over a) beside the experiment's martin_moyce_z at martin_moyce_t, and
// front_error = front_z / martin_moyce_z - 1. Full: from a tenth to ten times the default, on
// 128^2 (at 256^2 the stiffest run would take thousands of the paper's 65k steps), to T = 1.997.
// Quick (the book's): from a tenth to three times the default on 64^2 (dam_break_small's grid), to
// T = 1.219, so that the sweep takes seconds on llvmpipe.
void compressibilitySweep(bench::Bench& b, const Method& method) {
  Solver defaults(b, method.sets);
  const double k0 = defaults.params.number("k"), g = defaults.params.number("gravity");
  const bool quick = b.options.quick;
  const MartinMoycePoint point = quick ? kEarlyPoint : kLatePoint;
  bench::Sweep sweep;
  sweep.id = "05";
  sweep.scene = "the dam break";
  sweep.knob = "k";
  sweep.defaultValue = k0;
  sweep.values = bench::aroundDefault(k0, 10, quick ? 3 : 10);
  sweep.size = quick ? 64 : 128;
  sweep.frontierSizes = bench::doublingSizes(quick ? 256 : 512);
  sweep.make = [&b, method](double k, int n) { return damBreakAt(b, method, k, n); };
  sweep.until = [g, point](double) { return point.T / std::sqrt(2 * g / kColumnWidth); };
  sweep.soundSpeed = [](sf::app::Simulation& sim, double) {
    for (const auto& [key, value] : sim.diagnose().extra)
      if (key == "sound_speed") return value;
    throw std::logic_error("bench05: the liquid's stats have no sound_speed");
  };
  sweep.accuracyColumns = {"front_z", "martin_moyce_t", "martin_moyce_z", "front_error"};
  sweep.accuracy = [point](sf::app::Simulation& sim, const sf::cpu::Diagnostics&, double) {
    const double z = pic_flip::surgeFront(static_cast<pic_flip::PicFlip&>(sim).particles().positions(), pic_flip::kFrontBand) / kColumnWidth;
    return std::vector<double>{z, point.T, point.Z, z / point.Z - 1};
  };
  bench::sweepStiffness(b, sweep);
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(columns());
  const bool quick = b.options.quick;

  const splatting::AtomicsSupport atomics = splatting::atomicsSupport(b.context.info());
  const std::vector<Method> methods = splatting::benchmarkMethods(atomics, quick);  // chapter 04's list
  if (!atomics.compute) std::printf("bench05: no atomics or gather rows: %s\n", atomics.why.c_str());

  // The methods at the scene's settings; the fastest (by wall time: what a run sees) is the
  // issue's dam-break-65k. Rows are added as measured, then the fastest's renamed.
  std::vector<Row> byMethod;
  for (const Method& m : methods) byMethod.push_back(measureRow(b, "splat-" + m.name, m, {}, table, true));
  size_t fastest = 0;
  for (size_t k = 1; k < byMethod.size(); ++k)
    if (byMethod[k].t.wallMs < byMethod[fastest].t.wallMs) fastest = k;
  byMethod[fastest].config = "dam-break-65k";
  bench::Table renamed(columns());
  for (size_t k = 0; k < table.rows().size(); ++k) {
    std::vector<bench::Cell> cells = table.rows()[k];
    if (k == fastest) cells[0] = std::string("dam-break-65k");
    renamed.add(cells);
  }
  table = renamed;
  const Method& best = methods[fastest];
  const Row& base = byMethod[fastest];

  // The sweeps, each against the base row.
  std::vector<Row> rs, radii, counts, jacobis;
  for (double r : quick ? std::vector<double>{1} : std::vector<double>{0, 1})
    rs.push_back(measureRow(b, "r-" + fmt("%g", r), best, {"r=" + fmt("%g", r)}, table));
  for (int l : quick ? std::vector<int>{1} : std::vector<int>{1, 2, 4, 5, 6})
    radii.push_back(measureRow(b, "radius-" + std::to_string(l), best, {"radius=" + std::to_string(l)}, table));
  for (int n : quick ? std::vector<int>{1} : std::vector<int>{1, 2, 4})
    counts.push_back(measureRow(b, "ppc-" + std::to_string(n), best, {"particles_per_cell=" + std::to_string(n)}, table));
  for (int j : quick ? std::vector<int>{10} : std::vector<int>{10, 40})
    jacobis.push_back(measureRow(b, "jacobi-" + std::to_string(j), best, {"projection=true", "jacobi=" + std::to_string(j)}, table));

  // The target, and where the step's time goes.
  table.note(bench::targetNote("dam-break-65k", kTargetStepsPerS, base.t, base.method + ", " + fmt("%.0f", base.particles) + " particles on 256^2", b.context.info()));
  table.note(bench::passSplitNote("dam-break-65k", base.t, kPassColumns));
  table.note(bench::passReadsNote("dam-break-65k", base.t));
  table.note("look at " + std::to_string(kLookPixels) + "^2: " + fmt("%.3g", base.lookMs) + " ms GPU a picture against the step's " +
             fmt("%.3g", base.t.gpuMs) + " ms (dam-break-65k)");
  std::string each;
  for (const Row& m : byMethod)
    each += (each.empty() ? "" : ", ") + m.method + " " + fmt("%.3g", 1000 / m.t.wallMs) + " (splat " +
            fmt("%.3g", m.t.passMs.count("splat_ms") ? m.t.passMs.at("splat_ms") : 0) + " ms)";
  table.note("steps/s by splat method: " + each);

  auto sweep = [&](const std::vector<Row>& rows, double baseValue, double Row::*value) {
    std::vector<std::pair<double, const Row*>> v = {{baseValue, &base}};
    for (const Row& row : rows) v.push_back({row.*value, &row});
    return v;
  };
  noteSweep(table, "r", sweep(rs, base.r, &Row::r), "blend_ms");
  noteSweep(table, "radius", sweep(radii, base.radius, &Row::radius), "splat_ms");
  noteSweep(table, "particles per cell", sweep(counts, base.perCell, &Row::perCell), "splat_ms");
  std::vector<std::pair<double, const Row*>> j = {{0.0, &base}};
  for (const Row& row : jacobis) j.push_back({double(row.jacobi), &row});
  noteSweep(table, "jacobi", j, "projection_ms");

  compressibilitySweep(b, best);  // OUT/05-compressibility.csv
  return table;
}

// ---- the atlas (--atlas): the dam break against Martin & Moyce, each accuracy knob ----

// Martin & Moyce's points the front reaches inside the box (Z = x / a < 1 / a = 4).
constexpr MartinMoycePoint kMartinMoyce[] = {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}};
const char* kFrontMeasure = "mean |Z - Z_MM| / Z_MM over T <= 2.547";

// The dam break (the scene, the splat method `auto`: the gather where the context has compute) from rest to Martin & Moyce's last point
// inside the box, the stepping alone timed; at the first step at or past each point's time the
// front (surgeFront over a), and the error: the mean of |Z - Z_MM| / Z_MM over the points.
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  const bool quick = b.options.quick;
  // The base: 64^2 (dam_break_small's grid), the scene's 8 particles a cell and radius 3, k 200.
  // Each polyline changes one knob from it.
  const std::vector<std::pair<std::string, std::vector<double>>> knobs = {
      {"resolution", quick ? std::vector<double>{32, 64, 128} : std::vector<double>{32, 48, 64, 128, 256}},
      {"radius", quick ? std::vector<double>{2, 3, 4} : std::vector<double>{1.5, 2, 3, 4, 5}},
      {"particles_per_cell", quick ? std::vector<double>{2, 4, 8} : std::vector<double>{1, 2, 4, 8, 16}},
      {"k", quick ? std::vector<double>{50, 200, 800} : std::vector<double>{20, 50, 200, 800, 2000}}};
  const std::map<std::string, double> base = {{"resolution", 64}, {"radius", 3}, {"particles_per_cell", 8}, {"k", 200}};
  struct Measured {
    bench::AtlasRun run;
    double error = 0;
  };
  std::map<std::map<std::string, double>, Measured> done;  // the base is run once, for every polyline
  for (const auto& [knob, values] : knobs)
    for (double value : values) {
      std::map<std::string, double> settings = base;
      settings[knob] = value;
      std::string shown;
      for (const char* name : {"resolution", "radius", "particles_per_cell", "k"})
        shown += std::string(shown.empty() ? "" : " ") + name + "=" + fmt("%g", settings[name]);
      if (const auto it = done.find(settings); it != done.end()) {
        bench::addAtlasRow(table, "dam-break", knob, knob, value, it->second.run, it->second.error, kFrontMeasure, shown);
        continue;
      }
      std::vector<std::string> sets;
      for (const auto& [name, v] : settings) sets.push_back(name + "=" + fmt("%.17g", v));
      Solver s(b, sets);
      pic_flip::PicFlip& sim = *s.sim;
      const double g = s.params.number("gravity"), toT = std::sqrt(2 * g / kColumnWidth);
      size_t next = 0;
      double sum = 0;
      const bench::AtlasRun run = bench::runTimed(sim, kMartinMoyce[std::size(kMartinMoyce) - 1].T / toT, [&] {
        if (next < std::size(kMartinMoyce) && sim.time() * toT >= kMartinMoyce[next].T) {
          const double z = pic_flip::surgeFront(sim.particles().positions(), pic_flip::kFrontBand) / kColumnWidth;
          sum += std::abs(z - kMartinMoyce[next].Z) / kMartinMoyce[next].Z;
          ++next;
        }
      });
      if (next != std::size(kMartinMoyce)) throw std::logic_error("bench05: the atlas' dam break ended before Martin & Moyce's last point");
      done[settings] = {run, sum / next};
      bench::addAtlasRow(table, "dam-break", knob, knob, value, run, sum / next, kFrontMeasure, shown);
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"05", "chapter 05, the PIC/FLIP liquid: steps per second of the 65k dam break, by pass, splat "
                                       "method, r, radius, particles per cell and Jacobi iterations"},
                    measureAll, atlasRows);
}
