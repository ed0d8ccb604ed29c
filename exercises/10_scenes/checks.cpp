// Chapter 10's check, exercise 10.1: windPush() (wind_push.glsl), the drag of the wind effect
// (chapters/10_scenes/wind.h) on chapter 03's one-pass smoke. The check builds the smoke as the
// program does, with the wind its only effect, and judges:
//   - the effect as built: its one field, "wind" (RG on the velocity grid, named after the effect
//     by app::effectThatMade) and its two passes, "wind: gust" then "wind: drag", before the one pass;
//   - its measured consequence, step by step: in the middle of the box, where the walls' sound has
//     not arrived and the shear wind's velocity has neither divergence nor curvature (so the one
//     pass leaves it alone), the gas's u after a step against the CPU's exact relaxation, from
//     rest with a gentle drag and a firm one, from a flow already under way, in a gust, and with
//     a drag so stiff that drag dt >> 1.
// A wrong answer is named when it matches: the velocity unchanged, the wind imposed at once, the
// explicit Euler step u + dt drag (w - u) (which overshoots once drag dt > 1), dt left out.
#include <cmath>
#include <string>
#include <vector>

#include "app/effects.h"
#include "check.h"
#include "gl/field.h"
#include "one_pass_smoke.h"
#include "wind.h"

namespace sf::exercises {
namespace {

using cpu::Grid;

constexpr int kCells = 32;
// The middle of the box the cases judge: away from the walls (their sound has not reached it in
// the steps taken) and from the top and bottom, where the shear's profile meets the walls.
constexpr int kI0 = 10, kI1 = 22, kJ0 = 8, kJ1 = 24;

struct Case {
  const char* what;
  double drag, gust, period;
  int stepsBefore;  // steps taken before the one judged
};

// The middle of a [y, x] field.
Grid middle(const Grid& g) { return g.block(kJ0, kI0, kJ1 - kJ0, kI1 - kI0); }

Grid uOf(one_pass_smoke::OnePassSmoke& sim) {
  for (const auto& f : sim.fields())
    if (f.name == "u") return Eigen::Map<const Grid>(f.data.data(), Eigen::Index(f.shape[0]), Eigen::Index(f.shape[1]));
  throw std::logic_error("check wind: the smoke dumps no u");
}

// The wind the gust pass makes at the middle's cells at time t (wind_gust.frag's formula).
Grid windAt(double speed, const Case& c, double t) {
  Grid w(kJ1 - kJ0, kI1 - kI0);
  const double gusting = 1 + c.gust * std::sin(2 * M_PI * t / c.period);
  for (int j = kJ0; j < kJ1; ++j) w.row(j - kJ0).setConstant(float(speed * (0.5 + (j + 0.5) / kCells) * gusting));
  return w;
}

// Chapter 03's smoke with the wind as its only effect, on the check's small grid.
app::Registry windOnlyParams() {
  const app::Chapter chapter = scenes::windChapter();
  app::Registry params;
  chapter.declareAll(params);
  for (const auto& e : chapter.effects) params.setNumber(e.name, e.name == "wind" ? 1 : 0);
  params.setNumber("resolution", kCells);
  params.setNumber("smoke_resolution", kCells);
  return params;
}

CheckResult runCase(const gl::ShaderLibrary& shaders, const Case& c) {
  app::Registry params = windOnlyParams();
  params.setNumber("nu", 5e-3);
  const double speed = 0.2;
  params.setNumber("wind_speed", speed);
  params.setNumber("wind_drag", c.drag);
  params.setNumber("wind_gust", c.gust);
  params.setNumber("wind_period", c.period);
  const app::Scene scene;
  gl::ContextInfo info;
  info.major = 4, info.minor = 1;
  one_pass_smoke::OnePassSmoke sim(app::Setup{params, shaders, scene, 1, info}, scenes::withWind());
  for (int k = 0; k < c.stepsBefore; ++k) sim.step();
  const Grid before = middle(uOf(sim));
  const Grid w = windAt(speed, c, sim.time());
  sim.step();
  const float dt = float(sim.dt());
  const Grid got = middle(uOf(sim));
  const auto relax = [&](float rate, float step) {
    return [=](const Grid& u) { return Grid(w + (u - w) * std::exp(-rate * step)); };
  };
  const Grid expected = relax(float(c.drag), dt)(before);
  const std::vector<Mistake> mistakes = {
      {"the wind imposed at once (u = w): the drag takes time, faster the larger drag dt", [&](const Grid&) { return w; }},
      {"one explicit Euler step, u + dt drag (w - u): it overshoots the wind once drag dt > 1 and flips\n"
       "      sign past 2; the drag over a step has an exact solution for a wind held over it",
       [&](const Grid& u) { return Grid(u + dt * float(c.drag) * (w - u)); }},
      {"dt missing: exp(-drag) is the drag over one second, not over the step", relax(float(c.drag), 1.0f)},
  };
  return judge(format("%s (drag dt = %.3g)", c.what, c.drag * dt), finite(got), expected, scaledTolerance(expected, 2e-4f),
               unlessUnchanged(mistakes, got, before, 2e-4f), &before);
}

// The effect as built: its field and its passes (whatever the learner's windPush does).
CheckResult builtEffect(const gl::ShaderLibrary& shaders) {
  app::Registry params = windOnlyParams();
  const app::Scene scene;
  gl::ContextInfo info;
  info.major = 4, info.minor = 1;
  const std::uint64_t before = gl::fieldsMadeSoFar();
  one_pass_smoke::OnePassSmoke sim(app::Setup{params, shaders, scene, 1, info}, scenes::withWind());
  std::vector<std::string> fields, passes;
  for (const gl::LiveField& f : gl::liveFields())
    if (f.serial > before && app::effectThatMade(f.serial) == "wind")
      fields.push_back(format("%s %dx%d %s", f.name.c_str(), f.width, f.height, f.format));
  for (const gl::Pass& p : sim.passes().passes())
    if (p.by == "wind" || p.name == "one pass") passes.push_back(p.name);
  const std::string field = format("wind %dx%d RG32F", kCells, kCells);
  CheckResult r;
  r.passed = fields == std::vector<std::string>{field} && passes == std::vector<std::string>{"wind: gust", "wind: drag", "one pass"};
  std::string gotFields, gotPasses;
  for (const auto& f : fields) gotFields += (gotFields.empty() ? "" : ", ") + f;
  for (const auto& p : passes) gotPasses += (gotPasses.empty() ? "" : ", ") + p;
  r.report = format("%s the wind effect as built: its fields %s (expected %s), the passes %s (expected wind: gust, wind: drag, one pass)",
                    r.passed ? "ok  " : "FAIL", gotFields.c_str(), field.c_str(), gotPasses.c_str());
  return r;
}

CheckResult checkWind(const gl::ShaderLibrary& shaders) {
  CheckResult all;
  all.passed = true;
  append(all, builtEffect(shaders));
  // A gentle drag (exp(-drag) far from 0: a step of one second is not the wind at once), then stiffer ones.
  for (const Case& c : {Case{"from rest, a gentle drag", 1.5, 0, 1, 0}, Case{"from rest, a steady wind", 25, 0, 1, 0},
                        Case{"a flow under way, a steady wind", 25, 0, 1, 4}, Case{"in a gust", 10, 0.8, 0.05, 3},
                        Case{"a stiff drag", 400, 0.3, 0.7, 2}})
    append(all, runCase(shaders, c));
  return all;
}

const bool registered = registerCheck("wind-drag", checkWind);

}  // namespace
}  // namespace sf::exercises
