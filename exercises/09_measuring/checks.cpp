// Chapter 09's checks, each running the learner's shader inside chapter 09's own WCSPH (built
// from the learner's shader library) and judging what it computes against the CPU twin of
// chapters/09_measuring/wcsph_cpu.h:
//   09.1  scan.comp: the counting sort's starts on scattered particles, particles crowded into
//         one cell, and a set that fills only the grid's last cells, against countingSort
//   09.2  pressureTerm() (pressure_term.glsl): the forces pass's accelerations on a compressed,
//         uneven block with no walls and no gravity against the twin's, and its total force
//         (zero for a symmetric pair term)
// When a result is wrong, the report also says which common mistake it matches, if any.
#include <cmath>
#include <memory>
#include <random>

#include "check.h"
#include "gl/context.h"
#include "measuring.h"
#include "wcsph.h"

namespace sf::exercises {
namespace {

using measuring::CellLists;
using measuring::Points;

// Chapter 09's solver on the small dam break's lattice, from `shaders`, with `sets` applied.
struct Solver {
  app::Registry params;
  app::Scene scene;
  std::unique_ptr<measuring::Wcsph> sim;
  Solver(const gl::ShaderLibrary& shaders, const std::vector<std::string>& sets) {
    measuring::chapter().declareAll(params);
    params.assign("resolution=64");
    for (const std::string& s : sets) params.assign(s);
    sim = std::make_unique<measuring::Wcsph>(app::Setup{params, shaders, scene, 1, gl::Context::current()->info()});
  }
  void run(const std::string& pass) {
    for (const gl::Pass& p : sim->passes().passes())
      if (p.name == pass) p.run();
  }
};

// ---- 09.1 the scan ----------------------------------------------------------------------------

// One case: the learner's starts against the twin's, and for a failure the mistake they match.
CheckResult judgeStarts(const std::string& what, Solver& s, const Points& x) {
  s.sim->setParticles(x, Points::Zero(x.rows(), 2));
  s.sim->sortOnly();
  const std::vector<int> got = s.sim->readCellLists().start;
  const CellLists want = measuring::countingSort(x, s.sim->cellGrid());
  const std::vector<int>& w = want.start;
  const size_t cells = w.size() - 1;
  if (got == w) return {true, "ok   " + what + ": every cell's list starts where the twin's does"};
  size_t first = 0;
  while (first < w.size() && got[first] == w[first]) ++first;
  std::string line = format("FAIL %s: start[%zu] is %d, expected %d (the counts before that cell)", what.c_str(), first, got[first], w[first]);
  auto all = [&](auto ok) {
    for (size_t c = 0; c < cells; ++c)
      if (!ok(c)) return false;
    return true;
  };
  if (all([&](size_t c) { return got[c] == 0; }))
    line += "\n      it looks like every cell starts at 0: nothing is summed yet";
  else if (all([&](size_t c) { return got[c] == w[c + 1]; }))
    line += "\n      it looks like an inclusive sum: start[c] counts cell c's own particles too, so each list begins where the next should";
  else if (all([&](size_t c) { return got[c] == w[c] - w[(c / ((cells + 255) / 256)) * ((cells + 255) / 256)]; }))
    line += "\n      it looks like each thread's run starts at 0: the runs before it (their scanned totals) are not added";
  else if (got[cells] != w[cells] && std::equal(got.begin(), got.begin() + long(cells), w.begin()))
    line += format("\n      it looks like start[cells], the end of the last list (%d, every particle), is not written", w[cells]);
  return {false, line};
}

CheckResult checkScan(const gl::ShaderLibrary& shaders) {
  Solver s(shaders, {});
  CheckResult all{true, ""};
  std::mt19937 rng(909);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Points scattered(5000, 2);
  for (Eigen::Index p = 0; p < scattered.rows(); ++p) scattered(p, 0) = u(rng), scattered(p, 1) = u(rng) * u(rng);  // more below
  append(all, judgeStarts("5000 particles over the box, denser low down", s, scattered));
  Points crowded(700, 2);
  for (Eigen::Index p = 0; p < crowded.rows(); ++p) crowded(p, 0) = 0.4f + 1e-4f * float(p % 9), crowded(p, 1) = 0.6f;
  append(all, judgeStarts("700 particles in one cell", s, crowded));
  Points top(900, 2);
  for (Eigen::Index p = 0; p < top.rows(); ++p) top(p, 0) = u(rng), top(p, 1) = 0.97f + 0.03f * u(rng);
  append(all, judgeStarts("900 particles in the top row of cells only", s, top));
  return all;
}

// ---- 09.2 the pressure term -------------------------------------------------------------------

float ownOnly(float pI, float rhoI, float, float) { return 2 * pI / (rhoI * rhoI); }
float notSquared(float pI, float rhoI, float pJ, float rhoJ) { return pI / rhoI + pJ / rhoJ; }
float neighbourOnly(float, float, float pJ, float rhoJ) { return 2 * pJ / (rhoJ * rhoJ); }
float averaged(float pI, float rhoI, float pJ, float rhoJ) { return 0.5f * (pI + pJ) / (rhoI * rhoJ); }
float pulling(float pI, float rhoI, float pJ, float rhoJ) { return -(pI / (rhoI * rhoI) + pJ / (rhoJ * rhoJ)); }

CheckResult checkPressureTerm(const gl::ShaderLibrary& shaders) {
  // A block of uneven spacing, squeezed towards its middle: densities and pressures differ
  // from particle to particle, so that a term that is not the pair's alike shows. At rest (no
  // viscosity), with no walls and no gravity: only the pressure term acts.
  Solver s(shaders, {"walls=false", "gravity=0"});
  const measuring::Constants& k = s.sim->constants();
  Points x = measuring::latticeIn(0.35f, 0.35f, 0.65f, 0.6f, 0.8f * k.spacing);
  std::mt19937 rng(92);
  std::uniform_real_distribution<float> jitter(-0.15f, 0.15f);
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const float dx = x(p, 0) - 0.5f, dy = x(p, 1) - 0.475f;
    x(p, 0) = 0.5f + dx * (0.8f + 0.4f * std::abs(dx) / 0.15f) + jitter(rng) * k.spacing;
    x(p, 1) = 0.475f + dy * (0.9f + 0.2f * std::abs(dx) / 0.15f) + jitter(rng) * k.spacing;
  }
  const Points v = Points::Zero(x.rows(), 2);
  s.sim->setParticles(x, v);
  for (const char* pass : {"count", "scan", "scatter", "density", "forces"}) s.run(pass);
  const Points got = s.sim->readAccelerations();

  const measuring::CellGrid g = s.sim->cellGrid();
  const CellLists l = measuring::countingSort(x, g);
  const Eigen::VectorXf rho = measuring::density(x, l, g, k);
  auto with = [&](measuring::PressureTerm term) { return measuring::accelerations(x, v, rho, l, g, k, term); };
  const Points want = with(measuring::pressureTerm);
  const double scale = want.abs().maxCoeff(), tolerance = 1e-3 * scale;
  // The total force: a symmetric term cancels pair by pair.
  const double fx = got.col(0).cast<double>().sum(), fy = got.col(1).cast<double>().sum();
  const double total = std::sqrt(fx * fx + fy * fy) / double(x.rows());

  CheckResult all{true, ""};
  const double worst = (got - want).abs().maxCoeff();
  if (worst <= tolerance) {
    append(all, {true, format("ok   the accelerations of %d squeezed particles match the twin's (largest %.3g m/s^2)", int(x.rows()), scale)});
  } else {
    std::string line = format("FAIL the accelerations of %d squeezed particles: off by up to %.3g m/s^2, expected the twin's "
                              "within %.3g (its largest is %.3g)", int(x.rows()), worst, tolerance, scale);
    const std::vector<std::pair<std::string, measuring::PressureTerm>> mistakes = {
        {"nothing pushes: the pair's term is 0, and the liquid would fall through itself", [](float, float, float, float) { return 0.0f; }},
        {"each particle uses only its own pressure, 2 P_i / rho_i^2: the pair's pushes differ, so the pair's momentum changes",
         ownOnly},
        {"each particle uses only its neighbour's pressure, 2 P_j / rho_j^2: not symmetric either", neighbourOnly},
        {"the densities are not squared (P / rho instead of P / rho^2): the wrong units, a push rho times too strong", notSquared},
        {"(P_i + P_j) / (2 rho_i rho_j): symmetric, but not the form the twin (and Monaghan) use", averaged},
        {"the sign is turned: the pressure pulls the particles together", pulling}};
    for (const auto& [words, term] : mistakes)
      if ((got - with(term)).abs().maxCoeff() <= tolerance) {
        line += "\n      it looks like " + words;
        break;
      }
    append(all, {false, line});
  }
  // Newton's third law, whatever the values: the mean force is a rounding of the largest.
  const bool balanced = total <= 1e-4 * scale;
  append(all, {balanced, format("%s the forces sum to %.3g m/s^2 a particle, expected 0 to rounding (%s)", balanced ? "ok  " : "FAIL", total,
                                balanced ? "the pairs' pushes cancel: momentum is kept"
                                         : "the pairs' pushes do not cancel, so the liquid pushes itself along")});
  return all;
}

const bool registered = registerCheck("counting-sort-scan", checkScan) && registerCheck("symmetric-pressure", checkPressureTerm);

}  // namespace
}  // namespace sf::exercises
