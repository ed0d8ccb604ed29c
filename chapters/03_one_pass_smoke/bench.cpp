// Chapter 03's benchmark: what the one pass saves, what it gives up, and what each effect costs.
//
// Rows of OUT/03.csv (the `config` column), every solver built as the program builds it (its
// Session), on the velocity grid of `size` cells (`smoke_size` the smoke grid's):
//
//   one-pass, split, jacobi-10, jacobi-20, jacobi-40
//           the gas alone (no effects) on a balanced Taylor-Green vortex (a smooth flow, Mach
//           0.16), fp32 and fp16: step_ms (GPU, the whole step), step_wall_ms, passes and draws
//           in a step; then a fixed run of `run_time` s (run_steps steps of the auto dt) from
//           the vortex: ke_retained and enstrophy_retained (kinetic energy and enstrophy at the
//           end over the start) and divergence_l2 at the end. The one pass is GCE11's single
//           draw; one-pass-cubic the same with state_fetch = cubic; split is chapter 02's
//           passes; jacobi-N adds N Poisson iterations to them. The vortex's kinetic energy
//           decays as exp(-4 pi^2 nu t) (|k|^2 = 2 pi^2): a note sets ke_retained against that,
//           and the viscosity each row's decay implies against nu.
//   copy, stencil-5
//           the yardsticks, over the one pass's own RGBA state texture: lib/copy.frag (one fetch
//           and one write a texel: the memory limit) and chapter 00's five-point diffusion pass
//           (shaders/00_hello_grid/diffuse.frag: five fetches, the one pass's stencil without its
//           arithmetic).
//   bare, +smoke, +temperature, +buoyancy, +vorticity, +fire
//           the bare one pass (fp32, 256^2 velocity, 512^2 smoke, the default plume emitter),
//           then the same with one effect switched on (and what it needs: buoyancy and fire pull in smoke
//           and temperature): step_ms, and effect_ms = step_ms - the bare one pass's.
//   smoke-scene
//           256^2 velocity + 512^2 smoke with smoke, temperature, buoyancy and vorticity (the
//           default plume): step_ms and steps_per_s = 1000 / step_wall_ms.
//   In these rows look_ms is the cost of the picture beside the step's: the look's picture passes
//   (show = look, smoke_look.h: the light's march on the smoke grid and the picture) drawing a
//   512 x 512 picture, GPU ms; '-' where there is no look to draw (no smoke, no temperature).
//
// Columns: config, size, smoke_size ('-' where no field is on the smoke grid), precision,
// effects (the ones running, '+'-joined, '-' for none), passes, draws (in one step),
// texture_bytes (Session::solverFields() total, written whole: %g would round it; the
// yardsticks: the texture they read), step_ms, step_wall_ms, steps_per_s, effect_ms, run_time,
// run_steps, ke_retained, enstrophy_retained, divergence_l2, look_ms. A cell that does not apply is '-'.
//
// And OUT/03-passes.csv: each pass of the gas-only and smoke-scene configurations timed alone
// (config, size, precision, pass, pass_ms, reads: its texels a cell, gl::Reads), for the book's
// per-pass table.
//
// The read budget (readBudgetRows): rows one-pass-reread, one-pass-no-midpoint, one-pass-no-fetch,
// one-pass-no-pressure, one-pass-no-viscosity in the table above (fp32 at 256^2, the gas alone
// on the vortex: the one pass with one piece removed, one_pass_ablations.h), and OUT/03-reads.csv:
// config, size, precision, reads (texels a cell: the solver's declared budget, gl::Reads, which
// tests count from the shaders; the yardsticks' from their shaders, copy 1 and stencil-5 5),
// step_ms, time_vs_one_pass and reads_vs_one_pass (each over the one pass's, measured in the
// same function). A note sets one-pass / stencil-5 in time beside the same ratio in reads.
//
// And OUT/03-compressibility.csv, what compressibility buys (bench::sweepStiffness): k swept on
// the one pass's Taylor-Green vortex (realtime factor, density error, Mach, divergence, implied
// viscosity), then the real-time frontier of the smoke scene.
//
// The targets are printed as notes (ratios, never asserted): one-pass / stencil-5 at 256^2
// <= 2, smoke-scene >= 60 steps/s, jacobi-40 / one-pass at 256^2 >= 10. On llvmpipe the GPU
// timer measures its CPU threads.
//
//   ./course bench 03            128^2 and 256^2; fixed runs of 0.5 s; writes build/bench/03.csv
//   ./course bench 03 --quick    the same rows, 5 timed runs, fixed runs of 0.05 s at 128^2 only
//   bench03_one_pass_smoke --atlas [--quick]   the vortex for ./course atlas (tools/atlas): OUT/03-atlas.csv
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/bench.h"
#include "app/files.h"
#include "app/session.h"
#include "gl/canvas.h"
#include "one_pass_ablations.h"
#include "one_pass_smoke.h"

namespace bench = sf::app::bench;
using one_pass_smoke::OnePassSmoke;

namespace {

const std::vector<std::string> kColumns = {"config",  "size",        "smoke_size",         "precision",    "effects",
                                           "passes",  "draws",       "texture_bytes",      "step_ms",      "step_wall_ms",
                                           "steps_per_s", "effect_ms", "run_time",         "run_steps",    "ke_retained",
                                           "enstrophy_retained", "divergence_l2", "look_ms"};
const std::string kNone = "-";

// A chapter 03 solver as its program builds it: the chapter's parameters (the effects' switches
// included) at their defaults, all effects off unless listed, then `sets`.
struct Solver {
  sf::app::Chapter chapter = one_pass_smoke::chapter();
  sf::app::Registry params;
  std::unique_ptr<sf::app::Session> session;

  Solver(bench::Bench& b, int n, const std::vector<std::string>& effects, const std::vector<std::string>& sets) {
    chapter.declareAll(params);
    for (const auto& e : chapter.effects)
      params.set(e.name, std::find(effects.begin(), effects.end(), e.name) != effects.end() ? "true" : "false");
    params.setNumber("resolution", n);
    for (const auto& s : sets) params.assign(s);
    session = std::make_unique<sf::app::Session>(chapter, params, sf::app::Scene(), b.shaders, 1, b.context);
  }
  OnePassSmoke& sim() { return static_cast<OnePassSmoke&>(session->sim()); }

  size_t textureBytes() const {
    size_t total = 0;
    for (const auto& f : session->solverFields()) total += f.bytes;
    return total;
  }
  std::string effects() {
    std::string s;
    for (const auto& e : sim().effectNames()) s += (s.empty() ? "" : "+") + e;
    return s.empty() ? kNone : s;
  }
  // The balanced Taylor-Green vortex (chapter 02's scene table), U = 0.05 domain/s: Mach 0.16
  // at the chapter's c = 0.32, a flow the one pass and the split passes both resolve.
  void startVortex() {
    density_pressure::GasScene vortex;
    vortex.taylorGreen.present = true;
    vortex.taylorGreen.amplitude = 0.05;
    const density_pressure::GasState s = density_pressure::initialState(vortex, sim().width(), sim().equationOfState());
    sim().setState(s.density, s.velocity);
  }
};

double extra(const sf::cpu::Diagnostics& d, const std::string& name) {
  for (const auto& [key, value] : d.extra)
    if (key == name) return value;
  throw std::logic_error("bench03: the solver's stats have no column " + name);
}

// A whole step under one GPU timer: every pass's run function in order (PassList::run would start
// a timer per pass, and GL timer queries do not nest). Steps the solver's time too little to matter.
bench::Timing timeStep(OnePassSmoke& sim, const bench::Options& options) {
  return bench::measure(
      [&] {
        for (const auto& pass : sim.passes().passes()) pass.run();
      },
      options);
}

long drawsInAStep(OnePassSmoke& sim) {
  const long before = sf::gl::drawCount();
  for (const auto& pass : sim.passes().passes()) pass.run();
  return sf::gl::drawCount() - before;
}

// Each pass timed alone, into the per-pass table.
void timePasses(OnePassSmoke& sim, const std::string& config, const std::string& precision, const bench::Options& options,
                bench::Table& perPass) {
  for (const auto& pass : sim.passes().passes())
    perPass.add({config, double(sim.width()), precision, pass.name, bench::measure(pass.run, options).gpuMs,
                 pass.texelsRead() < 0 ? bench::Cell(kNone) : bench::Cell(double(pass.texelsRead()))});
}

struct GasRow {
  std::string config, solver;
  int jacobi;
  std::string fetch = "bilinear";  // state_fetch (the one pass's only)
};

// What a gas row measured: its GPU step and, after a fixed run, the viscosity its energy's decay
// implies (0 without a run).
struct GasResult {
  double gpuMs = 0, nuImplied = 0, nu = 0;  // nu: the parameter's
};

// The gas alone: timing, then the retained energy and enstrophy of a fixed run from the vortex
// (runTime 0: no run, its cells '-').
GasResult gasRow(bench::Bench& b, const GasRow& g, int n, const std::string& precision, double runTime, bench::Table& table,
              bench::Table& perPass) {
  Solver s(b, n, {}, {"solver=" + g.solver, "jacobi=" + std::to_string(g.jacobi), "precision=" + precision, "state_fetch=" + g.fetch});
  s.startVortex();
  const long draws = drawsInAStep(s.sim());
  const bench::Timing t = timeStep(s.sim(), b.options);
  timePasses(s.sim(), g.config, precision, b.options, perPass);

  // The fixed run, from the vortex again, as Session::step takes it (the auto dt of each solver).
  std::vector<bench::Cell> run(5, kNone);
  GasResult result{t.gpuMs, 0, s.params.number("nu")};
  if (runTime > 0) {
    s.startVortex();
    const sf::cpu::Diagnostics d0 = s.sim().diagnose();
    const double t0 = s.sim().time();
    long steps = 0;
    while (s.sim().time() - t0 < runTime) s.session->step(), ++steps;
    const sf::cpu::Diagnostics d1 = s.sim().diagnose();
    run = {s.sim().time() - t0, double(steps), d1.kinetic_energy / d0.kinetic_energy,
           extra(d1, "enstrophy") / extra(d0, "enstrophy"), d1.divergence_l2};
    const double pi = 3.14159265358979323846;
    result.nuImplied = -std::log(d1.kinetic_energy / d0.kinetic_energy) / (4 * pi * pi * (s.sim().time() - t0));
  }
  std::vector<bench::Cell> row = {g.config, double(n), kNone, precision, s.effects(), double(s.sim().passes().passes().size()),
                                  double(draws), std::to_string(s.textureBytes()), t.gpuMs, t.wallMs, 1000 / t.wallMs, kNone};
  row.insert(row.end(), run.begin(), run.end());
  row.push_back(kNone);  // look_ms: the effect rows'
  table.add(row);
  return result;
}

// copy and stencil-5 over the one pass's RGBA state texture of that size and precision.
std::map<std::string, double> yardsticks(bench::Bench& b, int n, const std::string& precision, bench::Table& table) {
  Solver s(b, n, {}, {"precision=" + precision});
  s.startVortex();
  sf::gl::Field& state = s.sim().state();
  sf::gl::Field target(state.spec());
  const sf::gl::Program copy = sf::gl::Program::fullscreen(b.shaders, "lib/copy.frag");
  const sf::gl::Program stencil = sf::gl::Program::fullscreen(b.shaders, "00_hello_grid/diffuse.frag");
  std::map<std::string, double> ms;
  for (const auto& [config, program] : {std::pair<std::string, const sf::gl::Program*>{"copy", &copy}, {"stencil-5", &stencil}}) {
    const sf::gl::Program& p = *program;
    const bench::Timing t = bench::measure(
        [&] {
          p.use();
          p.texture("u_field", 0, state.texture());
          p.set("u_alpha", 0.2f);  // chapter 00's stable diffusion number; unread by the copy
          sf::gl::drawFullscreen(target);
        },
        b.options);
    ms[config] = t.gpuMs;
    table.add({config, double(n), kNone, precision, kNone, 1.0, 1.0, std::to_string(state.bytes()), t.gpuMs, t.wallMs, 1000 / t.wallMs,
               kNone, kNone, kNone, kNone, kNone, kNone, kNone});
  }
  return ms;
}

// The look's picture passes (show = look, the default) drawing a kLookPixels^2 picture, all of
// them under one GPU timer as timeStep times a step; -1 where the solver has no look to draw.
constexpr int kLookPixels = 512;
double lookMs(OnePassSmoke& sim, const bench::Options& options) {
  sf::gl::PassList* picture = sim.picturePasses();
  if (!picture) return -1;
  sf::gl::Canvas canvas(kLookPixels, kLookPixels);
  canvas.bind();
  sim.draw();  // once, untimed: the light field made, the picture's target and viewport taken
  return bench::measure(
             [&] {
               for (const auto& pass : picture->passes()) pass.run();
             },
             options)
      .gpuMs;
}

// The bare one pass with each effect, and the smoke scene, at 256^2 velocity and 512^2 smoke;
// the smoke scene's step and look GPU ms into `smokeScene`.
void effectRows(bench::Bench& b, bench::Table& table, bench::Table& perPass, double* smokeSceneStepsPerS, double smokeScene[2]) {
  const int n = 256;
  auto row = [&](const std::string& config, const std::vector<std::string>& effects, double bare) {
    Solver s(b, n, effects, {"smoke_resolution=512"});
    for (int k = 0; k < (b.options.quick ? 3 : 20); ++k) s.session->step();  // the plume under way: fields not all zero
    const long draws = drawsInAStep(s.sim());
    const bench::Timing t = timeStep(s.sim(), b.options);
    if (config == "smoke-scene") timePasses(s.sim(), config, "fp32", b.options, perPass);
    const double look = lookMs(s.sim(), b.options);
    if (config == "smoke-scene") smokeScene[0] = t.gpuMs, smokeScene[1] = look;
    table.add({config, double(n), double(s.sim().scalarCells()), "fp32", s.effects(), double(s.sim().passes().passes().size()),
               double(draws), std::to_string(s.textureBytes()), t.gpuMs, t.wallMs, 1000 / t.wallMs,
               bare > 0 ? bench::Cell(t.gpuMs - bare) : bench::Cell(kNone), kNone, kNone, kNone, kNone, kNone,
               look >= 0 ? bench::Cell(look) : bench::Cell(kNone)});
    return t;
  };
  const double bare = row("bare", {}, 0).gpuMs;
  for (const auto& e : one_pass_smoke::effectSpecs()) row("+" + e.name, {e.name}, bare);
  *smokeSceneStepsPerS = 1000 / row("smoke-scene", {"smoke", "temperature", "buoyancy", "vorticity"}, bare).wallMs;
}

// ---- what compressibility buys: k swept on the one pass's Taylor-Green vortex ----

// Chapter 03 as its program builds it (a Session), k set, on an n^2 velocity grid; `effects`
// on, the rest off; smoke fields on a grid twice as fine; started on the vortex when asked.
std::shared_ptr<sf::app::Simulation> smokeAt(bench::Bench& b, double k, int n, const std::vector<std::string>& effects, bool vortex) {
  auto solver = std::make_shared<Solver>(b, n, effects,
                                         std::vector<std::string>{"k=" + bench::fmt("%.17g", k), "smoke_resolution=" + std::to_string(2 * n)});
  if (vortex) solver->startVortex();
  return std::shared_ptr<sf::app::Simulation>(solver, &solver->sim());
}

// The gas alone on the balanced vortex (startVortex: Mach 0.16 at the default k), k from a tenth
// to ten times the default, on 64^2 (quick) or 128^2, each run for 0.5 s; accuracy at its end as
// chapter 02's sweep: divergence_l2 and nu_implied = -ln(E/E0) / (4 pi^2 t) beside nu. The
// frontier grows the smoke scene instead (smoke, temperature, buoyancy, vorticity; the smoke grid
// twice the velocity's), the program's default plume.
void compressibilitySweep(bench::Bench& b) {
  Solver defaults(b, 32, {}, {});
  const double k0 = defaults.params.number("k"), nu = defaults.params.number("nu");
  bench::Sweep sweep;
  sweep.id = "03";
  sweep.scene = "the one pass on the balanced Taylor-Green vortex";
  sweep.knob = "k";
  sweep.defaultValue = k0;
  sweep.values = bench::aroundDefault(k0, 10, 10);
  sweep.size = b.options.quick ? 64 : 128;
  sweep.frontierSizes = bench::doublingSizes(b.options.quick ? 256 : 1024);
  sweep.make = [&b](double k, int n) { return smokeAt(b, k, n, {}, true); };
  sweep.makeFrontier = [&b](double k, int n) { return smokeAt(b, k, n, {"smoke", "temperature", "buoyancy", "vorticity"}, false); };
  sweep.until = [](double) { return 0.5; };
  sweep.soundSpeed = [](sf::app::Simulation& sim, double) { return static_cast<OnePassSmoke&>(sim).soundSpeed(); };
  bench::vortexDecayAccuracy(sweep, nu);
  bench::sweepStiffness(b, sweep);
}

std::string verdict(bool met) { return met ? "met" : "MISSED"; }

// ---- the read budget: what the one pass reads, and what bounds it on this machine ----------

// The one pass (the gas alone, fp32, 256^2, on the vortex) and its ablations, each a row of
// `table` and of OUT/03-reads.csv beside the yardsticks `at256` measured (copy, stencil-5).
void readBudgetRows(bench::Bench& b, const std::map<std::string, double>& at256, bench::Table& table) {
  const int n = 256;
  bench::Table reads({"config", "size", "precision", "reads", "step_ms", "time_vs_one_pass", "reads_vs_one_pass"});
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("sf-bench03-ablations-" + std::to_string(::getpid()));
  struct Measured {
    std::string config;
    int reads;
    double ms;
  };
  std::vector<Measured> rows;
  auto measureOnePass = [&](const std::string& config, const sf::gl::ShaderLibrary& shaders, int declared) {
    bench::Bench with{b.options, b.context, shaders};
    Solver s(with, n, {}, {"precision=fp32"});
    s.startVortex();
    const int budget = declared >= 0 ? declared : s.sim().passes().passes().at(0).texelsRead();
    const long draws = drawsInAStep(s.sim());  // also its first draw, untimed (the shader's first use compiles it)
    const bench::Timing t = timeStep(s.sim(), b.options);
    if (config != "one-pass")
      table.add({config, double(n), kNone, "fp32", s.effects(), double(s.sim().passes().passes().size()), double(draws),
                 std::to_string(s.textureBytes()), t.gpuMs, t.wallMs, 1000 / t.wallMs, kNone, kNone, kNone, kNone, kNone, kNone, kNone});
    rows.push_back({config, budget, t.gpuMs});
  };
  measureOnePass("one-pass", b.shaders, -1);
  for (const auto& a : one_pass_smoke::onePassAblations())
    measureOnePass("one-pass-" + a.name, one_pass_smoke::ablated(b.shaders, a, scratch), a.reads);
  std::filesystem::remove_all(scratch);
  rows.push_back({"stencil-5", 5, at256.at("stencil-5")});  // diffuse.frag: the cell and its four neighbours
  rows.push_back({"copy", 1, at256.at("copy")});            // lib/copy.frag: the cell
  const Measured base = rows.front();
  for (const Measured& m : rows)
    reads.add({m.config, double(n), "fp32", double(m.reads), m.ms, m.ms / base.ms, double(m.reads) / base.reads});
  const Measured& stencil = rows[rows.size() - 2];
  table.note(bench::fmt("read budget: one-pass / stencil-5 at 256^2 is %.3g in time and ", base.ms / stencil.ms) +
             bench::fmt("%.3g in texels read a cell", double(base.reads) / stencil.reads) + " (" + std::to_string(base.reads) + " / " +
             std::to_string(stencil.reads) + "; OUT/03-reads.csv)");
  std::printf("the read budget (OUT/03-reads.csv):\n%s\n", reads.text().c_str());
  if (!b.options.out.empty()) {
    std::filesystem::create_directories(b.options.out);
    sf::app::writeFileAtomically(b.options.out / "03-reads.csv",
                                 "# chapter 03: the one pass, its ablations and the yardsticks: texels read a cell and GPU ms a step (median), fp32 256^2\n" +
                                     reads.csv());
  }
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(kColumns);
  bench::Table perPass({"config", "size", "precision", "pass", "pass_ms", "reads"});
  const double runTime = b.options.quick ? 0.05 : 0.5;
  const std::vector<GasRow> gas = {
      {"one-pass", "one-pass", 0}, {"one-pass-cubic", "one-pass", 0, "cubic"}, {"split", "split", 0}, {"jacobi-10", "split-jacobi", 10},
      {"jacobi-20", "split-jacobi", 20}, {"jacobi-40", "split-jacobi", 40}};
  std::map<std::string, double> at256;  // config -> step_ms, fp32 at 256^2
  std::string implied;                  // the viscosity each fp32 run's decay implies
  double nu = 0;
  for (int n : {128, 256})
    for (const std::string precision : {"fp32", "fp16"}) {
      for (const GasRow& g : gas) {
        // Quick: the fixed runs at 128^2 only (the 256^2 jacobi-40 run would be most of the time).
        const double t = (b.options.quick && n > 128) ? 0 : runTime;
        const GasResult r = gasRow(b, g, n, precision, t, table, perPass);
        if (n == 256 && precision == "fp32") at256[g.config] = r.gpuMs;
        nu = r.nu;
        if (r.nuImplied > 0 && precision == "fp32")
          implied += (implied.empty() ? "" : ", ") + g.config + " " + std::to_string(n) + "^2 " + bench::fmt("%.3g", r.nuImplied);
      }
      for (const auto& [config, ms] : yardsticks(b, n, precision, table))
        if (n == 256 && precision == "fp32") at256[config] = ms;
    }
  double stepsPerS = 0, smokeScene[2] = {0, 0};
  effectRows(b, table, perPass, &stepsPerS, smokeScene);
  table.note(bench::fmt("the look: a %g^2 picture of the smoke scene ", double(kLookPixels)) +
             bench::fmt("took %.3g GPU ms, ", smokeScene[1]) + bench::fmt("%.3g of its step's (look_ms / step_ms)", smokeScene[1] / smokeScene[0]));
  readBudgetRows(b, at256, table);
  compressibilitySweep(b);  // OUT/03-compressibility.csv

  char line[200];
  const double stencilRatio = at256["one-pass"] / at256["stencil-5"], jacobiRatio = at256["jacobi-40"] / at256["one-pass"];
  std::snprintf(line, sizeof line, "target one-pass / stencil-5 at 256^2 <= 2: %.3g, %s", stencilRatio, verdict(stencilRatio <= 2).c_str());
  table.note(line);
  std::snprintf(line, sizeof line, "target smoke-scene (256^2 + 512^2 smoke) >= 60 steps/s: %.3g steps/s, %s", stepsPerS,
                verdict(stepsPerS >= 60).c_str());
  table.note(line);
  std::snprintf(line, sizeof line, "target jacobi-40 / one-pass at 256^2 >= 10: %.3g, %s", jacobiRatio, verdict(jacobiRatio >= 10).c_str());
  table.note(line);
  table.note("viscosity the vortex's energy decay implies, -ln(ke_retained) / (4 pi^2 run_time), against nu = " +
             bench::fmt("%.3g", nu) + ": " + implied);

  std::printf("each pass alone (OUT/03-passes.csv):\n%s\n", perPass.text().c_str());
  if (!b.options.out.empty()) {
    std::filesystem::create_directories(b.options.out);
    sf::app::writeFileAtomically(b.options.out / "03-passes.csv",
                                 "# chapter 03: each pass of a step timed alone (GPU ms, median)\n" + perPass.csv());
  }
  return table;
}

// ---- the atlas (--atlas): the Taylor-Green vortex, each solver and fetch at each resolution ----

// The gas alone on the balanced vortex (startVortex, the chapter's k and nu) for 0.5 s, the one
// pass with either fetch of the state and chapter 02's split passes, at each resolution, the
// stepping alone timed; the error as chapter 02's atlas: |nu_implied - nu| / nu.
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  const double pi = 3.14159265358979323846, runTime = 0.5;
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{32, 64, 128} : std::vector<int>{32, 64, 128, 256, 512};
  const std::vector<std::pair<std::string, std::vector<std::string>>> methods = {
      {"one-pass", {"solver=one-pass", "state_fetch=bilinear"}},
      {"one-pass-cubic", {"solver=one-pass", "state_fetch=cubic"}},
      {"split", {"solver=split"}}};
  for (const auto& [method, sets] : methods)
    for (int n : sizes) {
      Solver s(b, n, {}, sets);
      s.startVortex();
      const double nu = s.params.number("nu"), e0 = s.sim().diagnose().kinetic_energy;
      const bench::AtlasRun run = bench::runTimed(s.sim(), runTime);
      const double implied = -std::log(s.sim().diagnose().kinetic_energy / e0) / (4 * pi * pi * s.sim().time());
      bench::addAtlasRow(table, "taylor-green", method, "resolution", n, run, std::abs(implied - nu) / nu,
                         "|nu_implied - nu| / nu after 0.5 s");
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv,
                    {"03", "chapter 03, one pass against split passes and Jacobi, the yardsticks, and the cost of each effect"},
                    measureAll, atlasRows);
}
