// Chapter 10's benchmark: what each gallery scene costs, split by the effects it names.
//
// Every scene of scenes/ (the full size; --quick: its small variant in scenes/small/, as the book
// builds) is built as the program builds it (scenes::configure, a Session), stepped `warmup`
// steps, then timed step by step under the pass list's own GPU timers (bench::timeSteps). Each
// pass counts toward the effect that added it (gl::Pass::by, as --describe names it) or toward
// "core", the solver's own passes; each field toward the effect whose construction made it
// (app::effectThatMade, as --describe names it) or "core".
//
// Rows of OUT/10.csv, for each scene: one row per part ("core", then each running effect in the
// chapter's order), and a row "total". Columns: config (the scene's name), variant (small |
// full), solver, cells (the grid: n^2 or n^3), part, ms (the median GPU ms a step of that part's
// passes; total: the whole step's), passes (the part's passes in a step), texture_bytes (the
// part's fields; total: all the solver's, Session::solverFields; written whole: %g would round
// it), step_wall_ms (total only; '-'
// elsewhere), steps (the steps timed). On llvmpipe the GPU timer measures its CPU threads.
//
//   ./course bench 10            the full-size gallery; writes build/bench/10.csv
//   ./course bench 10 --quick    the small variants, the quick repetitions: seconds, for the book
#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/session.h"
#include "scenes.h"

namespace bench = sf::app::bench;

namespace {

const std::vector<std::string> kColumns = {"config", "variant", "solver",    "cells",        "part",
                                           "ms",     "passes",  "texture_bytes", "step_wall_ms", "steps"};

void addScene(bench::Bench& b, bench::Table& table, const std::string& name) {
  const bool small = b.options.quick;
  scenes::Configured c = scenes::configure(scenes::galleryScene(name, small));
  sf::app::Session session(c.chapter, c.params, c.scene, b.shaders, 1, b.context);
  sf::app::Simulation& sim = session.sim();

  // The parts, in order: core, then the running effects (the passes' `by`, in the step's order).
  std::map<std::string, std::string> partOf;  // pass name -> part
  std::vector<std::string> parts = {"core"};
  std::map<std::string, int> passes;
  for (const sf::gl::Pass& p : sim.passes().passes()) {
    const std::string part = p.by.empty() ? "core" : p.by;
    partOf[p.name] = part;
    ++passes[part];
    if (std::find(parts.begin(), parts.end(), part) == parts.end()) parts.push_back(part);
  }
  std::map<std::string, size_t> bytes;
  size_t total = 0;
  for (const sf::gl::LiveField& f : session.solverFields()) {
    const std::string by = sf::app::effectThatMade(f.serial);
    const std::string part = by.empty() ? "core" : by;
    bytes[part] += f.bytes, total += f.bytes;
    if (std::find(parts.begin(), parts.end(), part) == parts.end()) parts.push_back(part);  // an effect with fields, no pass
  }
  const int warmup = b.options.warmup, repeats = b.options.repeats;  // --quick: fewer, as the header says
  const bench::StepTiming t = bench::timeSteps(sim, warmup, repeats, [&](const std::string& pass) {
    const auto it = partOf.find(pass);
    if (it == partOf.end()) throw std::logic_error("bench 10: pass '" + pass + "' was not in " + name + "'s list when it was built");
    return it->second;
  });

  const std::string solver = c.scene.string(c.scene.table(), "solver", "");
  const std::string cells = std::to_string(sim.width()) + "x" + std::to_string(sim.height()) +
                            (sim.depth() > 1 ? "x" + std::to_string(sim.depth()) : "");
  const std::string variant = small ? "small" : "full";
  for (const std::string& part : parts) {
    const auto ms = t.passMs.find(part);
    table.add({name, variant, solver, cells, part, ms == t.passMs.end() ? 0.0 : ms->second, double(passes[part]),
               std::to_string(bytes[part]), std::string("-"), double(t.steps)});
  }
  int all = 0;
  for (const auto& [part, count] : passes) all += count;
  table.add({name, variant, solver, cells, std::string("total"), t.gpuMs, double(all), std::to_string(total), t.wallMs, double(t.steps)});
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"10", "scenes: every gallery scene's ms per step split by effect, and its texture bytes"},
                    [](bench::Bench& b) {
                      bench::Table table(kColumns);
                      for (const std::string& name : scenes::gallery()) addScene(b, table, name);
                      table.note("ms: the median GPU ms a step of the part's passes (total: the whole step); texture_bytes: "
                                 "the part's fields, as --describe attributes them");
                      return table;
                    });
}
