// Chapter 01's benchmark: what accuracy costs in time.
//
// Each scheme (with MacCormack's limiter on and off) at each precision and sampling is run
// twice over:
//   cost      ms per step, and per pass, at two grid sizes (Zalesak's scene, rotation at cfl 1);
//   accuracy  Zalesak's slotted disk after exactly one revolution (stepsPerPeriod() steps),
//             against the initial field, which is the exact solution again (validation.md):
//               l1_error    sum |phi - phi0| dx^2     (the disk's area is about 0.058)
//               area_ratio  area where phi > 0.5, over the same area at the start (1 is exact)
//               peak_lost   1 - max(phi) / max(phi0): smearing lowers the peak; below 0, an overshoot
// The accuracy run uses the smaller size only: each row's numbers all belong to its `size`, and
// the rows of the larger size leave the accuracy columns empty ("-"). One revolution is 565
// steps at 128^2 and 1133 at 256^2, most of the benchmark's time, so --quick runs it at the
// default settings only (fp32, bilinear): one row a scheme, enough to order them. The full run
// measures every row: fp16's error, and hardware sampling's (llvmpipe filters exactly, so there
// it nearly repeats bilinear's; a GPU's 8-bit filter weights may not).
//
// fp16 costs accuracy beyond its 3 digits on llvmpipe: its pass writes truncate instead of
// rounding (book/00-hello-grid.md), so every step shaves up to one unit in the last place off the
// dye, a bias that a thousand steps accumulate into a lower peak and a thinner disk.
//
// On a steady flow the velocity pass fills its texture once and then costs nothing; the other
// passes are the scheme's: semi-Lagrangian 1, MacCormack 3, BFECC 4 full-grid passes a step.
//
//   ./course bench 01            256^2 (accuracy too) and 512^2; writes build/bench/01.csv
//   ./course bench 01 --quick    128^2 (accuracy too) and 256^2, 5 runs each: seconds
//   bench01_advection --atlas [--quick]   Zalesak's disk for ./course atlas (tools/atlas): OUT/01-atlas.csv

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "advection.h"
#include "app/bench.h"
#include "gl/paths.h"

namespace bench = sf::app::bench;

namespace {

// One configuration of the chapter's solver: the rows of the table.
struct Variant {
  std::string scheme, limiter, precision, sampling;
};

std::vector<Variant> variants() {
  std::vector<Variant> out;
  const std::vector<std::pair<std::string, std::string>> schemes = {
      {"semi-lagrangian", "-"}, {"maccormack", "on"}, {"maccormack", "off"}, {"bfecc", "on"}};
  for (const auto& [scheme, limiter] : schemes)
    for (const std::string precision : {"fp16", "fp32"})
      for (const std::string sampling : {"bilinear", "hardware"}) out.push_back({scheme, limiter, precision, sampling});
  return out;
}

// The chapter's solver on Zalesak's scene, as `./course run 01 --scene zalesak.toml` builds it.
struct Solver {
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<advection::Advection> sim;

  Solver(bench::Bench& b, const Variant& v, int n)
      : scene(sf::app::Scene::load(sf::sourceRoot() / "chapters/01_advection/scenes/zalesak.toml")) {
    advection::declareParameters(params);
    scene.applyParams(params);
    params.set("scheme", v.scheme);
    if (v.limiter != "-") params.set("limiter", v.limiter == "on" ? "true" : "false");
    params.set("precision", v.precision);
    params.set("sampling", v.sampling);
    params.setNumber("resolution", n);
    sim = std::make_unique<advection::Advection>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

struct Accuracy {
  double l1Error, areaRatio, peakLost;
};

// [listing zalesak-errors]
// One revolution of the slotted disk: the exact solution is where it started.
Accuracy oneRevolution(advection::Advection& sim) {
  const sf::cpu::Grid start = sim.dye().downloadChannel(0);
  const int steps = sim.stepsPerPeriod();
  for (int k = 0; k < steps; ++k) sim.step();
  const sf::cpu::Grid end = sim.dye().downloadChannel(0);

  const double cellArea = sim.dx() * sim.dx();
  const double l1 = double((end - start).abs().sum()) * cellArea;
  // Cells more than half full: the shape as a contour at 0.5 would draw it.
  const double area = double((end > 0.5f).count()), area0 = double((start > 0.5f).count());
  return {l1, area / area0, 1.0 - double(end.maxCoeff()) / double(start.maxCoeff())};
}
// [/listing]

// "forward 0.41 + backward 0.4 + correct 0.62": each pass of the list, timed alone.
std::string passTimes(advection::Advection& sim, const bench::Options& options) {
  std::string out;
  for (const auto& pass : sim.passes().passes()) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.2g", bench::measure(pass.run, options).gpuMs);
    out += (out.empty() ? "" : " + ") + pass.name + " " + ms;
  }
  return out;
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table({"scheme", "limiter", "precision", "sampling", "size", "step_ms", "step_wall_ms", "pass_ms",
                      "zalesak_steps", "l1_error", "area_ratio", "peak_lost"});
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{128, 256} : std::vector<int>{256, 512};
  const int accuracySize = sizes.front();

  // Size by size, so that the rows to compare (the same grid, another scheme) stand together.
  for (int n : sizes)
    for (const Variant& v : variants()) {
      Solver solver(b, v, n);
      advection::Advection& sim = *solver.sim;
      std::vector<bench::Cell> accuracy = {"-", "-", "-", "-"};
      const bool defaults = v.precision == "fp32" && v.sampling == "bilinear";
      if (n == accuracySize && (!b.options.quick || defaults)) {
        const Accuracy a = oneRevolution(sim);
        accuracy = {double(sim.stepsPerPeriod()), a.l1Error, a.areaRatio, a.peakLost};
      }

      // A whole step: every pass's run function in order, under one timer (PassList::run would
      // start a timer per pass, and GL timer queries do not nest).
      const bench::Timing step = bench::measure(
          [&] {
            for (const auto& pass : sim.passes().passes()) pass.run();
          },
          b.options);

      std::vector<bench::Cell> row = {v.scheme, v.limiter, v.precision, v.sampling, double(n), step.gpuMs, step.wallMs,
                                      passTimes(sim, b.options)};
      row.insert(row.end(), accuracy.begin(), accuracy.end());
      table.add(row);
    }
  return table;
}

// ---- the atlas (--atlas): Zalesak's disk, each scheme at each resolution ----

// One revolution (oneRevolution's run and L1 error) at each scheme, fp32 and bilinear (the
// defaults), and each resolution, the stepping alone timed. Quick: 32^2 to 128^2; full: to 512^2.
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{32, 64, 128} : std::vector<int>{32, 64, 128, 256, 512};
  const std::vector<std::pair<std::string, Variant>> methods = {
      {"semi-lagrangian", {"semi-lagrangian", "-", "fp32", "bilinear"}},
      {"maccormack", {"maccormack", "on", "fp32", "bilinear"}},
      {"maccormack-unlimited", {"maccormack", "off", "fp32", "bilinear"}},
      {"bfecc", {"bfecc", "on", "fp32", "bilinear"}}};
  for (const auto& [method, v] : methods)
    for (int n : sizes) {
      Solver solver(b, v, n);
      advection::Advection& sim = *solver.sim;
      const sf::cpu::Grid start = sim.dye().downloadChannel(0);
      // Exactly stepsPerPeriod() steps: the clock's sum of dt stops half a step short of T.
      const bench::AtlasRun run = bench::runTimed(sim, (sim.stepsPerPeriod() - 0.5) * sim.dt());
      const sf::cpu::Grid end = sim.dye().downloadChannel(0);
      const double l1 = double((end - start).abs().sum()) * sim.dx() * sim.dx();
      bench::addAtlasRow(table, "zalesak", method, "resolution", n, run, l1, "L1 sum |phi - phi0| dx^2 after one revolution");
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"01", "chapter 01, what accuracy costs: advection schemes, time per step and Zalesak error"},
                    measureAll, atlasRows);
}
