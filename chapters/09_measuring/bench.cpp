// Chapter 09's benchmark: what the WCSPH costs, pass by pass, and what each liquid costs per
// simulated second on the same dam break (scenes/dam_break.toml), beside the front's distance
// from Martin & Moyce's experiment and the density error that cost buys.
//
// Each row is a fresh solver built as `./course run 09 --scene dam_break` builds it (the
// chapter's parameters at their defaults, the scene's [params], then the row's settings), run
// from rest, each step timed (bench::timeSteps: its passes' GPU timers and the wall clock up to
// glFinish). step_ms is the median wall time of a step (what a run pays: the dt limits read the
// particles back), dt the mean step (simulated time over the steps), cost_s_per_sim_s =
// step_ms / 1000 / dt, the wall seconds one simulated second takes: the two liquids take very
// different steps, so a step's cost alone says nothing of which is faster. density_error is the
// largest of the stats' density_error read at each Martin & Moyce time the run passes and at
// its end (compression only: max rho / rho0 - 1), mach the same for the stats' Mach number,
// front_error the mean over those times of |Z - Z_experiment|, Z = x_front / a (chapter 05's
// surgeFront; '-' where the run passed none of their times), front_z the last such Z.
//
// Rows (`config`): flip-65k (chapter 05's liquid), wcsph-65k, fluidcs11-65k (the two SPH
// configurations) on the 65k dam break, to T = 0.832 (Martin & Moyce's first time); quick: 8
// steps from rest (their dt is the early flow's, longer than later). flip-4k, wcsph-4k, fluidcs11-4k: dam_break_small, to
// T = 2.547 (quick: 1.219). wcsph-16k, wcsph-262k: the same column at resolution 128 and 512, a
// few steps (quick: wcsph-1k at resolution 32 instead of 262k), for the passes' cost as N grows.
// Columns: config, solver, particles, steps, step_ms, step_gpu_ms, dt, cost_s_per_sim_s,
// realtime_factor (1 / cost), density_error, mach, front_error, front_z, t_end, then the WCSPH's
// passes, each run alone where the row's run ended (bench::measure: its median wall time up to
// glFinish): dt_limits_ms, count_ms, scan_ms, scatter_ms, density_ms, forces_ms, integrate_ms
// ('-' for flip). step_gpu_ms is the passes' own GPU timers summed (for the SPH's compute
// passes on llvmpipe: about nothing, see measure()). The notes print FLIP / WCSPH per simulated second (cost_wcsph / cost_flip)
// for each configuration and size.
//
//   ./course bench 09            every row (the 65k rows run thousands of steps: many minutes)
//   ./course bench 09 --quick    the book's: the 65k rows a few steps from rest, the small ones
//                                to T = 1.219
#include <unistd.h>  // gethostname

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/bench.h"
#include "app/errors.h"
#include "app/scene.h"
#include "gl/paths.h"
#include "measuring.h"
#include "pic_flip.h"
#include "wcsph.h"

namespace bench = sf::app::bench;
using bench::fmt;

namespace {

const char* kScene = "chapters/09_measuring/scenes/dam_break.toml";
const std::string kNone = "-";
constexpr double kColumnWidth = 0.25;  // the scene's a

// Martin & Moyce 1952, figure 3 (n^2 = 2), as ../shared/reference/validation.md tabulates it:
// at T = t sqrt(2 g / a) the front is at Z = x / a.
struct Point {
  double T, Z;
};
const std::vector<Point> kMartinMoyce = {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134},
                                         {4.034, 4.944}, {4.418, 5.881}, {5.091, 6.980}, {5.685, 7.945}, {6.306, 8.966}};

const std::vector<std::string> kPassColumns = {"dt_limits_ms", "count_ms", "scan_ms", "scatter_ms", "density_ms", "forces_ms", "integrate_ms"};

// The WCSPH's passes by name; chapter 05's all go to one column the table leaves out.
std::string passColumn(const std::string& pass) {
  if (pass == "dt limits") return "dt_limits_ms";
  for (const char* p : {"count", "scan", "scatter", "density", "forces", "integrate"})
    if (pass == p) return pass + "_ms";
  return "flip_ms";
}

struct Solver {
  sf::app::Chapter chapter = measuring::chapter();
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<sf::app::Simulation> sim;

  Solver(bench::Bench& b, const std::vector<std::string>& sets) : scene(sf::app::Scene::load(sf::sourceRoot() / kScene)) {
    chapter.declareAll(params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    sim = chapter.create(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

double stat(const sf::cpu::Diagnostics& d, const std::string& name) {
  for (const auto& [key, value] : d.extra)
    if (key == name) return value;
  throw std::logic_error("bench09: the stats have no " + name);
}

struct Row {
  std::string config, solver;
  double particles = 0, dt = 0, cost = 0, densityError = 0, mach = 0, frontError = NAN, frontZ = NAN, tEnd = 0;
  bench::StepTiming t;
  std::map<std::string, double> passWallMs;  // each SPH pass alone, wall ms
};

// One row: the solver from rest, to simulated time `until` or `steps` steps, whichever comes first.
Row measure(bench::Bench& b, const std::string& config, const std::vector<std::string>& sets, double until, int steps,
            bench::Table& table) {
  Solver s(b, sets);
  Row row{config, s.params.choice("solver")};
  const double g = s.params.number("gravity"), timeScale = std::sqrt(2 * g / kColumnWidth);
  size_t next = 0;
  double frontSum = 0;
  int fronts = 0;
  auto look = [&] {  // the stats where the run stands
    const sf::cpu::Diagnostics d = s.sim->diagnose();
    row.densityError = std::max(row.densityError, stat(d, "density_error"));
    row.mach = std::max(row.mach, stat(d, "mach"));
    return stat(d, "front_x") / kColumnWidth;
  };
  auto simTime = [&] { return static_cast<sf::app::GridSolver&>(*s.sim).time(); };
  row.t = bench::timeSteps(*s.sim, 0, steps, passColumn, [&] {
    while (next < kMartinMoyce.size() && simTime() * timeScale >= kMartinMoyce[next].T) {
      const double z = look();
      frontSum += std::abs(z - kMartinMoyce[next].Z), ++fronts, row.frontZ = z;
      ++next;
    }
    return simTime() >= until;
  });
  look();
  row.tEnd = simTime();
  row.particles = stat(s.sim->diagnose(), "particles");
  row.dt = row.t.steps > 0 ? row.tEnd / row.t.steps : 0;
  row.cost = row.dt > 0 ? row.t.wallMs / 1000 / row.dt : NAN;
  if (fronts > 0) row.frontError = frontSum / fronts;
  auto cell = [](double v) { return std::isfinite(v) ? bench::Cell(v) : bench::Cell(kNone); };
  std::vector<bench::Cell> cells = {row.config, row.solver, row.particles, double(row.t.steps), row.t.wallMs, row.t.gpuMs, row.dt,
                                    cell(row.cost), cell(1 / row.cost), row.densityError, row.mach, cell(row.frontError),
                                    cell(row.frontZ), row.tEnd};
  // Each SPH pass alone, where the run ended: its wall time up to glFinish (bench::measure). On
  // llvmpipe a compute dispatch runs before its timer query closes, so the passes' GPU timers
  // read about nothing; the wall clock around one pass does not.
  if (row.solver != "flip")
    for (const sf::gl::Pass& pass : s.sim->passes().passes()) row.passWallMs[passColumn(pass.name)] = bench::measure(pass.run, b.options).wallMs;
  for (const std::string& c : kPassColumns) {
    const auto it = row.passWallMs.find(c);
    cells.push_back(it == row.passWallMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
  }
  table.add(cells);
  return row;
}

std::vector<std::string> columns() {
  std::vector<std::string> c = {"config", "solver", "particles", "steps", "step_ms", "step_gpu_ms", "dt", "cost_s_per_sim_s",
                                "realtime_factor", "density_error", "mach", "front_error", "front_z", "t_end"};
  c.insert(c.end(), kPassColumns.begin(), kPassColumns.end());
  return c;
}

// "FLIP / WCSPH per simulated second (SIZE): wcsph X, fluidcs11 Y", each cost_sph / cost_flip.
void noteRatio(bench::Table& table, const std::string& size, const Row& flip, const Row& wcsph, const Row& fluidcs11) {
  table.note("FLIP / WCSPH per simulated second (" + size + ", cost_s_per_sim_s of the SPH over FLIP's): wcsph " +
             fmt("%.3g", wcsph.cost / flip.cost) + ", fluidcs11 " + fmt("%.3g", fluidcs11.cost / flip.cost));
}

bench::Table measureAll(bench::Bench& b) {
  if (!b.context.info().hasCompute()) throw sf::app::UsageError("bench09: the WCSPH needs compute shaders (OpenGL 4.3)");
  bench::Table table(columns());
  const bool quick = b.options.quick;
  const double g = 9.81, timeScale = std::sqrt(2 * g / kColumnWidth);
  const int many = 1 << 30;
  // The 65k dam break: to Martin & Moyce's first time (quick: 8 steps from rest).
  const double early = kMartinMoyce[0].T / timeScale;
  const int big = quick ? 8 : many;
  const Row flip = measure(b, "flip-65k", {"solver=flip"}, early, big, table);
  const Row wcsph = measure(b, "wcsph-65k", {"solver=wcsph"}, early, big, table);
  const Row fluid = measure(b, "fluidcs11-65k", {"solver=wcsph", "config=fluidcs11"}, early, big, table);
  // The small dam break, to a later time.
  const double late = (quick ? kMartinMoyce[1].T : kMartinMoyce[3].T) / timeScale;
  const std::vector<std::string> small = {"resolution=64"};
  auto with = [&](std::vector<std::string> sets) {
    sets.insert(sets.end(), small.begin(), small.end());
    return sets;
  };
  const Row flipSmall = measure(b, "flip-4k", with({"solver=flip"}), late, many, table);
  const Row wcsphSmall = measure(b, "wcsph-4k", with({"solver=wcsph"}), late, many, table);
  const Row fluidSmall = measure(b, "fluidcs11-4k", with({"solver=wcsph", "config=fluidcs11"}), late, many, table);
  // The passes as N grows: the same column at other resolutions, a few steps from rest.
  const int few = quick ? 3 : 20;
  measure(b, "wcsph-16k", {"solver=wcsph", "resolution=128"}, 1, few, table);
  if (quick) measure(b, "wcsph-1k", {"solver=wcsph", "resolution=32"}, 1, few, table);
  else measure(b, "wcsph-262k", {"solver=wcsph", "resolution=512"}, 1, few, table);

  noteRatio(table, "65k" + std::string(quick ? ", a few steps from rest" : ""), flip, wcsph, fluid);
  noteRatio(table, "4k, to T = " + fmt("%.4g", late * timeScale), flipSmall, wcsphSmall, fluidSmall);
  std::string split;
  for (const std::string& c : kPassColumns)
    if (wcsph.passWallMs.count(c)) split += (split.empty() ? "" : ", ") + c.substr(0, c.size() - 3) + " " + fmt("%.3g", wcsph.passWallMs.at(c));
  table.note("wcsph-65k by pass (wall ms, each pass alone): " + split + "; a whole step " + fmt("%.3g", wcsph.t.wallMs) + " ms");
  // Where and when it ran, for the book's citation of a checked-in full run (book/measured/).
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  table.note("machine " + std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores");
  table.note("date " + std::string(date));
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"09", "chapter 09, WCSPH beside PIC/FLIP: the SPH's passes, and each liquid's cost per simulated "
                                       "second on the dam break with its front against Martin & Moyce"},
                    measureAll);
}
