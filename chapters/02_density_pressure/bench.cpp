// Chapter 02's benchmark: what a divergence-free velocity costs, and what the cheap choices cost
// in accuracy.
//
// Three groups of rows (the `config` column), each on a stirred bump: a dense bump (30 % above
// rho0, radius 0.2) off centre in an unbalanced Taylor-Green stir at Mach 0.2, so that the gas
// both rings and turns, with no clamp:
//
//   explicit, jacobi-5 ... jacobi-160
//           after 0.1 s of the explicit gas, one step with that many Jacobi iterations after
//           the explicit pressure (explicit = 0), at each size: step_ms (GPU, the whole step)
//           and divergence_l2, the L2 of D u after the step. Every row starts from the same
//           state and runs the same passes before the projection, so the rows differ only by
//           the iterations.
//   cg      the same step's velocity before any projection (the explicit row's), projected
//           exactly by the CPU twin's sparse conjugate gradient (Eigen, double precision):
//           divergence_l2 after it, its CPU time in cpu_ms and its iterations in cg_iterations.
//   linear, tait-7, advective, conservative
//           1000 steps of the stirred bump at 128^2 (quick: 64^2) with the linear law or
//           Tait's gamma = 7 (the same k), or with each continuity form: mass_drift after the
//           1000 steps, density_max (the largest rho/rho0 seen), the dt the auto step chose,
//           and step_ms. No density clamp, so the drift is the scheme's.
//
// And, in a file of its own (OUT/02-pulse.csv), the crest of a small pulse (1 % of rho0)
// against time: `t`, `front_radius` (the crest's radius, measured from the density field) and
// `sound_speed`, for the book's plot of the front against c t.
//
// And OUT/02-compressibility.csv, what compressibility buys (bench::sweepStiffness): k swept on
// the balanced Taylor-Green vortex, each run's realtime factor beside its density error, Mach
// number, divergence and implied viscosity, then the real-time frontier.
//
// Timings are llvmpipe's on the machine at hand unless a GPU is there; the table prints ratios
// to read, never a verdict.
//
//   ./course bench 02            128^2 and 256^2; writes build/bench/02.csv and 02-pulse.csv
//   ./course bench 02 --quick    the same sizes with 5 timed runs, the 1000-step runs at 64^2
//   bench02_density_pressure --atlas [--quick]   the vortex for ./course atlas (tools/atlas): OUT/02-atlas.csv

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/files.h"
#include "density_pressure.h"
#include "gl/paths.h"

namespace bench = sf::app::bench;
using density_pressure::DensityPressure;
using density_pressure::Velocity;

namespace {

// The chapter's solver with its defaults and `sets`, started on the stirred bump.
struct Solver {
  sf::app::Registry params;
  sf::app::Scene scene;  // empty: the state is set below
  std::unique_ptr<DensityPressure> sim;

  Solver(bench::Bench& b, int n, const std::vector<std::string>& sets) {
    density_pressure::declareParameters(params);
    params.setNumber("resolution", n);
    params.set("density_clamp", "false");
    for (const auto& s : sets) params.assign(s);
    sim = std::make_unique<DensityPressure>(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
    density_pressure::GasScene stirred;
    stirred.bumps.push_back({0.35, 0.6, 0.2, 0.3});
    stirred.taylorGreen.present = true;
    stirred.taylorGreen.amplitude = 0.2;
    stirred.taylorGreen.balanced = false;
    const density_pressure::GasState start = density_pressure::initialState(stirred, n, sim->equationOfState());
    sim->setState(start.density, start.velocity);
  }
};

Velocity velocityOf(DensityPressure& sim) {
  const auto c = sf::cpu::splitChannels(sim.velocity().download(), sim.width(), sim.height(), 2);
  return {c[0], c[1]};
}

// A whole step under one GPU timer: every pass's run function in order (PassList::run would start
// a timer per pass, and GL timer queries do not nest).
bench::Timing timeStep(DensityPressure& sim, const bench::Options& options) {
  return bench::measure(
      [&] {
        for (const auto& pass : sim.passes().passes()) pass.run();
      },
      options);
}

const std::vector<std::string> kColumns = {"config", "size", "jacobi", "steps", "dt", "step_ms", "step_wall_ms",
                                           "divergence_l2", "mass_drift", "density_max", "cpu_ms", "cg_iterations"};

// The Jacobi rows and the CG row at one size.
void projections(bench::Bench& b, int n, bench::Table& table) {
  const double developTime = 0.1;
  Solver developing(b, n, {"jacobi=0"});
  while (developing.sim->time() < developTime) developing.sim->step();
  const sf::cpu::Grid rho = developing.sim->density().downloadChannel(0);
  const Velocity u = velocityOf(*developing.sim);

  Velocity beforeProjection;
  for (int m : {0, 5, 10, 20, 40, 80, 160}) {
    Solver s(b, n, {"jacobi=" + std::to_string(m)});
    s.sim->setState(rho, u);
    s.sim->step();
    const double divergence = s.sim->diagnose().divergence_l2;
    if (m == 0) beforeProjection = velocityOf(*s.sim);
    const double dt = s.sim->dt();
    const bench::Timing t = timeStep(*s.sim, b.options);
    table.add({m == 0 ? std::string("explicit") : "jacobi-" + std::to_string(m), double(n), double(m), 1.0, dt, t.gpuMs,
               t.wallMs, divergence, "-", "-", "-", "-"});
  }

  // [listing cg-reference]
  // The exact projection of the same velocity, on the CPU: Eigen's sparse CG on L = D G.
  std::vector<double> ms;
  density_pressure::ExactProjection exact;
  for (int k = 0; k < std::max(1, std::min(b.options.repeats, 3)); ++k) {
    const auto start = std::chrono::steady_clock::now();
    exact = density_pressure::projectExact(beforeProjection, float(1.0 / n), 1e-6);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  const double divergence = density_pressure::divergenceL2(exact.velocity, float(1.0 / n));
  // [/listing]
  table.add({std::string("cg"), double(n), "-", 1.0, "-", "-", "-", divergence, "-", "-", bench::median(ms),
             double(exact.iterations)});
}

// 1000 steps of one configuration: the mass it lost or gained, the densest it got, its step.
void longRun(bench::Bench& b, const std::string& config, const std::vector<std::string>& sets, bench::Table& table) {
  const int n = b.options.quick ? 64 : 128, steps = 1000;
  Solver s(b, n, sets);
  const double m0 = s.sim->diagnose().mass;
  double densityMax = 0;
  for (int k = 0; k < steps; ++k) {
    s.sim->step();
    if (k % 20 == 19) densityMax = std::max(densityMax, double(s.sim->density().downloadChannel(0).maxCoeff()));
  }
  const sf::cpu::Diagnostics d = s.sim->diagnose();
  const double rho0 = s.params.number("rho0");
  const bench::Timing t = timeStep(*s.sim, b.options);
  table.add({config, double(n), 0.0, double(steps), s.sim->dt(), t.gpuMs, t.wallMs, d.divergence_l2, d.mass / m0 - 1,
             densityMax / rho0, "-", "-"});
}

// [listing crest-radius]
// The radius of the pulse's crest: the density excess averaged over rings one cell wide about
// the centre, its largest ring beyond r = 0.05, refined by a parabola through it and its two
// neighbours (the same measure as the chapter's sound test, on the downloaded field).
double crestRadius(const sf::cpu::Grid& rho) {
  const int n = int(rho.cols()), rings = n / 2;
  const double dx = 1.0 / n, mean = rho.cast<double>().mean();
  std::vector<double> sum(rings, 0), count(rings, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int ring = int(std::hypot((i + 0.5) * dx - 0.5, (j + 0.5) * dx - 0.5) / dx);
      if (ring < rings) sum[ring] += rho(j, i) - mean, count[ring] += 1;
    }
  auto at = [&](int k) { return sum[k] / count[k]; };
  int best = int(0.05 / dx) + 1;
  for (int k = best; k < rings - 1; ++k)
    if (at(k) > at(best)) best = k;
  if (best >= rings - 1) return std::nan("");
  const double shift = 0.5 * (at(best - 1) - at(best + 1)) / (at(best - 1) - 2 * at(best) + at(best + 1));
  return (best + 0.5 + shift) * dx;
}
// [/listing]

// The pulse's crest against time: a bump of 1 % (radius 0.1) at the centre of a gas at rest,
// c = 1, no viscosity, 128^2, its crest measured every four steps until it nears the walls.
bench::Table pulseFront(bench::Bench& b) {
  bench::Table table({"t", "front_radius", "sound_speed", "size", "dt"});
  const int n = 128;
  sf::app::Registry params;
  density_pressure::declareParameters(params);
  params.setNumber("resolution", n);
  params.assign("nu=0");
  sf::app::Scene scene;
  DensityPressure sim(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  density_pressure::GasScene pulse;
  pulse.bumps.push_back({0.5, 0.5, 0.1, 0.01});
  const density_pressure::GasState start = density_pressure::initialState(pulse, n, sim.equationOfState());
  sim.setState(start.density, start.velocity);
  while (sim.time() < 0.4 / sim.soundSpeed()) {
    for (int k = 0; k < 4; ++k) sim.step();
    const double r = crestRadius(sim.density().downloadChannel(0));
    if (sim.time() >= 0.05 / sim.soundSpeed()) table.add({sim.time(), r, sim.soundSpeed(), double(n), sim.dt()});
  }
  return table;
}

// ---- what compressibility buys: k swept on the balanced Taylor-Green vortex ----

// The vortex of amplitude 0.1 domain/s (Mach 0.1 at the default c = 1) in its balanced density,
// on an n^2 grid at stiffness k: the chapter's defaults otherwise, density clamp off.
std::shared_ptr<DensityPressure> vortexAt(bench::Bench& b, double k, int n, const std::vector<std::string>& sets = {}) {
  struct Owner {
    sf::app::Registry params;
    sf::app::Scene scene;
    std::unique_ptr<DensityPressure> sim;
  };
  auto owner = std::make_shared<Owner>();
  density_pressure::declareParameters(owner->params);
  owner->params.setNumber("resolution", n);
  owner->params.setNumber("k", k);
  owner->params.set("density_clamp", "false");
  for (const auto& set : sets) owner->params.assign(set);
  owner->sim = std::make_unique<DensityPressure>(sf::app::Setup{owner->params, b.shaders, owner->scene, 1, b.context.info()});
  density_pressure::GasScene vortex;
  vortex.taylorGreen.present = true;
  vortex.taylorGreen.amplitude = 0.1;
  const density_pressure::GasState start = density_pressure::initialState(vortex, n, owner->sim->equationOfState());
  owner->sim->setState(start.density, start.velocity);
  return std::shared_ptr<DensityPressure>(owner, owner->sim.get());
}

// k from a tenth to ten times the default, on 64^2 (quick) or 128^2, each run for 0.5 s; the
// accuracy figures at its end: divergence_l2, and the viscosity its kinetic energy's decay
// implies, nu_implied = -ln(E/E0) / (4 pi^2 t) (the vortex's |k|^2 = 2 pi^2), beside nu.
void compressibilitySweep(bench::Bench& b) {
  sf::app::Registry defaults;
  density_pressure::declareParameters(defaults);
  const double k0 = defaults.number("k"), nu = defaults.number("nu");
  bench::Sweep sweep;
  sweep.id = "02";
  sweep.scene = "the balanced Taylor-Green vortex";
  sweep.knob = "k";
  sweep.defaultValue = k0;
  sweep.values = bench::aroundDefault(k0, 10, 10);
  sweep.size = b.options.quick ? 64 : 128;
  sweep.frontierSizes = bench::doublingSizes(b.options.quick ? 256 : 1024);
  sweep.make = [&b](double k, int n) { return vortexAt(b, k, n); };
  sweep.until = [](double) { return 0.5; };
  sweep.soundSpeed = [](sf::app::Simulation& sim, double) { return static_cast<DensityPressure&>(sim).soundSpeed(); };
  bench::vortexDecayAccuracy(sweep, nu);
  bench::sweepStiffness(b, sweep);
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(kColumns);
  for (int n : {128, 256}) projections(b, n, table);
  longRun(b, "linear", {"gamma=1"}, table);
  longRun(b, "tait-7", {"gamma=7"}, table);
  longRun(b, "advective", {"continuity=advective"}, table);
  longRun(b, "conservative", {"continuity=conservative"}, table);

  // What compressibility buys: OUT/02-compressibility.csv.
  compressibilitySweep(b);

  // The sound measurement has columns of its own: OUT/02-pulse.csv beside OUT/02.csv.
  const bench::Table pulse = pulseFront(b);
  std::printf("the pulse's crest (OUT/02-pulse.csv):\n%s\n", pulse.text().c_str());
  if (!b.options.out.empty()) {
    std::filesystem::create_directories(b.options.out);
    sf::app::writeFileAtomically(b.options.out / "02-pulse.csv",
                                 "# chapter 02: the crest of a 1 % pulse at 128^2 against time, measured from the density\n" + pulse.csv());
  }
  return table;
}

// ---- the atlas (--atlas): the Taylor-Green vortex, each velocity scheme at each resolution ----

// The balanced vortex of the stiffness sweep (vortexAt, the default k and nu) run for 0.5 s at
// each velocity scheme and resolution, the stepping alone timed; the error is the relative
// excess of the viscosity its energy's decay implies, |nu_implied - nu| / nu, nu_implied =
// -ln(E/E0) / (4 pi^2 t): the scheme's own numerical viscosity, in units of the physical one.
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  sf::app::Registry defaults;
  density_pressure::declareParameters(defaults);
  const double k = defaults.number("k"), nu = defaults.number("nu"), pi = 3.14159265358979323846, runTime = 0.5;
  const std::vector<int> sizes = b.options.quick ? std::vector<int>{32, 64, 128} : std::vector<int>{32, 64, 128, 256, 512};
  for (const std::string scheme : {"semi-lagrangian", "maccormack"})
    for (int n : sizes) {
      const std::shared_ptr<DensityPressure> sim = vortexAt(b, k, n, {"velocity_scheme=" + scheme});
      const double e0 = sim->diagnose().kinetic_energy;
      const bench::AtlasRun run = bench::runTimed(*sim, runTime);
      const double implied = -std::log(sim->diagnose().kinetic_energy / e0) / (4 * pi * pi * sim->time());
      bench::addAtlasRow(table, "taylor-green", scheme, "resolution", n, run, std::abs(implied - nu) / nu,
                         "|nu_implied - nu| / nu after 0.5 s");
    }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv,
                    {"02", "chapter 02, what divergence-free costs: Jacobi iterations against CG, linear against Tait, "
                           "advective against conservative continuity"},
                    measureAll, atlasRows);
}
