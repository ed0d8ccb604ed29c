// Chapter 08's benchmark (the smoke part): steps per second of the 3D one-pass smoke, split by
// pass, at 32^3 and at the paper's 64^3 with 100,000 passive particles (scenes/smoke_64.toml).
//
// Each row is a fresh solver built as `./course run 08 --scene smoke_64` builds it (the chapter's
// parameters and effects, the scene's [params], then the row's resolution and particles), run
// `warmup` steps, then `repeats` steps timed one by one (bench::timeSteps): step_ms the median of
// the GPU time its passes' own timers give, step_wall_ms the median wall-clock time of a step up to
// glFinish, step_cpu_ms the process's CPU time of a step, steps_per_s = 1000 / step_wall_ms, each
// <pass>_ms the median of that pass alone. render_ms is the GPU time of one picture of the row's
// state at 1024 x 768, ray cast (ray_steps 64) and smoothed by FXAA: the smoke with its particles
// drawn, the liquid's surface (the median of `repeats` pictures).
//
// Beside it, OUT/08-render.csv (render_bench.h: the ray caster's cost against its steps, beside
// its picture's error against 512 steps, and FXAA's) and OUT/08-splat.csv (splat_3d_bench.h: the
// 3D splat by method at 48^3 and 96^3).
//
// Rows (`config`): smoke-32 (32^3, no particles), smoke-32-100k (32^3, 100k), smoke-64 (64^3,
// no particles), smoke-64-100k (the paper's: the row). Columns: config, grid, particles,
// precision, texture_bytes, steps, step_ms, render_ms, step_wall_ms, step_cpu_ms, steps_per_s,
// then sources_ms (smoke: emit, temperature: emit, each over its balls' cells only), buoyancy_ms,
// one_pass_ms, transport_ms (the scalars' advects, the temperature's with its cooling),
// particles_ms (the move; '-' without particles).
//
// The target, smoke-64-100k at 20 steps/s or more on llvmpipe (the step without
// rendering), is printed as met or missed under the table, never asserted.
//
// The liquid's rows (liquidRows below, the liquid part): liquid-48-16k (48^3, about 16,384
// particles, the llvmpipe target: 5 steps/s or more, printed against it) and
// liquid-96-125k (the paper's 96^3 with about 125,000: scenes/liquid_96.toml, its terrain and
// stone), built as `./course run 08 --scene liquid_96` builds them with the row's resolution and
// particles; `particles` is the count seeded (the lattice, less what the obstacles hold). Their
// pass columns: limits_ms (dt limits), splat_ms (splat and normalise), forces_ms,
// obstacles_ms (obstacle density, boundary and push out), blend_ms, move_ms; the smoke's pass
// columns are '-' on the liquid's rows and the liquid's on the smoke's.
//
//   ./course bench 08            every row; 3 warm-up and 20 timed steps a row (--warmup, --repeats)
//   ./course bench 08 --quick    1 warm-up and 5 timed steps a row; --warmup 0 --repeats 1 for seconds
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/files.h"
#include "gl/canvas.h"
#include "render_bench.h"
#include "splat_3d_bench.h"
#include "app/scene.h"
#include "gl/paths.h"
#include "going_3d.h"
#include "liquid_3d.h"
#include "smoke_3d.h"

namespace bench = sf::app::bench;
using bench::fmt;

namespace {

const char* kScene = "chapters/08_going_3d/scenes/smoke_64.toml";
constexpr double kTargetStepsPerS = 20;  // the issue's, on llvmpipe, without rendering
const std::string kNone = "-";

const std::vector<std::string> kPassColumns = {"sources_ms", "buoyancy_ms", "one_pass_ms", "transport_ms", "particles_ms"};
std::string passColumn(const std::string& pass) {
  if (pass == "smoke: emit" || pass == "temperature: emit" || pass == "emitters: velocity") return "sources_ms";
  if (pass == "buoyancy") return "buoyancy_ms";
  if (pass == "one pass") return "one_pass_ms";
  if (pass == "smoke: advect" || pass == "temperature: advect + cool") return "transport_ms";
  if (pass == "particles: move") return "particles_ms";
  throw std::logic_error("bench08: no column for the pass '" + pass + "'");
}

struct Solver {
  sf::app::Chapter chapter = going3d::chapter();
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<going3d::Smoke3D> sim;

  Solver(bench::Bench& b, const std::vector<std::string>& sets) : scene(sf::app::Scene::load(sf::sourceRoot() / kScene)) {
    chapter.declareAll(params);
    sf::app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    sim = std::make_unique<going3d::Smoke3D>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

// The median GPU time of `repeats` pictures of the solver's state, at the paper's 1024 x 768.
double renderMs(sf::app::Simulation& sim, int repeats) {
  sf::gl::Canvas canvas(1024, 768);
  std::vector<double> ms;
  for (int r = 0; r < repeats + 1; ++r) {
    canvas.bind();
    sim.draw();
    sim.picturePasses()->collect(true);
    if (r > 0) ms.push_back(sim.picturePasses()->totalMs());  // the first compiles and allocates
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// A companion table as OUT/<file> (and printed), as bench::run writes the main one.
void writeCompanion(bench::Bench& b, const std::string& file, const std::string& about, const bench::Table& table) {
  std::printf("\n%s (OUT/%s):\n%s", about.c_str(), file.c_str(), table.text().c_str());
  for (const std::string& line : table.notes()) std::printf("%s\n", line.c_str());
  if (b.options.out.empty()) return;
  std::string notes;
  for (const std::string& line : table.notes()) notes += "# note " + line + "\n";
  std::filesystem::create_directories(b.options.out);
  sf::app::writeFileAtomically(b.options.out / file, "# chapter 08: " + about + "\n" + notes + table.csv());
}

// ---- the liquid's rows ----
const char* kLiquidScene = "chapters/08_going_3d/scenes/liquid_96.toml";
constexpr double kLiquidTargetStepsPerS = 5;  // the issue's, liquid-48-16k on llvmpipe
const std::vector<std::string> kLiquidPassColumns = {"limits_ms", "splat_ms", "forces_ms", "obstacles_ms", "blend_ms", "move_ms"};
std::string liquidPassColumn(const std::string& pass) {
  if (pass == "dt limits") return "limits_ms";
  if (pass.rfind("splat ", 0) == 0 || pass == "normalise") return "splat_ms";
  if (pass == "forces") return "forces_ms";
  if (pass == "obstacle density" || pass == "obstacle boundary" || pass == "push out") return "obstacles_ms";
  if (pass == "blend") return "blend_ms";
  if (pass == "move") return "move_ms";
  throw std::logic_error("bench08: no column for the liquid's pass '" + pass + "'");
}

std::vector<std::string> allPassColumns() {
  std::vector<std::string> c = kPassColumns;
  c.insert(c.end(), kLiquidPassColumns.begin(), kLiquidPassColumns.end());
  return c;
}

std::vector<std::string> columns() {
  std::vector<std::string> c = {"config", "grid", "particles", "precision", "texture_bytes", "steps", "step_ms", "render_ms",
                                "step_wall_ms", "step_cpu_ms", "steps_per_s"};
  const std::vector<std::string> passes = allPassColumns();
  c.insert(c.end(), passes.begin(), passes.end());
  return c;
}

// The liquid at 48^3 and at the paper's 96^3, rows added to `table` (its columns: columns()).
void liquidRows(bench::Bench& b, bench::Table& table) {
  struct Config {
    std::string name;
    int grid, particles;
  };
  // `particles` asks the lattice for a little more than the row's count: the obstacles take some.
  const std::vector<Config> configs = {{"liquid-48-16k", 48, 18000}, {"liquid-96-125k", 96, 134000}};
  bench::StepTiming target;
  for (const Config& c : configs) {
    const sf::app::Chapter chapter = going3d::chapter(going3d::Fluid::Liquid);
    sf::app::Registry params;
    const sf::app::Scene scene = sf::app::Scene::load(sf::sourceRoot() / kLiquidScene);
    chapter.declareAll(params);
    sf::app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    params.assign("resolution=" + std::to_string(c.grid));
    params.assign("particles=" + std::to_string(c.particles));
    going3d::Liquid3D sim(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
    const bench::StepTiming t = bench::timeSteps(sim, b.options.warmup, b.options.repeats, liquidPassColumn);
    size_t bytes = 0;
    for (const sf::gl::LiveField& f : sf::gl::liveFields()) bytes += f.bytes;
    std::vector<bench::Cell> cells = {c.name, double(c.grid), double(sim.particles().size()), params.choice("precision"), std::to_string(bytes),
                                      double(t.steps), t.gpuMs, renderMs(sim, b.options.repeats), t.wallMs, t.cpuMs, 1000 / t.wallMs};
    for (const std::string& col : allPassColumns()) {
      const auto it = t.passMs.find(col);
      cells.push_back(it == t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
    }
    table.add(cells);
    if (c.name == "liquid-48-16k") target = t;
  }
  table.note(bench::targetNote("liquid-48-16k", kLiquidTargetStepsPerS, target, "the 3D liquid at 48^3 with 16k particles, without rendering",
                               b.context.info()));
  table.note(bench::passSplitNote("liquid-48-16k", target, kLiquidPassColumns));
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(columns());
  struct Config {
    std::string name;
    int grid, particles;
  };
  const std::vector<Config> configs = {{"smoke-32", 32, 0}, {"smoke-32-100k", 32, 100000}, {"smoke-64", 64, 0}, {"smoke-64-100k", 64, 100000}};
  bench::StepTiming paper;
  for (const Config& c : configs) {
    Solver s(b, {"resolution=" + std::to_string(c.grid), "particles=" + std::to_string(c.particles)});
    const bench::StepTiming t = bench::timeSteps(*s.sim, b.options.warmup, b.options.repeats, passColumn);
    size_t bytes = 0;
    for (const sf::gl::LiveField& f : sf::gl::liveFields()) bytes += f.bytes;  // this row's solver holds every live field
    std::vector<bench::Cell> cells = {c.name, double(c.grid), double(c.particles), s.params.choice("precision"), std::to_string(bytes),
                                      double(t.steps), t.gpuMs, renderMs(*s.sim, b.options.repeats), t.wallMs, t.cpuMs, 1000 / t.wallMs};
    for (const std::string& col : allPassColumns()) {
      const auto it = t.passMs.find(col);
      cells.push_back(it == t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
    }
    table.add(cells);
    if (c.name == "smoke-64-100k") paper = t;
  }
  table.note(bench::targetNote("smoke-64-100k", kTargetStepsPerS, paper, "64^3 fp16 with 100,000 particles, without rendering", b.context.info()));
  table.note(bench::passSplitNote("smoke-64-100k", paper, kPassColumns));
  table.note("render_ms: one picture at 1024x768, ray cast (ray_steps 64) and smoothed by FXAA: the smoke with its light volume "
             "(light_steps 16) and its particles drawn, the liquid's surface");
  writeCompanion(b, "08-render.csv", "the ray caster's cost against its steps, and FXAA's", going3d::renderTable(b));
  writeCompanion(b, "08-splat.csv", "the 3D splat by method", going3d::splat3dBenchTable(b, going3d::splatBenchSizes(b.options.quick)));
  liquidRows(b, table);
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"08", "chapter 08, the 3D one-pass smoke: steps per second at 32^3 and 64^3, with 100,000 particles, by pass"},
                    measureAll);
}
