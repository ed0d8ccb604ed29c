// A chapter's benchmark run as every bench smoke test starts: in quick mode, one repeat, into a
// fresh scratch folder, its CSV read back by column name.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/csv.h"
#include "support/run_command.h"

namespace sf::test {

struct QuickBench {
  std::string dir;    // the folder it wrote into (some benchmarks write more than one CSV)
  CommandResult run;  // what the benchmark printed and its exit code
  std::string text;   // its CSV as written ("" when it wrote none)
  Csv csv;            // the same, parsed (empty when the run failed)

  // Whether the CSV's comments name the renderer (`# renderer ...`), as every benchmark's must.
  bool namesRenderer() const;
  // Whether a comment `# note START...` is there.
  bool noted(const std::string& start) const;
};

// Runs build/bin/PROGRAM --quick --warmup 0 --repeats 1 --out DIR and reads DIR/CSV_NAME; a
// CSV that does not name its renderer fails the test (every benchmark's must).
QuickBench runQuickBench(const std::string& program, const std::string& csvName);

// The row of each `config`, each config once (a second row of one fails the test).
std::map<std::string, size_t> rowOfEachConfig(const QuickBench& bench);

// Every row timed and its timings consistent: step_ms and step_wall_ms positive, step_cpu_ms not
// negative, steps_per_s = 1000 / step_wall_ms (each rounded to 6 significant digits in the CSV,
// so their product is within 1e-5 relative of 1000). Timings are never judged, only checked to be
// numbers a timer could give.
void expectTimedRows(const QuickBench& bench);

// Chapters 05 and 06 splat with every method the context has, one row each: `fastest` (the
// paper's configuration by the fastest method) and `splat-<method>` for the others, all with the
// same particles, none faster than `fastest`. Both rasterizers always; atomics and the gather
// unless the benchmark said the context has none.
void expectOneRowPerSplatMethod(const QuickBench& bench, const std::string& fastest);

// A benchmark's target: noted in the CSV (`# note TARGET...`) and printed with its verdict
// (`... steps/s ..., met` or `, missed`).
void expectTargetWithItsVerdict(const QuickBench& bench, const std::string& target);

// What compressibility buys (bench::sweepStiffness): DIR/<id>-compressibility.csv read back, with
// its columns, five sweep rows or more over a factor of 30 in k at the scene's one size, and rows
// that agree with themselves: realtime_factor = dt x steps_per_s, and c^2 / k the same in every
// row (c = sqrt(k gamma / rho0), the equation of state's, whatever the scene); then the frontier,
// both configs, the sizes growing, realtime_60fps 1 exactly where realtime_factor >= 1 and
// steps_per_s >= 60, and only the last size of each short of it. `compressible`: the sweep
// of a fluid whose density error is of order Mach^2 (chapter 06's is not: it has none), and it
// checks what the issue asks of that reading (in the .cpp, with its factors). Returns the CSV.
Csv expectCompressibilitySweep(const QuickBench& bench, const std::string& id, bool compressible);
// The same for a gas on the Taylor-Green vortex (chapters 02 and 03), with its accuracy figures
// besides: the divergence at the end of each sweep run, finite and >= 0, and the viscosity the
// vortex's energy decay implies, above the parameter's nu (the scheme only adds dissipation to
// the physical one).
void expectVortexSweep(const QuickBench& bench, const std::string& id);

}  // namespace sf::test
