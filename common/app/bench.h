// Benchmarks: what a pass costs, measured on the device at hand and written down with the
// device's name. Timings live here and never in tests (DESIGN §5).
//
// A chapter's benchmark is a small program, bench<NN>_<name>, whose main() is one call to
// sf::app::bench::run: it gets a headless context and the options, fills a Table, and the
// framework prints it and writes OUT/<NN>.csv. A benchmark that also gives an atlas body runs
// that instead with --atlas, into OUT/<NN>-atlas.csv (its validation case at each setting of its
// accuracy knobs, for tools/atlas; below).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "app/grid_solver.h"
#include "app/simulation.h"
#include "gl/context.h"
#include "gl/pass.h"
#include "gl/shader.h"

namespace sf::app::bench {

// A table of named columns; each cell a number or a string (a scheme, a precision).
using Cell = std::variant<double, std::string>;

class Table {
 public:
  explicit Table(std::vector<std::string> columns);

  // One row, a cell for each column in order; throws std::logic_error on a count mismatch.
  void add(std::vector<Cell> row);

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::vector<Cell>>& rows() const { return rows_; }

  // A finding worked out from the rows ("from radius 3 on, the rasterizer is the fastest"), one
  // line of text: printed under the table and written as a '# note ' line above the CSV's header.
  void note(std::string line) { notes_.push_back(std::move(line)); }
  const std::vector<std::string>& notes() const { return notes_; }

  // Aligned plain text for the terminal: numbers to 4 significant digits, right-aligned.
  std::string text() const;
  // CSV: a header line of the column names, then the rows, numbers to 6 significant digits (%g).
  std::string csv() const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<Cell>> rows_;
  std::vector<std::string> notes_;
};

struct Options {
  bool quick = false;         // fewer sizes and repetitions: seconds, for the book build
  std::filesystem::path out;  // where <NN>.csv goes; empty: print the table only
  int warmup = 3;             // runs before timing: shader compile, first-use allocations
  int repeats = 20;           // timed runs; the median is reported
  bool atlas = false;         // the atlas rows instead of the table (a benchmark that has them)
};

// The median of a few timings: unlike the mean, one run disturbed by the OS does not move it.
double median(std::vector<double> values);

struct Timing {
  double gpuMs = 0;   // median GL_TIME_ELAPSED of one run (on llvmpipe: its CPU threads' work)
  double wallMs = 0;  // median wall-clock time of one run, from submission to glFinish
};

// Runs `work` options.warmup times, then options.repeats times each inside a GpuTimer and
// followed by glFinish, and reports the medians. `work` must not start timer queries itself
// (GL does not nest GL_TIME_ELAPSED): time a Pass's run function, not PassList::run.
Timing measure(const std::function<void()>& work, const Options& options);

// The pass called `name` in a solver's list; throws std::logic_error listing the names there.
const gl::Pass& findPass(const gl::PassList& passes, const std::string& name);

// ---- a solver's whole steps (chapters 05 and 06) ----

// CPU time of the whole process, every thread, in ms: on llvmpipe its rendering threads are the
// process's, so this is a step's work whatever else the machine runs (the wall time grows with
// the machine's load and this does not).
double processCpuMs();

struct StepTiming {
  double gpuMs = 0;   // median of the step's passes' own GPU timers, summed (as the panel shows them)
  double wallMs = 0;  // median wall-clock time of Simulation::step() up to glFinish
  double cpuMs = 0;   // median process CPU time of one step (processCpuMs)
  std::map<std::string, double> passMs;  // a column's name -> the median of the passes it sums
  int steps = 0;      // the steps timed
  // Each pass's read budget as --describe prints it (gl::readsNote; "" where it declares none),
  // in the step's order, after the last step timed.
  std::vector<std::pair<std::string, std::string>> reads;
};

// `warmup` steps, then up to `repeats` steps timed one by one, each under the PassList's own
// per-pass timers (bench::measure would open a timer around them, and GL timer queries do not
// nest): the medians. `columnOf` names the column each pass adds to (it should throw for a pass
// it has no column for, which would otherwise vanish from the split unseen). `done`, when given,
// is asked before each timed step: true stops the timing (a run to a given time).
StepTiming timeSteps(Simulation& sim, int warmup, int repeats, const std::function<std::string(const std::string&)>& columnOf,
                     const std::function<bool()>& done = {});

// What a picture costs: the median GPU time of the solver's picture passes
// (Simulation::picturePasses, under their own timers) over `repeats` pictures of its present
// state drawn at width x height, the first (which compiles and allocates) left out. Throws when
// the solver's picture has no passes (a display that is not a look): the row would be empty.
double pictureMs(Simulation& sim, int width, int height, int repeats);

// ---- the notes a solver's benchmark ends with (chapters 05 and 06) ----

// One number printed into a string (a printf format for a double).
std::string fmt(const char* format, double v);
// "target CONFIG >= T steps/s on llvmpipe: X steps/s (WHAT), met|missed", X from the step's wall
// time, and the renderer named when it is not llvmpipe.
std::string targetNote(const std::string& config, double targetStepsPerS, const StepTiming& t, const std::string& what,
                       const gl::ContextInfo& info);
// "CONFIG by pass (GPU ms): a 1.2, b 3.4; wall W ms a step, process CPU C ms": the `columns` the
// step timed, in their order, each without its "_ms".
std::string passSplitNote(const std::string& config, const StepTiming& t, const std::vector<std::string>& columns);

// "CONFIG reads by pass (gl::Reads, as --describe prints them): a 5 texels a cell; b 8 texels a
// particle, 4 buffer values a particle": each pass the step timed, its budget beside it.
std::string passReadsNote(const std::string& config, const StepTiming& t);

// What a benchmark body is handed.
struct Bench {
  const Options& options;
  gl::Context& context;  // headless, current
  const gl::ShaderLibrary& shaders;
};

struct Info {
  std::string id;     // "00": the CSV is OUT/<id>.csv
  std::string title;  // one line, printed above the table
};

// ---- what compressibility buys: the stiffness sweep and the real-time frontier ----
//
// The method's trade (chapters 02, 03, 05, 06, 07): a softer stiffness k means a slower sound
// speed c, a longer acoustic dt, and more simulated seconds per wall second, for a density error
// of order Mach^2 = (|u|/c)^2. A chapter names its paper scene, the knob that sets c (k; chapter
// 06 has none: gravity g, its wave speed sqrt(g h)), the values to sweep (its default among them)
// and its accuracy figure; sweepStiffness does the rest, the same way in every chapter.

// Five values about a default, evenly spaced in log: def / below, def / sqrt(below), def itself
// (exactly), def sqrt(above), def above.
std::vector<double> aroundDefault(double def, double below, double above);
// The grids a frontier tries: 32^2 up to `largest`^2, doubling.
std::vector<int> doublingSizes(int largest);

struct Sweep {
  std::string id;      // "05": the table is OUT/<id>-compressibility.csv
  std::string scene;   // the scene's name, for the notes
  std::string knob;    // the parameter swept: "k" (chapter 06: "gravity"), the table's column "k"
  double defaultValue = 0;       // the chapter's: it must be one of `values`
  std::vector<double> values;    // ascending
  int size = 0;                  // the sweep's grid cells across
  std::vector<int> frontierSizes;  // ascending: the grids the frontier tries
  // Builds the scene's solver, at rest at its start, with knob = value on a size^2 grid.
  std::function<std::shared_ptr<Simulation>(double value, int size)> make;
  // The scene the frontier grows, when it is not `make`'s (chapter 03: the smoke plume, whose
  // smoke grid is twice the velocity's); its density error and Mach number are still the sweep's.
  std::function<std::shared_ptr<Simulation>(double value, int size)> makeFrontier;
  // The simulated time each sweep run goes to (it may depend on the value: chapter 06's Ritter time).
  std::function<double(double value)> until;
  // The sound (wave) speed at rest, domain/s, of a solver made at `value`.
  std::function<double(Simulation&, double value)> soundSpeed;
  // The stats the sweep reads (Diagnostics::extra): its density error ("" where the chapter has
  // none: the cells say '-') and its Mach number (chapter 06: the Froude number).
  std::string densityErrorStat = "density_error", machStat = "mach";
  // The chapter's accuracy figures at the end of a run at `value` (`start`: diagnose() before its
  // first step).
  std::vector<std::string> accuracyColumns;
  std::function<std::vector<double>(Simulation&, const cpu::Diagnostics& start, double value)> accuracy;
};

// The accuracy of a gas on the balanced Taylor-Green vortex (chapters 02 and 03), for a sweep of
// a GridSolver: the columns divergence_l2 (at the end), nu_implied (the viscosity the energy's
// decay implies, -ln(E/E0) / (4 pi^2 t): the vortex's |k|^2 = 2 pi^2) and nu, the parameter's.
void vortexDecayAccuracy(Sweep& sweep, double nu);

// Runs the sweep, then the frontier, and returns their table (also printed, and written as
// OUT/<id>-compressibility.csv when there is an OUT):
//   config "sweep": a run of the scene on the size^2 grid to until(k) at each k, the wall clock
//           stopped while the state is read back: steps, dt (the mean: simulated time over the
//           steps), steps_per_s (steps over the wall seconds of stepping), realtime_factor
//           (simulated over wall seconds), density_error and mach (the largest of ten readings
//           spread over the run, after its start), and the accuracy columns at its end.
//   config "frontier-default", "frontier-realtime": the scene's start on each frontier size at the
//           default k and at the realtime k (the largest swept k whose run reached real time with
//           mach < 1, any Froude number in chapter 06; the smallest swept k where none did), at
//           least one warm-up step (`warmup`) then up to `repeats` (at most 5 quick, 20 full)
//           timed (bench::timeSteps): dt the auto step after them, steps_per_s = 1000 / step_wall_ms,
//           realtime_factor = dt x steps_per_s, realtime_60fps 1 when both realtime_factor >= 1
//           and steps_per_s >= 60 (a step for every frame of 60 fps; the drawing is not counted).
//           density_error and mach are the sweep's at that k (of order Mach^2: set by k and the
//           flow, not by the grid). The sizes stop at the first that misses. Where the realtime
//           k is the default, the realtime rows are the default's, measured once.
// Columns: config, k, c, dt, steps, steps_per_s, realtime_factor, density_error, mach, size,
// particles (the stats' particles_in_domain, chapter 06's particles; 0 for a grid),
// realtime_60fps, then the accuracy columns ('-' where a row does not measure one). The notes
// name the realtime k and each frontier's largest real-time grid.
Table sweepStiffness(Bench& b, const Sweep& sweep);

// ---- the atlas: accuracy against wall seconds per simulated second (tools/atlas) ----
//
// With --atlas, a chapter's benchmark runs its validation case at each setting of its accuracy
// knobs instead of its table, one row a run, into OUT/<id>-atlas.csv (atlasTable's columns).
// tools/atlas gathers those files, divides wall by simulated seconds and draws the course's
// work-precision plots; the benchmark only runs and measures.

// One run of a validation case, timed: its steps, the simulated seconds they covered and the
// wall seconds the stepping alone took (each step waited for with glFinish). The run's first
// step is not among them: on llvmpipe it pays for compiling the solver's shaders.
struct AtlasRun {
  long steps = 0;
  double simulated = 0, wall = 0;
};
// Steps `sim` until its time reaches `until`: one untimed step, then the timed ones. `observe`,
// called after every step with the clock stopped, reads back what the error needs.
AtlasRun runTimed(GridSolver& sim, double until, const std::function<void()>& observe = {});

// The columns: case, method (a polyline of the plot), setting (the run's knobs, "resolution=64"),
// knob (the one its method varies), value (the knob's), steps, simulated_s, wall_s, error (the
// case's measure), measure (what the error is, in words). `setting` empty: "knob=value".
Table atlasTable();
void addAtlasRow(Table& table, const std::string& caseName, const std::string& method, const std::string& knob, double value,
                 const AtlasRun& run, double error, const std::string& measure, const std::string& setting = "");

// The whole benchmark program: parses --quick, --out DIR, --warmup N, --repeats N; opens a
// headless context; calls `body`; prints the renderer and the table; writes the CSV (with the
// renderer and the options as '#' comment lines) atomically. Returns the exit code: 2 for bad
// input (sf::app::UsageError or a bad flag), 1 for other failures.
// `atlas`, when given, is the body --atlas runs instead (its table goes to OUT/<id>-atlas.csv).
int run(int argc, char** argv, const Info& info, const std::function<Table(Bench&)>& body,
        const std::function<Table(Bench&)>& atlas = {});

}  // namespace sf::app::bench
