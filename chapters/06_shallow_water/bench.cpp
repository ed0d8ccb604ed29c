// Chapter 06's benchmark: steps per second of the shallow-water solver on the waves scene
// (scenes/waves.toml: a lake over a bump, 41k particles on 256^2, the paper's figure), split by
// pass and by splat method, with the eulerian variant beside it; and the accuracy of each variant
// against Ritter's dry-bed dam break (scenes/dam_break_dry.toml), with what the accuracy knobs
// (the splat radius, particles_across, the resolution) cost.
//
// Every row is a fresh solver built as `./course run 06 --scene <scene>` builds it (the chapter's
// parameters and effects at their defaults, the scene's [params], then the row's settings).
//
// Timing rows (scene waves): `warmup` steps, then `repeats` steps timed one by one (chapter 05's
// columns: step_wall_ms the median wall-clock time of ShallowWater::step() up to glFinish, step_ms
// the median of the GPU time its passes' own timers give, each <pass>_ms the median of that pass,
// step_cpu_ms the process's CPU time, all threads, steps_per_s = 1000 / step_wall_ms):
//   waves-41k             the particles variant with the fastest splat method: the row
//   splat-<method>        the other methods (rasterizer-instanced, rasterizer-geometry,
//                         atomics-float or atomics-fixed, gather: those the context has)
//   waves-eulerian        solver = eulerian: the height a field, no particles, no splat
// Accuracy rows (scene dam_break_dry: still water h0 for x < x0, dry beyond, flat ground): the
// solver from rest to T = half the time the first wave needs to reach a wall,
// min(x0 / c0, (1 - x0) / (2 c0)) / 2 with c0 = sqrt(g h0) (Ritter's solution holds until then),
// every step timed (the same columns: the cost of these settings); then the height h of the last
// step ("h as the forces saw it") along the middle row j = n/2 against shallow_water::ritter at
// the time that height belongs to (particles: the splat at the step's start, time - dt;
// eulerian: after the continuity pass, time):
//   ritter_t     that time, s
//   ritter_l1    dx sum_i |h(j, i) - h_Ritter(x_i)|: the area between the two profiles, domain^2
//   ritter_rel   ritter_l1 / (h0 x0), the area of the water's cross-section
//   ritter-particles, ritter-eulerian   at the timing rows' settings (256^2, particles_across 203,
//                                       radius 3)
//   radius-<l>                    particles, the splat radius l = 1, 2, 4 cells
//   across-<m>                    particles, particles_across m = 101, 143, 287
//   resolution-<n>                particles, n = 128, 512 (particles_across 203)
//   eulerian-resolution-<n>       eulerian, n = 128, 512
// Columns: config, scene, solver, method ('-' for eulerian), particles, grid, radius,
// particles_across, steps (timed), texture_bytes, step_ms, step_wall_ms, step_cpu_ms,
// steps_per_s, dt_limits_ms, splat_ms (the accumulation of whichever method), normalise_ms,
// surface_ms, forces_ms, walls_ms, blend_ms, move_ms, advect_ms, continuity_ms ('-' where a
// variant has no such pass), ritter_t, ritter_l1, ritter_rel ('-' in the timing rows), look_ms,
// look_per_step ('-' in the accuracy rows).
//
// The look (display = look, the window's default picture) in the timing rows: look_ms the median
// GPU time of its picture passes (the smoothing along x and y, the shaded surface:
// ShallowWater::picturePasses) over `repeats` pictures at 1024 x 768 (the paper's rendering size) of
// the state the timed steps left, the first (which compiles and allocates) left out;
// look_per_step = look_ms / step_ms, what a picture costs in steps.
//
// And OUT/06-compressibility.csv, chapter 06's answer to what compressibility buys
// (bench::sweepStiffness): it has no k, so gravity g is swept, whose wave speed sqrt(g h) sets
// the dt (its `k` column holds g), on the dry dam break to Ritter's time (Froude number, Ritter's
// L1); then the real-time frontier of the waves scene.
//
// The target, waves-41k at 60 steps/s or more on llvmpipe, is printed as met or missed
// under the table, never asserted.
//
//   ./course bench 06            every row above; 3 warm-up and 20 timed steps a timing row
//   ./course bench 06 --quick    the timing rows (atomics in one kind only; 1 warm-up and 5 timed
//                                steps), the accuracy rows on 64^2 with particles_across 51 (the
//                                same 0.63 particles a cell), and one value of each sweep: radius-2,
//                                across-32, resolution-32, eulerian-resolution-32
//   bench06_shallow_water --atlas [--quick]   Ritter's dam break for ./course atlas (tools/atlas): OUT/06-atlas.csv
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "app/bench.h"
#include "app/scene.h"
#include "gl/canvas.h"
#include "gl/paths.h"
#include "shallow_water.h"

namespace bench = sf::app::bench;
using bench::fmt;
using shallow_water::ShallowWater;
using shallow_water::Variant;

namespace {

const char* kWavesScene = "chapters/06_shallow_water/scenes/waves.toml";
const char* kDamScene = "chapters/06_shallow_water/scenes/dam_break_dry.toml";
constexpr double kTargetStepsPerS = 60;  // the issue's, on llvmpipe
constexpr long kMostSteps = 20000;       // an accuracy run that has not reached T by then is reported as it is
const std::string kNone = "-";

// The per-pass columns, and which passes each sums.
const std::vector<std::string> kPassColumns = {"dt_limits_ms", "splat_ms", "normalise_ms", "surface_ms", "forces_ms",
                                               "walls_ms",     "blend_ms", "move_ms",      "advect_ms",  "continuity_ms"};
// (advect: chapter 02's one pass or MacCormack's three; continuity: its transport, the
// update and the dry cells' h >= 0.)
std::string passColumn(const std::string& pass) {
  auto starts = [&](const char* prefix) { return pass.rfind(prefix, 0) == 0; };
  if (pass == "dt limits") return "dt_limits_ms";
  if (starts("splat ")) return "splat_ms";
  if (starts("advect velocity")) return "advect_ms";
  if (starts("continuity") || pass == "dry cells") return "continuity_ms";
  if (pass == "force") return "forces_ms";  // the force effect's u += dt f: the forces' share, as before it was an effect
  for (const char* p : {"normalise", "surface", "forces", "walls", "blend", "move"})
    if (pass == p) return pass + "_ms";
  throw std::logic_error("bench06: no column for the pass '" + pass + "'");
}

std::vector<std::string> columns() {
  std::vector<std::string> c = {"config", "scene", "solver", "method", "particles", "grid", "radius", "particles_across",
                                "steps",  "texture_bytes", "step_ms", "step_wall_ms", "step_cpu_ms", "steps_per_s"};
  c.insert(c.end(), kPassColumns.begin(), kPassColumns.end());
  c.insert(c.end(), {"ritter_t", "ritter_l1", "ritter_rel", "look_ms", "look_per_step"});
  return c;
}

// A splat method: the `method` column and its parameters.
using Method = splatting::MethodSettings;  // a splat method and the --sets that choose it

// One row's solver: chapter 06 as its program builds it for the scene.
struct Solver {
  sf::app::Chapter chapter = shallow_water::chapter();
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<ShallowWater> sim;

  Solver(bench::Bench& b, const char* file, const std::vector<std::string>& sets) : scene(sf::app::Scene::load(sf::sourceRoot() / file)) {
    chapter.declareAll(params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    sim = std::make_unique<ShallowWater>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

// Ritter's setup as the dam-break scene holds it: one box of water against the left wall, across
// the whole height, on flat ground at 0 and no lake. Anything else is not the problem Ritter solved.
struct Dam {
  double h0 = 0, x0 = 0;
};
Dam damOf(const sf::app::Scene& scene) {
  const shallow_water::Water water = shallow_water::readWater(scene);
  const shallow_water::Ground ground = shallow_water::readGround(scene);
  const bool one = water.shapes.size() == 1 && water.shapes[0].kind == advection::Shape::Box;
  const advection::Shape& s = one ? water.shapes[0] : advection::Shape{};
  const double eps = 1e-9;
  if (!one || water.level != 0 || ground.kind != shallow_water::Ground::Flat || ground.height != 0 ||
      std::abs(s.x - s.width / 2) > eps || s.y - s.height / 2 > eps || s.y + s.height / 2 < 1 - eps)
    throw std::logic_error(std::string("bench06: ") + kDamScene + " is not Ritter's dam break (one box from the left wall, "
                           "across the box, on flat ground at 0, no [water] level)");
  return {s.value, s.x + s.width / 2};
}

struct Accuracy {
  double t = 0, l1 = 0, rel = 0;
};

struct Row {
  std::string config, solver, method;
  double particles = 0, grid = 0, radius = 0, across = 0;
  bench::StepTiming t;
  bool accuracy = false;
  Accuracy a;
  double lookMs = -1;  // timing rows: the look's picture passes (< 0: not measured)
};

void addRow(bench::Table& table, const std::string& scene, const Row& row, double textureBytes) {
  std::vector<bench::Cell> cells = {row.config, scene, row.solver, row.method, row.particles, row.grid, row.radius, row.across,
                                    double(row.t.steps), std::to_string(size_t(textureBytes)),  // whole: %g would round it
                                    row.t.gpuMs, row.t.wallMs, row.t.cpuMs, 1000 / row.t.wallMs};
  for (const std::string& c : kPassColumns) {
    const auto it = row.t.passMs.find(c);
    cells.push_back(it == row.t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
  }
  if (row.accuracy) cells.insert(cells.end(), {row.a.t, row.a.l1, row.a.rel});
  else cells.insert(cells.end(), {kNone, kNone, kNone});
  if (row.lookMs >= 0) cells.insert(cells.end(), {row.lookMs, row.lookMs / row.t.gpuMs});
  else cells.insert(cells.end(), {kNone, kNone});
  table.add(cells);
}

Row describe(const std::string& config, const std::string& method, Solver& s) {
  Row row{config, s.sim->variant() == Variant::Particles ? "particles" : "eulerian", method};
  row.particles = s.sim->variant() == Variant::Particles ? double(s.sim->particles().size()) : 0.0;
  row.grid = s.sim->width();
  row.radius = s.params.number("radius");
  row.across = s.params.number("particles_across");
  return row;
}

// A timing row on the waves scene, with the look's cost.
Row timeRow(bench::Bench& b, const std::string& config, const Method& method, const std::vector<std::string>& sets, bench::Table& table) {
  std::vector<std::string> all = method.sets;
  all.insert(all.end(), sets.begin(), sets.end());
  Solver s(b, kWavesScene, all);
  Row row = describe(config, method.name, s);
  row.t = bench::timeSteps(*s.sim, b.options.warmup, b.options.repeats, passColumn);
  row.lookMs = bench::pictureMs(*s.sim, 1024, 768, b.options.repeats);  // the paper's rendering size
  addRow(table, "waves", row, double(s.sim->textureBytes()));
  return row;
}

// h along the middle row j = n/2 against Ritter at the time that height belongs to.
Accuracy againstRitter(ShallowWater& sim, const Dam& dam, double g) {
  const int n = sim.width(), j = n / 2;
  const double dx = 1.0 / n;
  // The height the last step's forces saw: the particles' splat of where they were when it began.
  const double t = sim.variant() == Variant::Particles ? sim.time() - sim.dt() : sim.time();
  const shallow_water::Grid h = sim.readHeight();
  double l1 = 0;
  for (int i = 0; i < n; ++i) l1 += dx * std::abs(h(j, i) - shallow_water::ritter((i + 0.5) * dx, t, dam.h0, dam.x0, g).h);
  return {t, l1, l1 / (dam.h0 * dam.x0)};
}

// An accuracy row on the dry dam break: to T, every step timed, then h along the middle row
// against Ritter.
Row ritterRow(bench::Bench& b, const std::string& config, const Method& method, const std::vector<std::string>& sets, bench::Table& table) {
  std::vector<std::string> all = method.sets;
  all.insert(all.end(), sets.begin(), sets.end());
  Solver s(b, kDamScene, all);
  ShallowWater& sim = *s.sim;
  const Dam dam = damOf(s.scene);
  const double g = s.params.number("gravity"), c0 = std::sqrt(g * dam.h0);
  const double T = 0.5 * std::min(dam.x0 / c0, (1 - dam.x0) / (2 * c0));
  Row row = describe(config, method.name, s);
  row.t = bench::timeSteps(sim, 0, int(kMostSteps), passColumn, [&] { return sim.time() >= T; });
  row.accuracy = true;
  row.a = againstRitter(sim, dam, g);
  addRow(table, "dam_break_dry", row, double(sim.textureBytes()));
  return row;
}

// "label v1 / v2 / ...: ritter_rel a / b / ..., step x / y / ... ms wall" over one sweep, the base row among them.
void noteSweep(bench::Table& table, const std::string& what, std::vector<std::pair<double, const Row*>> rows) {
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string values, rel, wall;
  for (const auto& [v, row] : rows) {
    const char* sep = values.empty() ? "" : " / ";
    values += sep + fmt("%g", v);
    rel += sep + fmt("%.3g", row->a.rel);
    wall += sep + fmt("%.3g", row->t.wallMs);
  }
  table.note(what + " " + values + ": ritter_rel " + rel + ", step " + wall + " ms wall");
}

// ---- what compressibility buys: chapter 06 has no k, its wave speed sqrt(g h) sets dt ----

// Ritter's dam break (kDamScene, `at` its settings, by `method`) from rest with gravity g on an
// n^2 grid.
std::shared_ptr<sf::app::Simulation> damAt(bench::Bench& b, const Method& method, std::vector<std::string> at, double g, int n) {
  std::vector<std::string> sets = method.sets;
  at.insert(at.end(), {"gravity=" + fmt("%.17g", g), "resolution=" + std::to_string(n)});
  sets.insert(sets.end(), at.begin(), at.end());
  auto solver = std::make_shared<Solver>(b, kDamScene, sets);
  return std::shared_ptr<sf::app::Simulation>(solver, solver->sim.get());
}

// Gravity from a tenth to ten times Earth's on the dry dam break (the accuracy rows' settings
// `at`), each run to Ritter's time T(g) = min(x0 / c0, (1 - x0) / (2 c0)) / 2, c0 = sqrt(g h0);
// the accuracy at its end as ritterRow measures it: ritter_l1 and ritter_rel. The Froude number
// max |u| / sqrt(g h) stands for the Mach number; shallow water has no density error (the height
// is the unknown, not a density held near a rest value): its cells say '-'. The frontier grows the
// waves scene (the paper's 41k particles on 256^2), particles_across scaled with the grid.
void compressibilitySweep(bench::Bench& b, const Method& particles, const std::vector<std::string>& at, double across, double grid) {
  Solver defaults(b, kDamScene, particles.sets);
  const Dam dam = damOf(defaults.scene);
  const double g0 = defaults.params.number("gravity");
  const int n = int(std::stod(at[0].substr(at[0].find('=') + 1)));
  auto ritterTime = [dam](double g) {
    const double c0 = std::sqrt(g * dam.h0);
    return 0.5 * std::min(dam.x0 / c0, (1 - dam.x0) / (2 * c0));
  };
  bench::Sweep sweep;
  sweep.id = "06";
  sweep.scene = "Ritter's dry dam break";
  sweep.knob = "gravity";
  sweep.defaultValue = g0;
  sweep.values = bench::aroundDefault(g0, 10, 10);
  sweep.size = n;
  sweep.frontierSizes = bench::doublingSizes(b.options.quick ? 256 : 512);
  sweep.make = [&b, particles, at](double g, int size) { return damAt(b, particles, at, g, size); };
  sweep.makeFrontier = [&b, particles, across, grid](double g, int size) {
    std::vector<std::string> sets = particles.sets;
    sets.insert(sets.end(), {"gravity=" + fmt("%.17g", g), "resolution=" + std::to_string(size),
                             "particles_across=" + std::to_string(std::max(1, int(std::lround(across * size / grid))))});
    auto solver = std::make_shared<Solver>(b, kWavesScene, sets);
    return std::shared_ptr<sf::app::Simulation>(solver, solver->sim.get());
  };
  sweep.until = ritterTime;
  sweep.soundSpeed = [dam](sf::app::Simulation&, double g) { return std::sqrt(g * dam.h0); };
  sweep.densityErrorStat = "";
  sweep.machStat = "froude";
  sweep.accuracyColumns = {"ritter_l1", "ritter_rel"};
  sweep.accuracy = [dam](sf::app::Simulation& sim, const sf::cpu::Diagnostics&, double g) {
    const Accuracy a = againstRitter(static_cast<ShallowWater&>(sim), dam, g);
    return std::vector<double>{a.l1, a.rel};
  };
  bench::sweepStiffness(b, sweep);
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(columns());
  const bool quick = b.options.quick;

  const splatting::AtomicsSupport atomics = splatting::atomicsSupport(b.context.info());
  const std::vector<Method> methods = splatting::benchmarkMethods(atomics, quick);  // chapter 04's list
  if (!atomics.compute) std::printf("bench06: no atomics or gather rows: %s\n", atomics.why.c_str());

  // The methods on the waves scene; the fastest (by wall time: what a run sees) is waves-41k.
  // Rows are added as measured, then the fastest's renamed.
  std::vector<Row> byMethod;
  for (const Method& m : methods) byMethod.push_back(timeRow(b, "splat-" + m.name, m, {"solver=particles"}, table));
  size_t fastest = 0;
  for (size_t k = 1; k < byMethod.size(); ++k)
    if (byMethod[k].t.wallMs < byMethod[fastest].t.wallMs) fastest = k;
  byMethod[fastest].config = "waves-41k";
  bench::Table renamed(columns());
  for (size_t k = 0; k < table.rows().size(); ++k) {
    std::vector<bench::Cell> cells = table.rows()[k];
    if (k == fastest) cells[0] = std::string("waves-41k");
    renamed.add(cells);
  }
  table = renamed;
  const Method& best = methods[fastest];
  const Row& base = byMethod[fastest];
  const Method grid = {kNone, {"solver=eulerian"}};
  const Row eulerian = timeRow(b, "waves-eulerian", grid, {}, table);

  // Accuracy: both variants at the timing rows' settings (quick: 64^2, the same particles a
  // cell), then the sweeps, each one knob changed.
  const std::string n = quick ? "64" : fmt("%g", base.grid), across = quick ? "51" : fmt("%g", base.across);
  const std::vector<std::string> at = {"resolution=" + n, "particles_across=" + across, "radius=" + fmt("%g", base.radius)};
  const Method particles = {best.name, [&] { auto v = best.sets; v.push_back("solver=particles"); return v; }()};
  const Row ritterParticles = ritterRow(b, "ritter-particles", particles, at, table);
  const Row ritterEulerian = ritterRow(b, "ritter-eulerian", grid, at, table);
  auto with = [&](std::string set) {
    std::vector<std::string> v = at;
    v.push_back(std::move(set));
    return v;
  };
  std::vector<Row> radii, acrosses, resolutions, eulerians;
  for (int l : quick ? std::vector<int>{2} : std::vector<int>{1, 2, 4})
    radii.push_back(ritterRow(b, "radius-" + std::to_string(l), particles, with("radius=" + std::to_string(l)), table));
  for (int m : quick ? std::vector<int>{32} : std::vector<int>{101, 143, 287})
    acrosses.push_back(ritterRow(b, "across-" + std::to_string(m), particles, with("particles_across=" + std::to_string(m)), table));
  for (int r : quick ? std::vector<int>{32} : std::vector<int>{128, 512}) {
    resolutions.push_back(ritterRow(b, "resolution-" + std::to_string(r), particles, with("resolution=" + std::to_string(r)), table));
    eulerians.push_back(ritterRow(b, "eulerian-resolution-" + std::to_string(r), grid, with("resolution=" + std::to_string(r)), table));
  }

  // The target, where the step's time goes, the two variants side by side, and each sweep.
  const double stepsPerS = 1000 / base.t.wallMs;
  table.note(bench::targetNote("waves-41k", kTargetStepsPerS, base.t, base.method + ", " + fmt("%.0f", base.particles) + " particles on " + fmt("%g", base.grid) + "^2", b.context.info()));
  table.note(bench::passSplitNote("waves-41k", base.t, kPassColumns));
  table.note(bench::passReadsNote("waves-41k", base.t));
  table.note(bench::passReadsNote("waves-eulerian", eulerian.t));
  table.note("the look (display = look, 1024 x 768) on waves-41k: " + fmt("%.3g", base.lookMs) + " ms a picture, " +
             fmt("%.3g", base.lookMs / base.t.gpuMs) + " steps' GPU time (" + fmt("%.3g", base.t.gpuMs) + " ms a step)");
  std::string each;
  for (const Row& m : byMethod)
    each += (each.empty() ? "" : ", ") + m.method + " " + fmt("%.3g", 1000 / m.t.wallMs) + " (splat " +
            fmt("%.3g", m.t.passMs.count("splat_ms") ? m.t.passMs.at("splat_ms") : 0) + " ms)";
  table.note("steps/s by splat method: " + each);
  table.note("particles against eulerian: waves " + fmt("%.3g", stepsPerS) + " / " + fmt("%.3g", 1000 / eulerian.t.wallMs) +
             " steps/s; Ritter at t = " + fmt("%.3g", ritterParticles.a.t) + " s on " + n + "^2: ritter_rel " +
             fmt("%.3g", ritterParticles.a.rel) + " / " + fmt("%.3g", ritterEulerian.a.rel));
  auto sweep = [&](const std::vector<Row>& rows, double baseValue, double Row::*value) {
    std::vector<std::pair<double, const Row*>> v = {{baseValue, &ritterParticles}};
    for (const Row& row : rows) v.push_back({row.*value, &row});
    return v;
  };
  noteSweep(table, "radius", sweep(radii, ritterParticles.radius, &Row::radius));
  noteSweep(table, "particles_across", sweep(acrosses, ritterParticles.across, &Row::across));
  noteSweep(table, "resolution", sweep(resolutions, ritterParticles.grid, &Row::grid));
  std::vector<std::pair<double, const Row*>> e = {{ritterEulerian.grid, &ritterEulerian}};
  for (const Row& row : eulerians) e.push_back({row.grid, &row});
  noteSweep(table, "eulerian resolution", e);

  compressibilitySweep(b, particles, at, base.across, base.grid);  // OUT/06-compressibility.csv
  return table;
}

// ---- the atlas (--atlas): Ritter's dry dam break, each solver at each resolution ----

// The dry dam break (kDamScene, the splat method `auto`) from rest to ritterRow's time, both
// solvers at each resolution n, the particles one a cell (particles_across = n, the course's
// heuristic) and four a cell (2n), the stepping alone timed; the error as the table's
// ritter_rel: the L1 distance of h along the middle row from Ritter's, over the water's section.
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{32, 64, 128} : std::vector<int>{32, 64, 128, 256, 512};
  // method -> solver and particles across the box per cell across
  const std::vector<std::tuple<std::string, std::string, int>> methods = {
      {"particles", "particles", 1}, {"particles-4-a-cell", "particles", 2}, {"eulerian", "eulerian", 1}};
  for (const auto& [method, solver, perCell] : methods)
    for (int n : sizes) {
      Solver s(b, kDamScene, {"solver=" + solver, "resolution=" + std::to_string(n), "particles_across=" + std::to_string(perCell * n)});
      ShallowWater& sim = *s.sim;
      const Dam dam = damOf(s.scene);
      const double g = s.params.number("gravity"), c0 = std::sqrt(g * dam.h0);
      const double T = 0.5 * std::min(dam.x0 / c0, (1 - dam.x0) / (2 * c0));
      const bench::AtlasRun run = bench::runTimed(sim, T);
      bench::addAtlasRow(table, "ritter", method, "resolution", n, run, againstRitter(sim, dam, g).rel,
                         "L1 of h along the middle row against Ritter, over h0 x0");
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"06", "chapter 06, shallow water: steps per second of the 41k waves by pass and splat method, "
                                       "particles against eulerian, and each against Ritter's dry dam break"},
                    measureAll, atlasRows);
}
