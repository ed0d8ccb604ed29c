// Chapter 07's benchmark: what obstacles cost, by kind and by gradient, in chapter 03's smoke and
// chapter 05's liquid; how close the finite-difference normal comes to the analytic one; what a
// moving obstacle (its field redrawn every step) costs against a still one; and the Strouhal
// number of the von Karman street behind the cylinder of scenes/smoke_past_cylinder.toml.
//
// Every timing row is a fresh solver built as `./course run 07 --scene <scene>` builds it (the
// fluid's parameters and effects at their defaults, the scene's [params], then the row's
// settings), on a scene the benchmark writes into a scratch folder: one shape of the row's kind
// in a gas at rest (smoke: effects = ["obstacles"] and nothing else, so that the step is chapter
// 03's one pass plus the obstacle passes) or in a pool of water 0.4 deep (liquid: chapter 05's
// PIC/FLIP, 4 particles a cell). `warmup` steps, then `repeats` steps timed one by one (chapter 05's
// columns: step_wall_ms the median wall-clock time of a step up to glFinish, step_ms the median
// GPU time its passes' timers give, each <pass>_ms the median of that pass, step_cpu_ms the
// process's CPU time, all threads, steps_per_s = 1000 / step_wall_ms).
//   <fluid>-none                no [[obstacle]]: the effect builds nothing (obstacle_bytes 0)
//   <fluid>-<kind>              circle, box, capsule, metaballs, terrain, mask; obstacle_gradient = fd
//                               (the mask: a disk, drawn into a PNG by the benchmark)
//   <fluid>-<kind>-analytic     the analytic kinds with obstacle_gradient = analytic
//   <fluid>-circle-moving       the circle on a linear path (fd): the field is redrawn every step
// The normal's accuracy, every obstacle row: over the band cells (0 <= phi < dx, phi the shape's
// own distance at the cell centre: the cells whose velocity the boundary pass corrects), the angle
// in degrees between the field's gradient (the "obstacle_grad_x/y" dumps) and the shape's own
// analytic gradient (obstacles_cpu.h's sampleObstacles; for the mask, the disk's exact normal).
// The cylinder row (the full run only): scenes/smoke_past_cylinder.toml run until the cylinder
// has gone its way (half a period of a linear path, one period of a circular one), every step
// timed, the probe (wake.h) read every kProbeEvery steps a few diameters behind the cylinder; after the
// start-up (kStartupDiameters of travel) the shedding frequency from the probe's zero crossings,
// St = f D / U (and the spectrum's peak as a cross-check), the Reynolds number U D / nu and with
// the fetch's numerical viscosity (wake::reynolds), the Mach number U / c.
// Columns: config, fluid, kind, gradient, moving, grid, particles, steps, texture_bytes,
// obstacle_bytes (the fields "obstacle", "obstacle velocity", "mask distance"), step_ms,
// step_wall_ms, step_cpu_ms, steps_per_s, fluid_ms (every pass of the fluid's own), mask_distance_ms,
// obstacle_field_ms, obstacle_gradient_ms, obstacle_boundary_ms, push_out_ms ('-' where a row has
// no such pass), band_cells, normal_err_mean_deg, normal_err_max_deg, reynolds, reynolds_eff,
// mach, shedding_hz, strouhal, strouhal_spectral ('-' outside the cylinder row), look_ms (the
// liquid-none and liquid-circle rows: the median GPU time of chapter 05's look, its picture
// passes, drawing the row's state at kLookPixels^2 after its timed steps, with the obstacle
// drawn over it; '-' elsewhere). And OUT/07-street.csv:
// the probe's whole record (t, transverse_velocity, measured: 1 after the start-up), for the
// book's plot of the street.
//
// And OUT/07-compressibility.csv, what compressibility buys (bench::sweepStiffness): k swept on
// the liquid over the terrain (realtime factor, density error, Mach), then the real-time frontier.
//
//   ./course bench 07            every row above at 256^2 (smoke) and 128^2 (liquid); 3 warm-up and
//                                20 timed steps a row; then the cylinder (minutes on llvmpipe)
//   ./course bench 07 --quick    the same rows on 64^2, 1 warm-up and 5 timed steps, no cylinder
//   bench07_obstacles --atlas     the cylinder's Strouhal number for ./course atlas (tools/atlas, full
//                                 atlas only): OUT/07-atlas.csv
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/bench.h"
#include "app/files.h"
#include "app/scene.h"
#include "gl/canvas.h"
#include "gl/field.h"
#include "gl/paths.h"
#include "obstacles.h"
#include "obstacles_cpu.h"
#include "one_pass_smoke.h"
#include "pic_flip.h"
#include "wake.h"

namespace bench = sf::app::bench;
using bench::fmt;
namespace fs = std::filesystem;

namespace {

const char* kCylinderScene = "chapters/07_obstacles/scenes/smoke_past_cylinder.toml";
constexpr double kStartupDiameters = 15;  // the street needs this much travel to form (of the scene's 44)
constexpr double kProbeDiameters = 3;     // the probe rides this far behind the cylinder
constexpr long kProbeEvery = 10;          // steps between its readings
constexpr long kMostSteps = 200000;       // a cylinder run that has not ended by then is reported as it is
const std::string kNone = "-";
constexpr int kLookPixels = 1024;  // the liquid's look is timed at this size (chapter 05's bench's)

// The per-pass columns; every pass of the fluid's own is fluid_ms.
const std::vector<std::string> kPassColumns = {"fluid_ms",           "mask_distance_ms",     "obstacle_field_ms",
                                               "obstacle_gradient_ms", "obstacle_boundary_ms", "push_out_ms"};
std::string passColumn(const std::string& pass) {
  for (const char* p : {"mask distance", "obstacle field", "obstacle gradient", "obstacle boundary", "push out"})
    if (pass == p) {
      std::string c = p;
      std::replace(c.begin(), c.end(), ' ', '_');
      return c + "_ms";
    }
  return "fluid_ms";
}

std::vector<std::string> columns() {
  std::vector<std::string> c = {"config",        "fluid",          "kind",    "gradient", "moving",      "grid",
                                "particles",     "steps",          "texture_bytes", "obstacle_bytes", "step_ms", "step_wall_ms",
                                "step_cpu_ms",   "steps_per_s"};
  c.insert(c.end(), kPassColumns.begin(), kPassColumns.end());
  c.insert(c.end(), {"band_cells", "normal_err_mean_deg", "normal_err_max_deg", "reynolds", "reynolds_eff", "mach", "shedding_hz",
                     "strouhal", "strouhal_spectral", "look_ms"});
  return c;
}

// ---- the rows' scenes -----------------------------------------------------------------------

// The mask row's disk, in domain units (the PNG the benchmark draws, and the exact normal).
struct Disk {
  double x = 0.5, y = 0.5, r = 0.12;
};

// The keys of one [[obstacle]] of `kind` centred at height y (smoke 0.5; liquid 0.25, in the water).
std::string obstacleToml(const std::string& kind, double y, bool moving, const fs::path& maskPng) {
  const std::string at = "kind = \"" + kind + "\"\nx = 0.5\ny = " + fmt("%g", y) + "\n";
  if (kind == "circle")
    return at + "radius = 0.1\n" + (moving ? "path = \"linear\"\ntravel = [0.2, 0]\nperiod = 4\n" : "");
  if (kind == "box") return at + "angle = 30\nhalf_width = 0.12\nhalf_height = 0.06\n";
  if (kind == "capsule") return at + "angle = 30\nlength = 0.2\nradius = 0.05\n";
  if (kind == "metaballs") return at + "balls = [[-0.08, 0, 0.06], [0.08, 0, 0.06], [0, 0.07, 0.05]]\nthreshold = 1\n";
  if (kind == "terrain") return "kind = \"terrain\"\nheights = [0.1, 0.2, 0.15, 0.3, 0.12, 0.2]\n";
  if (kind == "mask") return "kind = \"mask\"\nimage = \"" + maskPng.filename().string() + "\"\n";  // beside the scene
  throw std::logic_error("bench07: no scene for the kind '" + kind + "'");
}

// The disk as a PNG of `pixels` across: black (solid) inside, white outside.
void writeDiskPng(const fs::path& file, int pixels, const Disk& disk) {
  std::vector<std::uint8_t> rgba(size_t(pixels) * pixels * 4, 255);
  for (int j = 0; j < pixels; ++j)  // rows bottom-up, as writePng takes them: row j is at y = (j + 0.5) / pixels
    for (int i = 0; i < pixels; ++i) {
      const double x = (i + 0.5) / pixels, y = (j + 0.5) / pixels;
      if (std::hypot(x - disk.x, y - disk.y) < disk.r)
        for (int c = 0; c < 3; ++c) rgba[(size_t(j) * pixels + i) * 4 + c] = 0;
    }
  sf::app::writePng(file, pixels, pixels, rgba);
}

// A scratch folder for the scenes, removed when the benchmark ends.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("bench07-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

// The row's scene: the fluid at rest and the obstacle (none when `obstacle` is empty).
fs::path writeScene(const Scratch& scratch, const std::string& config, const std::string& fluid, int n, const std::string& obstacle) {
  std::string text;
  if (fluid == "smoke") {
    text = "effects = [\"obstacles\"]\n\n[params]\nresolution = " + std::to_string(n) + "\n";
  } else {
    text = "fluid = \"liquid\"\n\n[params]\nresolution = " + std::to_string(n) +
           "\nparticles_per_cell = 4\nradius = 3\n\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.2\nwidth = 1.0\nheight = 0.4\n";
  }
  if (!obstacle.empty()) text += "\n[[obstacle]]\n" + obstacle;
  const fs::path file = scratch.dir / (config + ".toml");
  std::ofstream(file) << text;
  return file;
}

// ---- a row ----------------------------------------------------------------------------------

// One row's solver: chapter 07 as its program builds it for the scene.
struct Solver {
  obstacles::Fluid fluid;
  sf::app::Chapter chapter;
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<sf::app::Simulation> sim;

  Solver(bench::Bench& b, obstacles::Fluid f, const fs::path& file, const std::vector<std::string>& sets)
      : fluid(f), chapter(obstacles::chapter(f)), scene(sf::app::Scene::load(file)) {
    chapter.declareAll(params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    sim = chapter.create(sf::app::Setup{params, b.shaders, scene, 1, b.context.info()});
  }
};

struct Row {
  std::string config, fluid, kind, gradient;
  bool moving = false;
  bench::StepTiming t;
  double particles = 0, textureBytes = 0, obstacleBytes = 0;
  int bandCells = 0;
  double errMean = 0, errMax = 0;
  double lookMs = -1;  // the liquid's look; < 0: not measured
};

// The live fields' bytes: all, and the obstacle effect's.
void fieldBytes(Row& row) {
  row.textureBytes = row.obstacleBytes = 0;
  for (const sf::gl::LiveField& f : sf::gl::liveFields()) {
    row.textureBytes += double(f.bytes);
    if (f.name == "obstacle" || f.name == "obstacle velocity" || f.name == "mask distance") row.obstacleBytes += double(f.bytes);
  }
}

const sf::cpu::NamedArray& dumped(const std::vector<sf::cpu::NamedArray>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return f;
  throw std::logic_error("bench07: the solver dumps no '" + name + "'");
}

// The angle between the field's gradient and the shape's own, over the band cells.
void normalAccuracy(Row& row, Solver& s, const Disk& disk) {
  const std::vector<sf::cpu::NamedArray> fields = s.sim->fields();
  const sf::cpu::NamedArray &gx = dumped(fields, "obstacle_grad_x"), &gy = dumped(fields, "obstacle_grad_y");
  const int n = s.sim->width();
  const double dx = 1.0 / n, t = s.fluid == obstacles::Fluid::Smoke ? dynamic_cast<one_pass_smoke::OnePassSmoke&>(*s.sim).time()
                                                                     : dynamic_cast<pic_flip::PicFlip&>(*s.sim).time();
  const std::vector<obstacles::Shape> shapes = obstacles::readObstacles(s.scene, n);
  const double toDegrees = 180 / std::acos(-1.0);
  double sum = 0, most = 0;
  int count = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const obstacles::Vec2 p = {float((i + 0.5) * dx), float((j + 0.5) * dx)};
      obstacles::Distance exact;
      if (row.kind == "mask") {
        exact = obstacles::circleDistance({float(p.x - disk.x), float(p.y - disk.y)}, float(disk.r));
      } else {
        exact = obstacles::sampleObstacles(shapes, p, t).d;
      }
      if (!(exact.phi >= 0 && exact.phi < dx)) continue;
      const double ax = gx.data[size_t(j) * n + i], ay = gy.data[size_t(j) * n + i];
      const double bx = exact.gradient.x, by = exact.gradient.y;
      const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
      if (la == 0 || lb == 0) continue;
      const double angle = std::acos(std::clamp((ax * bx + ay * by) / (la * lb), -1.0, 1.0)) * toDegrees;
      sum += angle;
      most = std::max(most, angle);
      ++count;
    }
  row.bandCells = count;
  row.errMean = count ? sum / count : 0;
  row.errMax = most;
}

void addRow(bench::Table& table, const Row& row, double grid) {
  std::vector<bench::Cell> cells = {row.config,
                                    row.fluid,
                                    row.kind,
                                    row.gradient,
                                    double(row.moving),
                                    grid,
                                    row.particles,
                                    double(row.t.steps),
                                    std::to_string(size_t(row.textureBytes)),  // whole: %g would round it
                                    std::to_string(size_t(row.obstacleBytes)),
                                    row.t.gpuMs,
                                    row.t.wallMs,
                                    row.t.cpuMs,
                                    1000 / row.t.wallMs};
  for (const std::string& c : kPassColumns) {
    const auto it = row.t.passMs.find(c);
    cells.push_back(it == row.t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
  }
  if (row.kind == "none") cells.insert(cells.end(), {kNone, kNone, kNone});
  else cells.insert(cells.end(), {double(row.bandCells), row.errMean, row.errMax});
  for (int k = 0; k < 6; ++k) cells.push_back(kNone);  // the cylinder's columns
  cells.push_back(row.lookMs < 0 ? bench::Cell(kNone) : bench::Cell(row.lookMs));
  table.add(cells);
}

struct Plan {
  std::string fluid, kind, gradient;
  bool moving = false;
  std::string config() const {
    return fluid + "-" + kind + (gradient == "analytic" ? "-analytic" : "") + (moving ? "-moving" : "");
  }
};

Row timeRow(bench::Bench& b, const Scratch& scratch, const Plan& plan, int n, const Disk& disk, bench::Table& table) {
  const bool smoke = plan.fluid == "smoke";
  const std::string obstacle = plan.kind == "none" ? "" : obstacleToml(plan.kind, smoke ? 0.5 : 0.25, plan.moving, scratch.dir / "mask.png");
  const fs::path file = writeScene(scratch, plan.config(), plan.fluid, n, obstacle);
  Solver s(b, smoke ? obstacles::Fluid::Smoke : obstacles::Fluid::Liquid, file, {"obstacle_gradient=" + plan.gradient});
  Row row{plan.config(), plan.fluid, plan.kind, plan.gradient, plan.moving};
  row.t = bench::timeSteps(*s.sim, b.options.warmup, b.options.repeats, passColumn);
  if (!smoke) row.particles = double(dynamic_cast<pic_flip::PicFlip&>(*s.sim).particles().size());
  if (!smoke && (plan.kind == "none" || plan.kind == "circle") && plan.gradient == "fd" && !plan.moving && s.params.choice("display") == "look")
    row.lookMs = bench::pictureMs(*s.sim, kLookPixels, kLookPixels, b.options.repeats);
  fieldBytes(row);
  if (plan.kind != "none") normalAccuracy(row, s, disk);
  addRow(table, row, s.sim->width());
  return row;
}

// ---- the cylinder ---------------------------------------------------------------------------

struct Cylinder {
  bench::StepTiming t;
  double diameter = 0, speed = 0, nu = 0, dx = 0, dt = 0, c = 0, duration = 0, tStart = 0;
  wake::Reynolds re;
  double f = 0, fSpectral = 0;
  int crossings = 0;
  wake::Signal probe;  // the whole record, start-up included
  double textureBytes = 0, obstacleBytes = 0;
  int grid = 0;
};

// `sets` on top of the scene's; with `atlas`, the run is timed whole instead (bench::runTimed:
// its wall seconds, the probe's reads outside them) and `t` stays empty.
Cylinder cylinderRun(bench::Bench& b, const std::vector<std::string>& sets = {}, bench::AtlasRun* atlas = nullptr) {
  Solver s(b, obstacles::Fluid::Smoke, sf::sourceRoot() / kCylinderScene, sets);
  auto& smoke = dynamic_cast<one_pass_smoke::OnePassSmoke&>(*s.sim);
  const int n = smoke.width();
  const std::vector<obstacles::Shape> shapes = obstacles::readObstacles(s.scene, n);
  if (shapes.size() != 1 || shapes[0].kind != obstacles::Kind::Circle || shapes[0].path == obstacles::Path::None)
    throw std::logic_error(std::string("bench07: ") + kCylinderScene + " is not one moving circle");
  const obstacles::Shape& cyl = shapes[0];
  Cylinder r;
  r.grid = n;
  r.diameter = 2 * cyl.radius;
  const obstacles::Vec2 v0 = obstacles::velocityAt(cyl, 0.25 * cyl.period);
  r.speed = std::hypot(v0.x, v0.y);  // constant along either path
  r.nu = s.params.number("nu");
  r.dx = smoke.dx();
  r.dt = smoke.dt();
  r.c = smoke.soundSpeed();
  r.re = wake::reynolds(r.speed, r.diameter, r.nu, r.dx, r.dt, s.params.choice("state_fetch") == "cubic");
  r.duration = cyl.path == obstacles::Path::Linear ? cyl.period / 2 : cyl.period;
  r.tStart = kStartupDiameters * r.diameter / r.speed;
  // The probe sits where the cylinder was kProbeDiameters ago, on its path: behind it whether the
  // path is straight or round. Read before every kProbeEvery-th step (the state the last step
  // left): a period of the street is thousands of steps, and a read-back costs.
  const double lag = kProbeDiameters * r.diameter / r.speed;
  wake::Signal& probe = r.probe;
  long asked = 0;
  auto sample = [&] {
    const double t = smoke.time();
    if (t > lag && asked++ % kProbeEvery == 0) {
      const obstacles::Vec2 p = obstacles::positionAt(cyl, t - lag), v = obstacles::velocityAt(cyl, t - lag);
      probe.add(t, wake::transverseVelocity(smoke.flow(), p, v));
    }
    return t >= r.duration;
  };
  if (atlas) *atlas = bench::runTimed(smoke, r.duration, [&] { sample(); });
  else r.t = bench::timeSteps(smoke, 0, int(kMostSteps), passColumn, sample);
  const wake::Signal after = wake::afterStart(probe, r.tStart);
  r.crossings = int(wake::zeroCrossings(after).size());
  r.f = wake::crossingFrequency(after);
  const double fNear = 0.2 * r.speed / r.diameter;  // St 0.2: search a factor 4 either side
  r.fSpectral = wake::spectralPeak(after, fNear / 4, 4 * fNear);
  Row bytes;
  fieldBytes(bytes);
  r.textureBytes = bytes.textureBytes;
  r.obstacleBytes = bytes.obstacleBytes;
  return r;
}

void addCylinderRow(bench::Table& table, const Cylinder& r) {
  std::vector<bench::Cell> cells = {std::string("cylinder-street"), std::string("smoke"), std::string("circle"), std::string("fd"),
                                    1.0, double(r.grid), 0.0, double(r.t.steps), std::to_string(size_t(r.textureBytes)),
                                    std::to_string(size_t(r.obstacleBytes)), r.t.gpuMs, r.t.wallMs, r.t.cpuMs, 1000 / r.t.wallMs};
  for (const std::string& c : kPassColumns) {
    const auto it = r.t.passMs.find(c);
    cells.push_back(it == r.t.passMs.end() ? bench::Cell(kNone) : bench::Cell(it->second));
  }
  cells.insert(cells.end(), {kNone, kNone, kNone, r.re.physical, r.re.effective, r.speed / r.c, r.f,
                             wake::strouhal(r.f, r.diameter, r.speed), wake::strouhal(r.fSpectral, r.diameter, r.speed), kNone});
  table.add(cells);
}

// ---- the table ------------------------------------------------------------------------------

double passMs(const Row& row, const std::string& column) {
  const auto it = row.t.passMs.find(column);
  return it == row.t.passMs.end() ? 0 : it->second;
}
double obstacleMs(const Row& row) {
  double sum = 0;
  for (const std::string& c : kPassColumns)
    if (c != "fluid_ms") sum += passMs(row, c);
  return sum;
}

// ---- what compressibility buys: k swept on the liquid over the terrain ----

const char* kTerrainScene = "chapters/07_obstacles/scenes/liquid_over_terrain.toml";

double statOf(sf::app::Simulation& sim, const std::string& name) {
  for (const auto& [key, value] : sim.diagnose().extra)
    if (key == name) return value;
  throw std::logic_error("bench07: the liquid's stats have no column " + name);
}

// k on scenes/liquid_over_terrain.toml (the dam on its plateau): full, from a tenth to ten times
// the default on 128^2 (its own grid), each run for 0.4 s; quick (the book's), from a tenth to
// three times the default on 48^2 (liquid_over_terrain_small.toml's), each run for 0.3 s, so that
// the sweep takes seconds on llvmpipe. By then the column has broken and runs down the slope.
// The scene has no reference solution: the liquid's own density error is its accuracy, beside
// inside_share, the share of the particles inside the terrain at the end (the stats'
// particles_inside: what the terrain's density, pushing with the same k, and the push out after
// it let in).
void compressibilitySweep(bench::Bench& b) {
  const fs::path scene = sf::sourceRoot() / kTerrainScene;
  Solver defaults(b, obstacles::Fluid::Liquid, scene, {});
  const double k0 = defaults.params.number("k");
  bench::Sweep sweep;
  sweep.id = "07";
  sweep.scene = "the liquid over the terrain";
  sweep.knob = "k";
  sweep.defaultValue = k0;
  sweep.values = bench::aroundDefault(k0, 10, b.options.quick ? 3 : 10);
  sweep.size = b.options.quick ? 48 : 128;
  sweep.frontierSizes = bench::doublingSizes(b.options.quick ? 256 : 512);
  sweep.make = [&b, scene](double k, int n) {
    auto solver = std::make_shared<Solver>(b, obstacles::Fluid::Liquid, scene,
                                           std::vector<std::string>{"k=" + fmt("%.17g", k), "resolution=" + std::to_string(n)});
    return std::shared_ptr<sf::app::Simulation>(solver, solver->sim.get());
  };
  sweep.until = [quick = b.options.quick](double) { return quick ? 0.3 : 0.4; };
  sweep.soundSpeed = [](sf::app::Simulation& sim, double) { return statOf(sim, "sound_speed"); };
  sweep.accuracyColumns = {"inside_share"};
  sweep.accuracy = [](sf::app::Simulation& sim, const sf::cpu::Diagnostics&, double) {
    return std::vector<double>{statOf(sim, "particles_inside") / statOf(sim, "particles_in_domain")};
  };
  bench::sweepStiffness(b, sweep);
}

bench::Table measureAll(bench::Bench& b) {
  bench::Table table(columns());
  const bool quick = b.options.quick;
  const Scratch scratch;
  const Disk disk;
  writeDiskPng(scratch.dir / "mask.png", 256, disk);

  const std::vector<std::string> kinds = {"none", "circle", "box", "capsule", "metaballs", "terrain", "mask"};
  std::vector<Row> rows;
  for (const std::string fluid : {"smoke", "liquid"}) {
    const int n = quick ? 64 : fluid == "smoke" ? 256 : 128;
    for (const std::string& kind : kinds) rows.push_back(timeRow(b, scratch, {fluid, kind, "fd"}, n, disk, table));
    for (const std::string& kind : kinds)
      if (kind != "none" && kind != "mask") rows.push_back(timeRow(b, scratch, {fluid, kind, "analytic"}, n, disk, table));
    rows.push_back(timeRow(b, scratch, {fluid, "circle", "fd", true}, n, disk, table));
  }

  // What each kind adds to its fluid's step, the normals, the moving circle.
  auto find = [&](const std::string& config) -> const Row& {
    for (const Row& r : rows)
      if (r.config == config) return r;
    throw std::logic_error("bench07: no row " + config);
  };
  for (const std::string fluid : {"smoke", "liquid"}) {
    const Row& none = find(fluid + "-none");
    std::string each;
    for (const std::string& kind : kinds)
      if (kind != "none") {
        const Row& r = find(fluid + "-" + kind);
        each += (each.empty() ? "" : ", ") + kind + " " + fmt("%.3g", obstacleMs(r)) + " (wall " + fmt("%+.3g", r.t.wallMs - none.t.wallMs) + ")";
      }
    table.note(fluid + " obstacle passes by kind (GPU ms a step; wall ms against " + fluid + "-none's " + fmt("%.3g", none.t.wallMs) + "): " + each);
    table.note(bench::passReadsNote(fluid + "-circle", find(fluid + "-circle").t));
    std::string normals;
    for (const std::string& kind : kinds)
      if (kind != "none" && kind != "mask") {
        const Row &fd = find(fluid + "-" + kind), &an = find(fluid + "-" + kind + "-analytic");
        normals += (normals.empty() ? "" : ", ") + kind + " " + fmt("%.2g", fd.errMean) + " / " + fmt("%.2g", fd.errMax) + " against " +
                   fmt("%.2g", an.errMean) + " / " + fmt("%.2g", an.errMax) + " (gradient " + fmt("%.3g", passMs(fd, "obstacle_gradient_ms")) + " ms)";
      }
    const Row& mask = find(fluid + "-mask");
    normals += ", mask (fd always) " + fmt("%.2g", mask.errMean) + " / " + fmt("%.2g", mask.errMax);
    table.note(fluid + " normal error in the band, fd against analytic (mean / max degrees): " + normals);
    const Row &still = find(fluid + "-circle"), &moving = find(fluid + "-circle-moving");
    if (fluid == "liquid" && find("liquid-circle").lookMs >= 0)
      table.note("liquid look at " + std::to_string(kLookPixels) + "^2 (GPU ms a picture against the step's): liquid-none " +
                 fmt("%.3g", find("liquid-none").lookMs) + " / " + fmt("%.3g", find("liquid-none").t.gpuMs) + ", liquid-circle " +
                 fmt("%.3g", find("liquid-circle").lookMs) + " / " + fmt("%.3g", find("liquid-circle").t.gpuMs));
    table.note(fluid + " circle moving against still: obstacle passes " + fmt("%.3g", obstacleMs(moving)) + " / " + fmt("%.3g", obstacleMs(still)) +
               " ms, step " + fmt("%.3g", moving.t.wallMs) + " / " + fmt("%.3g", still.t.wallMs) + " ms wall");
  }

  compressibilitySweep(b);  // OUT/07-compressibility.csv

  if (quick) {
    table.note("cylinder: not run with --quick (minutes on llvmpipe)");
    return table;
  }
  const Cylinder c = cylinderRun(b);
  addCylinderRow(table, c);
  if (!b.options.out.empty()) {  // the probe's record, for the book's plot of the street
    std::string csv = "# bench 07: the cylinder's probe, " + fmt("%g", kProbeDiameters) +
                      " diameters behind it: time (s), velocity across its path (domain/s), 1 where St is read (after the "
                      "start-up, t >= " + fmt("%.4g", c.tStart) + " s)\nt,transverse_velocity,measured\n";
    for (size_t k = 0; k < c.probe.t.size(); ++k)
      csv += fmt("%.6g", c.probe.t[k]) + "," + fmt("%.6g", c.probe.value[k]) + (c.probe.t[k] >= c.tStart ? ",1\n" : ",0\n");
    sf::app::writeFileAtomically(b.options.out / "07-street.csv", csv);
  }
  const double st = wake::strouhal(c.f, c.diameter, c.speed);
  std::string against = c.re.effective > 49 && c.re.effective < 178 ? "Williamson 1988 at Re_eff: " + fmt("%.3f", wake::williamson1988(c.re.effective))
                                                                    : "Re_eff outside Williamson's laminar range 49-178";
  table.note("cylinder D " + fmt("%.3g", c.diameter / c.dx) + " cells, U " + fmt("%.3g", c.speed) + " domain/s (Mach " + fmt("%.2f", c.speed / c.c) +
             "), Re " + fmt("%.0f", c.re.physical) + " (" + fmt("%.0f", c.re.effective) + " with the fetch's viscosity): " +
             (c.f > 0 ? "St " + fmt("%.3f", st) + " from " + std::to_string(c.crossings) + " crossings after t = " + fmt("%.3g", c.tStart) +
                            " s (spectrum's peak " + fmt("%.3f", wake::strouhal(c.fSpectral, c.diameter, c.speed)) + "); " + against
                      : "no shedding read (fewer than 3 crossings after the start-up)"));
  return table;
}

// ---- the atlas (--atlas): the cylinder's Strouhal number at two resolutions ----

// The cylinder's run (cylinderRun: the scene's cubic fetch, nu and safety) on 128^2 and on the
// scene's 256^2, each timed whole; the error: |St - St_W| / St_W against Williamson's St(Re) at
// the run's effective Reynolds number. A run that read no shedding, or whose Re_eff is outside
// Williamson's laminar range, has no error to plot: it is left out, and a note says why. No
// quick variant: one turn is some 22,000 steps at either size (dt is set by nu / c^2).
bench::Table atlasRows(bench::Bench& b) {
  bench::Table table = bench::atlasTable();
  for (int n : {128, 256}) {
    bench::AtlasRun run;
    const Cylinder c = cylinderRun(b, {"resolution=" + std::to_string(n)}, &run);
    const double st = wake::strouhal(c.f, c.diameter, c.speed);
    if (c.f <= 0 || !(c.re.effective > 49 && c.re.effective < 178)) {
      table.note("cylinder on " + std::to_string(n) + "^2 left out: " +
                 (c.f <= 0 ? std::string("no shedding read") : "Re_eff " + fmt("%.0f", c.re.effective) + " outside Williamson's 49-178"));
      continue;
    }
    const double expected = wake::williamson1988(c.re.effective);
    bench::addAtlasRow(table, "cylinder", "one-pass-cubic", "resolution", n, run, std::abs(st - expected) / expected,
                       "|St - St_Williamson(Re_eff)| / St_Williamson");
  }
  return table;
}

}  // namespace

int main(int argc, char** argv) {
  return bench::run(argc, argv, {"07", "chapter 07, obstacles: their cost by kind and gradient in smoke and liquid, the fd normal's "
                                       "accuracy, moving against still, and the cylinder's Strouhal number"},
                    measureAll, atlasRows);
}
