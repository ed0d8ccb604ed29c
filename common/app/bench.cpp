#include "app/bench.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/errors.h"
#include "app/files.h"
#include "app/grid_solver.h"
#include "gl/canvas.h"
#include "gl/gl.h"

namespace sf::app::bench {

namespace {

// For people: `sig` significant digits without an exponent for the sizes a benchmark meets;
// whole numbers (grid sizes, counts) as integers.
std::string formatNumber(double v, int sig) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[64];
  if (v == std::round(v) && std::abs(v) < 1e12) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  const int magnitude = int(std::floor(std::log10(std::abs(v))));
  if (magnitude < -4 || magnitude >= 12) {
    std::snprintf(buf, sizeof buf, "%.*g", sig, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, sig - 1 - magnitude), v);
  }
  return buf;
}

std::string cellText(const Cell& c) {
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  return formatNumber(std::get<double>(c), 4);
}

// For programs that read the CSV: 6 significant digits, an exponent where it is shorter.
std::string cellCsv(const Cell& c) {
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", std::get<double>(c));
  return buf;
}

// RFC 4180: a field with a comma, a quote or a line break is quoted, its quotes doubled.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

Table::Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void Table::add(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("bench table: a row of " + std::to_string(row.size()) + " cells for " +
                           std::to_string(columns_.size()) + " columns");
  rows_.push_back(std::move(row));
}

std::string Table::text() const {
  std::vector<size_t> width(columns_.size());
  for (size_t c = 0; c < columns_.size(); ++c) width[c] = columns_[c].size();
  for (const auto& row : rows_)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], cellText(row[c]).size());

  std::ostringstream s;
  auto pad = [&](const std::string& text, size_t w, bool right) {
    const std::string fill(w - text.size(), ' ');
    s << (right ? fill + text : text + fill);
  };
  for (size_t c = 0; c < columns_.size(); ++c) {
    if (c) s << "  ";
    pad(columns_[c], width[c], true);
  }
  s << "\n";
  for (size_t c = 0; c < columns_.size(); ++c) s << (c ? "  " : "") << std::string(width[c], '-');
  s << "\n";
  for (const auto& row : rows_) {
    for (size_t c = 0; c < row.size(); ++c) {
      if (c) s << "  ";
      // Numbers line up on the right, words read from the left.
      pad(cellText(row[c]), width[c], std::holds_alternative<double>(row[c]));
    }
    s << "\n";
  }
  return s.str();
}

std::string Table::csv() const {
  std::ostringstream s;
  for (size_t c = 0; c < columns_.size(); ++c) s << (c ? "," : "") << csvField(columns_[c]);
  s << "\n";
  for (const auto& row : rows_) {
    for (size_t c = 0; c < row.size(); ++c) s << (c ? "," : "") << csvField(cellCsv(row[c]));
    s << "\n";
  }
  return s.str();
}

double median(std::vector<double> v) {
  if (v.empty()) throw std::logic_error("median of no values");
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2) return v[mid];
  const double upper = v[mid];
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + mid));
}

// [listing bench-measure]
Timing measure(const std::function<void()>& work, const Options& o) {
  // Warm-up: the first runs pay for shader compilation and lazy allocations in the driver.
  for (int k = 0; k < o.warmup; ++k) work();
  glFinish();
  gl::GpuTimer timer;
  std::vector<double> gpu, wall;
  for (int k = 0; k < o.repeats; ++k) {
    const auto start = std::chrono::steady_clock::now();
    timer.begin();
    work();
    timer.end();
    glFinish();  // GL calls only queue work: wait until it is done before reading the clock
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    gpu.push_back(timer.waitMs());
  }
  gl::checkError("bench::measure");
  return {median(gpu), median(wall)};
}
// [/listing]

const gl::Pass& findPass(const gl::PassList& passes, const std::string& name) {
  for (const auto& p : passes.passes())
    if (p.name == name) return p;
  std::string names;
  for (const auto& n : passes.names()) names += (names.empty() ? "" : ", ") + n;
  throw std::logic_error("no pass '" + name + "' in the solver; its passes: " + (names.empty() ? "none" : names));
}

double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double pictureMs(Simulation& sim, int width, int height, int repeats) {
  gl::Canvas canvas(width, height);
  std::vector<double> ms;
  for (int r = 0; r < std::max(repeats, 1) + 1; ++r) {
    canvas.bind();
    sim.draw();
    gl::PassList* picture = sim.picturePasses();
    if (!picture) throw std::logic_error("bench: the picture drew no picture passes (is the display a look?)");
    picture->collect(true);
    if (r > 0) ms.push_back(picture->totalMs());
  }
  return median(ms);
}

StepTiming timeSteps(Simulation& sim, int warmup, int repeats, const std::function<std::string(const std::string&)>& columnOf,
                     const std::function<bool()>& done) {
  for (int k = 0; k < warmup; ++k) sim.step();
  glFinish();
  std::vector<double> gpu, wall, cpu;
  std::map<std::string, std::vector<double>> perColumn;
  for (int k = 0; k < repeats && !(done && done()); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = processCpuMs();
    sim.step();
    glFinish();  // GL calls only queue work: the step is done when the GPU is
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    cpu.push_back(processCpuMs() - cpuStart);
    sim.passes().collect(true);
    std::map<std::string, double> step;
    for (const auto& p : sim.passes().passes()) step[columnOf(p.name)] += p.ms;
    for (const auto& [column, ms] : step) perColumn[column].push_back(ms);
    gpu.push_back(sim.passes().totalMs());
  }
  if (wall.empty()) throw std::logic_error("bench::timeSteps: no step timed");
  StepTiming t;
  t.gpuMs = median(gpu);
  t.wallMs = median(wall);
  t.cpuMs = median(cpu);
  t.steps = int(wall.size());
  for (const auto& [column, values] : perColumn) t.passMs[column] = median(values);
  for (const auto& p : sim.passes().passes()) t.reads.emplace_back(p.name, gl::readsNote(p));
  return t;
}

AtlasRun runTimed(GridSolver& sim, double until, const std::function<void()>& observe) {
  AtlasRun r;
  // The first step untimed: on llvmpipe it pays for compiling the solver's shaders.
  sim.step();
  if (observe) observe();
  glFinish();
  const double t0 = sim.time();
  while (sim.time() < until) {
    const auto start = std::chrono::steady_clock::now();
    sim.step();
    glFinish();  // the step's work done, not only queued
    r.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++r.steps;
    if (observe) observe();
  }
  r.simulated = sim.time() - t0;
  return r;
}

Table atlasTable() {
  return Table({"case", "method", "setting", "knob", "value", "steps", "simulated_s", "wall_s", "error", "measure"});
}

void addAtlasRow(Table& table, const std::string& caseName, const std::string& method, const std::string& knob, double value,
                 const AtlasRun& run, double error, const std::string& measure, const std::string& setting) {
  const std::string shown = setting.empty() ? knob + "=" + fmt("%g", value) : setting;
  table.add({caseName, method, shown, knob, value, double(run.steps), run.simulated, run.wall, error, measure});
  std::printf("atlas: %s, %s, %s: %ld steps, %.4g simulated s in %.4g wall s, error %.4g\n", caseName.c_str(), method.c_str(),
              shown.c_str(), run.steps, run.simulated, run.wall, error);
  std::fflush(stdout);
}

int run(int argc, char** argv, const Info& info, const std::function<Table(Bench&)>& body, const std::function<Table(Bench&)>& atlas) {
  Options o;
  CLI::App cli{"bench " + info.id + " — " + info.title};
  cli.add_flag("--quick", o.quick, "fewer sizes and repetitions (a few seconds; the book build uses it)");
  cli.add_option("--out", o.out, "write the table as DIR/" + info.id + ".csv (default: print it only)")->type_name("DIR");
  auto* warmup = cli.add_option("--warmup", o.warmup, "untimed runs before timing (default 3, quick 1)")->check(CLI::Range(0, 100000));
  auto* repeats = cli.add_option("--repeats", o.repeats, "timed runs, the median is reported (default 20, quick 5)")->check(CLI::Range(1, 100000));
  if (atlas)
    cli.add_flag("--atlas", o.atlas, "the accuracy-versus-time rows of tools/atlas instead of the table: DIR/" + info.id + "-atlas.csv");
  if (const int code = parseCommandLine(cli, argc, argv); code >= 0) return code;
  if (o.quick && !warmup->count()) o.warmup = 1;
  if (o.quick && !repeats->count()) o.repeats = 5;

  return exitCodeOf([&] {
    if (!o.out.empty()) {
      // Checked before measuring, not after: a folder that cannot be made is bad input.
      std::error_code ec;
      std::filesystem::create_directories(o.out, ec);
      if (ec) throw UsageError("--out " + o.out.string() + ": cannot create the folder (" + ec.message() + ")");
    }
    auto context = gl::Context::headless();
    const gl::ShaderLibrary shaders = gl::ShaderLibrary::reference();
    Bench bench{o, *context, shaders};
    const Table table = o.atlas ? atlas(bench) : body(bench);

    // Numbers only mean something with the device named: it heads the table and the CSV.
    const gl::ContextInfo& gl = context->info();
    std::ostringstream about;
    about << "# bench " << info.id << ": " << info.title << "\n"
          << "# renderer " << gl.renderer << "\n"
          << "# gl_version " << gl.version << " (" << gl.platform << ")\n"
          << "# timing median of " << o.repeats << " runs after " << o.warmup << " warm-up runs"
          << (o.quick ? ", quick" : "") << "\n";
    for (const std::string& line : table.notes()) about << "# note " << line << "\n";
    std::cout << "bench " << info.id << ": " << info.title << "\n"
              << "renderer: " << gl.renderer << ", OpenGL " << gl.version << " (" << gl.platform << ")\n"
              << "median of " << o.repeats << " runs after " << o.warmup << " warm-up runs" << (o.quick ? " (quick)" : "")
              << "\n\n"
              << table.text();
    if (!table.notes().empty()) std::cout << "\n";
    for (const std::string& line : table.notes()) std::cout << line << "\n";
    std::cout << std::flush;
    if (!o.out.empty()) {
      const auto file = o.out / (info.id + (o.atlas ? "-atlas" : "") + ".csv");
      writeFileAtomically(file, about.str() + table.csv());
      std::cout << "\nwrote " << file.string() << "\n";
    }
    return 0;
  });
}

std::string fmt(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string targetNote(const std::string& config, double targetStepsPerS, const StepTiming& t, const std::string& what,
                       const gl::ContextInfo& info) {
  const double stepsPerS = 1000 / t.wallMs;
  const bool llvmpipe = info.renderer.find("llvmpipe") != std::string::npos;
  return "target " + config + " >= " + fmt("%g", targetStepsPerS) + " steps/s on llvmpipe: " + fmt("%.3g", stepsPerS) +
         " steps/s (" + what + "), " + (stepsPerS >= targetStepsPerS ? "met" : "missed") +
         (llvmpipe ? "" : " (measured on " + info.renderer + ", not llvmpipe)");
}

std::string passSplitNote(const std::string& config, const StepTiming& t, const std::vector<std::string>& columns) {
  std::string split;
  for (const std::string& c : columns) {
    const auto it = t.passMs.find(c);
    if (it == t.passMs.end()) continue;
    split += (split.empty() ? "" : ", ") + c.substr(0, c.size() - 3) + " " + fmt("%.3g", it->second);
  }
  return config + " by pass (GPU ms): " + split + "; wall " + fmt("%.3g", t.wallMs) + " ms a step, process CPU " +
         fmt("%.3g", t.cpuMs) + " ms";
}

std::string passReadsNote(const std::string& config, const StepTiming& t) {
  std::string each;
  for (const auto& [pass, note] : t.reads)
    each += (each.empty() ? "" : "; ") + pass + (note.empty() ? " (none declared)" : " " + note.substr(note.find(' ') + 1));
  return config + " reads by pass (gl::Reads, as --describe prints them): " + each;
}

// ---- what compressibility buys ----

namespace {

double statOf(const cpu::Diagnostics& d, const std::string& name) {
  for (const auto& [key, value] : d.extra)
    if (key == name) return value;
  throw std::logic_error("bench::sweepStiffness: the solver's stats have no column " + name);
}

// What the sweep measured at one value of the knob.
struct SweepRun {
  double value = 0, c = 0, simulated = 0, wallS = 0, densityError = 0, mach = 0;
  long steps = 0;
  std::vector<double> accuracy;
  double stepsPerS() const { return steps / wallS; }
  double realtimeFactor() const { return simulated / wallS; }
};

// The scene to until(value), the wall clock running only while it steps; ten readings of the
// density error and the Mach number spread over the run, the last at its end (none of the start:
// the seeded state is the scene's, not the run's).
SweepRun runTo(const Sweep& sweep, double value) {
  const std::shared_ptr<Simulation> sim = sweep.make(value, sweep.size);
  SweepRun r;
  r.value = value;
  r.c = sweep.soundSpeed(*sim, value);
  const double until = sweep.until(value);
  const cpu::Diagnostics start = sim->diagnose();
  auto read = [&](const cpu::Diagnostics& d) {
    if (!sweep.densityErrorStat.empty()) r.densityError = std::max(r.densityError, statOf(d, sweep.densityErrorStat));
    r.mach = std::max(r.mach, statOf(d, sweep.machStat));
  };
  double simulated = 0, nextReading = until / 10;
  glFinish();
  while (simulated < until) {
    const auto begin = std::chrono::steady_clock::now();
    while (simulated < until && simulated < nextReading) {
      sim->step();
      simulated += sim->dt();
      ++r.steps;
    }
    glFinish();  // the steps are done when the GPU is
    r.wallS += std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    read(sim->diagnose());
    nextReading += until / 10;
  }
  r.simulated = simulated;
  if (sweep.accuracy) r.accuracy = sweep.accuracy(*sim, start, value);
  return r;
}

}  // namespace

Table sweepStiffness(Bench& b, const Sweep& sweep) {
  if (std::find(sweep.values.begin(), sweep.values.end(), sweep.defaultValue) == sweep.values.end())
    throw std::logic_error("bench::sweepStiffness: the default " + sweep.knob + " is not among the values swept");
  std::vector<std::string> columns = {"config", "k", "c", "dt", "steps", "steps_per_s", "realtime_factor", "density_error",
                                      "mach", "size", "particles", "realtime_60fps"};
  columns.insert(columns.end(), sweep.accuracyColumns.begin(), sweep.accuracyColumns.end());
  Table table(columns);
  const Cell none = std::string("-");
  auto densityCell = [&](double v) { return sweep.densityErrorStat.empty() ? none : Cell(v); };

  std::vector<SweepRun> runs;
  for (double value : sweep.values) {
    const SweepRun r = runTo(sweep, value);
    std::vector<Cell> row = {Cell(std::string("sweep"))};
    for (double v : {value, r.c, r.simulated / r.steps, double(r.steps), r.stepsPerS(), r.realtimeFactor()}) row.emplace_back(v);
    row.push_back(densityCell(r.densityError));
    for (double v : {r.mach, double(sweep.size)}) row.emplace_back(v);
    row.insert(row.end(), 2, none);  // particles and realtime_60fps: the frontier's
    for (double a : r.accuracy) row.emplace_back(a);
    table.add(row);
    runs.push_back(r);
  }

  // The realtime k: the stiffest run that kept up with the wall clock and stayed below Mach 1.
  const SweepRun* realtime = nullptr;
  // (Chapter 06's Froude number is the flow's, not a compressibility: a supercritical flow is no gas.)
  for (const SweepRun& r : runs)
    if (r.realtimeFactor() >= 1 && (r.mach < 1 || sweep.densityErrorStat.empty())) realtime = &r;
  const bool reached = realtime != nullptr;
  if (!realtime) realtime = &runs.front();
  const SweepRun* standard = nullptr;
  for (const SweepRun& r : runs)
    if (r.value == sweep.defaultValue) standard = &r;
  table.note(sweep.scene + " at " + std::to_string(sweep.size) + "^2: " +
             (reached ? "the stiffest " + sweep.knob + " that runs in real time is " + fmt("%g", realtime->value)
                      : "no " + sweep.knob + " swept runs in real time; the frontier's realtime rows take the softest, " +
                            fmt("%g", realtime->value)) +
             " (realtime factor " + fmt("%.3g", realtime->realtimeFactor()) + ", density error " +
             (sweep.densityErrorStat.empty() ? "-" : fmt("%.3g", realtime->densityError)) + ", " + sweep.machStat + " " +
             fmt("%.3g", realtime->mach) + ")");

  const int warmup = std::max(1, b.options.warmup), repeats = std::min(b.options.repeats, b.options.quick ? 5 : 20);
  for (const auto& [config, run] : {std::pair<std::string, const SweepRun*>{"frontier-default", standard}, {"frontier-realtime", realtime}}) {
    int largest = 0;
    double particlesThere = 0;
    if (config == "frontier-realtime" && run == standard) {
      // The realtime k is the default: its frontier is the one just measured, not a second
      // reading of the same runs that the machine's noise could make disagree with the first.
      const std::vector<std::vector<Cell>> measured = table.rows();
      for (std::vector<Cell> row : measured)
        if (std::get<std::string>(row[0]) == "frontier-default") {
          row[0] = config;
          table.add(row);
        }
      table.note(config + " (" + sweep.knob + " = " + fmt("%g", run->value) + "): the default's");
      continue;
    }
    for (int n : sweep.frontierSizes) {
      const std::shared_ptr<Simulation> sim = (sweep.makeFrontier ? sweep.makeFrontier : sweep.make)(run->value, n);
      const StepTiming t = timeSteps(*sim, warmup, repeats, [](const std::string&) { return std::string("step_ms"); });
      const double stepsPerS = 1000 / t.wallMs, dt = sim->dt(), factor = dt * stepsPerS;
      const bool keepsUp = factor >= 1 && stepsPerS >= 60;
      double particles = 0;
      for (const auto& [key, value] : sim->diagnose().extra)
        if (key == "particles_in_domain" || key == "particles") particles = value;  // chapter 06 counts them as "particles"
      std::vector<Cell> row = {Cell(config)};
      for (double v : {run->value, run->c, dt, double(t.steps), stepsPerS, factor}) row.emplace_back(v);
      row.push_back(densityCell(run->densityError));
      for (double v : {run->mach, double(n), particles, keepsUp ? 1.0 : 0.0}) row.emplace_back(v);
      while (row.size() < columns.size()) row.push_back(none);
      table.add(row);
      if (!keepsUp) break;  // a larger grid costs more a step and takes a shorter one
      largest = n, particlesThere = particles;
    }
    table.note(config + " (" + sweep.knob + " = " + fmt("%g", run->value) + "): " +
               (largest ? "the largest grid that runs in real time at 60 fps is " + std::to_string(largest) + "^2" +
                              (particlesThere > 0 ? " (" + fmt("%.0f", particlesThere) + " particles)" : "")
                        : "no grid tried runs in real time at 60 fps"));
  }

  std::printf("what compressibility buys (OUT/%s-compressibility.csv):\n%s\n", sweep.id.c_str(), table.text().c_str());
  for (const std::string& line : table.notes()) std::printf("%s\n", line.c_str());
  if (!b.options.out.empty()) {
    std::string about = "# bench " + sweep.id + ": what compressibility buys, " + sweep.scene + ", " + sweep.knob + " swept\n" +
                        "# renderer " + b.context.info().renderer + "\n";
    for (const std::string& line : table.notes()) about += "# note " + line + "\n";
    std::filesystem::create_directories(b.options.out);
    writeFileAtomically(b.options.out / (sweep.id + "-compressibility.csv"), about + table.csv());
  }
  return table;
}

void vortexDecayAccuracy(Sweep& sweep, double nu) {
  sweep.accuracyColumns = {"divergence_l2", "nu_implied", "nu"};
  sweep.accuracy = [nu](Simulation& sim, const cpu::Diagnostics& start, double) {
    const cpu::Diagnostics end = sim.diagnose();
    const double t = dynamic_cast<GridSolver&>(sim).time(), pi = 3.14159265358979323846;
    return std::vector<double>{end.divergence_l2, -std::log(end.kinetic_energy / start.kinetic_energy) / (4 * pi * pi * t), nu};
  };
}

std::vector<double> aroundDefault(double def, double below, double above) {
  return {def / below, def / std::sqrt(below), def, def * std::sqrt(above), def * above};
}

std::vector<int> doublingSizes(int largest) {
  std::vector<int> sizes;
  for (int n = 32; n <= largest; n *= 2) sizes.push_back(n);
  return sizes;
}

}  // namespace sf::app::bench
