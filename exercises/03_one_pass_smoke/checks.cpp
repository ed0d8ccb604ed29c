// Chapter 03's checks, each run through the chapter's own passes, with two judges: the CPU twins
// (chapters/03_one_pass_smoke/one_pass_cpu.h, smoke_effects_cpu.h) on rough fields, where every
// term shows, and closed forms that owe nothing to the chapter's code.
//   03.1  densityStep() and pressureForce() (one_pass_update.glsl) through one_pass.frag
//   03.2  confinementForce() (confinement_force.glsl) through confinement.frag
//   03.3  stepsToDouble() (centred_growth.glsl) through check/centred_growth_check.frag, for
//         Courant numbers 0.1 to 2 against 2 ln 2 / ln(1 + C^2), and the doubling measured with
//         the chapter's continuity line (one_pass_smoke::densityStep) on a periodic row of cells
// When a result is wrong, the report also says which common mistake it matches, if any.
#include <algorithm>
#include <cmath>
#include <functional>

#include "check.h"
#include "one_pass_cpu.h"
#include "smoke_effects_cpu.h"

namespace sf::exercises {
namespace {

using density_pressure::EquationOfState;
using one_pass_smoke::GasState;
using one_pass_smoke::Grid;
using one_pass_smoke::OnePassConstants;
using one_pass_smoke::Velocity;

// Both sides do the same fp32 operations in the same order; the GPU may fuse a multiply-add or
// divide through a reciprocal: a few ulps of the largest value involved (~1e-7 relative), and a
// learner's other correct writing (the two terms subtracted one by one) about as much. So 1e-5 of
// the field's scale; every mistake below is off by 1e-3 of the scale or more in most cells.
constexpr float kRelativeTolerance = 1e-5f;

// A case's comparison, with the mistakes named when it fails (and the result is not its input,
// which compareGrids names already). A closed form's report says that the expected values are
// the closed form's, not the CPU twin's.
CheckResult judgeStep(const std::string& what, const Grid& got, const Grid& expected, const Grid& before,
                      const std::vector<Mistake>& mistakes, bool closedForm = false) {
  const float tolerance = scaledTolerance(expected, kRelativeTolerance);
  CheckResult r = judge(what, got, expected, tolerance, unlessUnchanged(mistakes, got, before, tolerance), &before);
  const std::string twin = "(the CPU reference)";
  if (const auto at = r.report.find(twin); closedForm && at != std::string::npos) r.report.replace(at, twin.size(), "(the closed form)");
  return r;
}

// ---- 03.1: the continuity and pressure lines ------------------------------------------------

// One step of the one pass on the GPU: the state (u, v, rho, 0) in, the same out.
GasState gpuStep(const gl::Program& pass, const GasState& in, const OnePassConstants& c) {
  const int nx = int(in.density.cols()), ny = int(in.density.rows());
  const Grid zero = Grid::Zero(ny, nx);
  const Components out = Draw(pass)
                             .input("u_state", {&in.velocity.u, &in.velocity.v, &in.density, &zero})
                             .set("u_dt", c.dt)
                             .set("u_dx", c.dx)
                             .set("u_alpha", c.nu * c.dt / (c.dx * c.dx))
                             .set("u_k", c.eos.k)
                             .set("u_rho0", c.eos.rho0)
                             .set("u_gamma", c.eos.gamma)
                             .set("u_pressureClamp", int(c.eos.clamp))
                             .set("u_densityClamp", int(c.densityClamp))
                             .set("u_centredTransport", int(c.centredTransport))
                             .read(nx, ny, 4);
  return {out[2], {out[0], out[1]}};
}

// The centred differences one_pass.frag hands densityStep with density_transport = centred, per
// cell (chapter 02's mirror rule).
struct Differences {
  Grid gradX, gradY, divU;
};
Differences differencesOf(const GasState& s, float dx) {
  using density_pressure::scalarAt;
  using density_pressure::velocityAt;
  const int ny = int(s.density.rows()), nx = int(s.density.cols());
  Differences d{Grid(ny, nx), Grid(ny, nx), Grid(ny, nx)};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      d.gradX(j, i) = (scalarAt(s.density, i + 1, j) - scalarAt(s.density, i - 1, j)) / (2.0f * dx);
      d.gradY(j, i) = (scalarAt(s.density, i, j + 1) - scalarAt(s.density, i, j - 1)) / (2.0f * dx);
      d.divU(j, i) = (velocityAt(s.velocity, i + 1, j).x - velocityAt(s.velocity, i - 1, j).x + velocityAt(s.velocity, i, j + 1).y -
                      velocityAt(s.velocity, i, j - 1).y) / (2.0f * dx);
    }
  return d;
}

// The continuity line done wrong: the twin's densityStep with its inputs changed so that it makes
// the mistake (a sign, a missing term, dt left out), clamped as the pass clamps.
std::vector<Mistake> continuityMistakes(const GasState& s, const OnePassConstants& c) {
  const Differences d = differencesOf(s, c.dx);
  // uScale multiplies u (the transport term), divScale the divergence (the compression term).
  auto with = [=](float uScale, float divScale, float dt, bool timesRho) {
    return [=](const Grid&) {
      Grid out(s.density.rows(), s.density.cols());
      for (Eigen::Index k = 0; k < out.size(); ++k) {
        const float rho = s.density.data()[k];
        const float div = divScale * d.divU.data()[k] / (timesRho ? 1.0f : std::max(rho, 1e-30f));
        float next = one_pass_smoke::densityStep(rho, uScale * s.velocity.u.data()[k], uScale * s.velocity.v.data()[k],
                                                 d.gradX.data()[k], d.gradY.data()[k], div, dt);
        if (c.densityClamp) next = std::clamp(next, 0.5f * c.eos.rho0, 3.0f * c.eos.rho0);
        out.data()[k] = next;
      }
      return out;
    };
  };
  return {
      {"the compression term rho div(u) with the wrong sign: where more gas flows out than in (div u > 0),\n"
       "      the density must fall", with(1, -1, c.dt, true)},
      {"the transport term u . grad(rho) with the wrong sign: the gas must come from upstream", with(-1, 1, c.dt, true)},
      {"both terms with the wrong sign: the density rises where it must fall, and falls where it must rise",
       with(-1, -1, c.dt, true)},
      {"the compression term rho div(u) missing: that is chapter 01's transport, which keeps every\n"
       "      value and cannot squeeze the gas", with(1, 0, c.dt, true)},
      {"the transport term u . grad(rho) missing", with(0, 1, c.dt, true)},
      {"div(u) not multiplied by rho: the compression term is rho div(u)", with(1, 1, c.dt, false)},
      {"dt missing: the terms are rates, one step moves the density by dt times them", with(1, 1, 1.0f, true)},
  };
}

// The pressure line done wrong, as the u or v it gives (component 0 or 1): the twin's step plus
// dt times the difference between the wrong acceleration and the right one (the edge cells'
// normal component stays zero: the walls pass comes after).
std::vector<Mistake> pressureMistakes(const GasState& s, const GasState& expected, const OnePassConstants& c, int component) {
  using density_pressure::scalarAt;
  const int ny = int(s.density.rows()), nx = int(s.density.cols());
  const float rho0 = c.eos.rho0;
  auto with = [=](std::function<float(float gradient, float rho)> acceleration) {
    return [=](const Grid&) {
      Grid out = component == 0 ? expected.velocity.u : expected.velocity.v;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          if (component == 0 ? (i == 0 || i == nx - 1) : (j == 0 || j == ny - 1)) continue;
          auto p = [&](int di, int dj) { return density_pressure::pressureOf(scalarAt(s.density, i + di, j + dj), c.eos); };
          const float gradient = component == 0 ? (p(1, 0) - p(-1, 0)) / (2.0f * c.dx) : (p(0, 1) - p(0, -1)) / (2.0f * c.dx);
          const float rho = expected.density(j, i);
          const float right = -gradient / std::max(rho, 1e-6f * rho0);
          out(j, i) += c.dt * (acceleration(gradient, rho) - right);
        }
      return out;
    };
  };
  return {
      {"the wrong sign: the gas is pushed towards high pressure (the acceleration is -grad(P) / rho)",
       with([=](float g, float rho) { return g / std::max(rho, 1e-6f * rho0); })},
      {"1/rho missing: -grad(P) is the force on a unit volume; the acceleration divides it by the cell's density",
       with([](float g, float) { return -g; })},
      {"divided by rho0, not by the cell's density rho", with([=](float g, float) { return -g / rho0; })},
      {"multiplied by rho instead of divided", with([](float g, float rho) { return -g * rho; })},
      {"(p_east - p_west) / dx: the two neighbours are 2 dx apart", with([=](float g, float rho) { return -2.0f * g / std::max(rho, 1e-6f * rho0); })},
  };
}

// Noise of density in [lo, hi] and velocity in [-amp, amp]: every term of both lines shows.
GasState roughState(int nx, int ny, unsigned seed, float lo, float hi, float amp) {
  return {lo + (hi - lo) * noiseGrid(nx, ny, seed),
          {amp * (2.0f * noiseGrid(nx, ny, seed + 1) - 1.0f), amp * (2.0f * noiseGrid(nx, ny, seed + 2) - 1.0f)}};
}

CheckResult checkAgainstTwin(const gl::Program& pass, const std::string& name, const GasState& in, const OnePassConstants& c) {
  const GasState got = gpuStep(pass, in, c), expected = one_pass_smoke::onePassStep(in, c);
  CheckResult all{true, ""};
  // The continuity mistakes are modelled on what the centred transport hands densityStep; the
  // semi-Lagrangian one hands it the carried density and no gradient, so there the report only
  // says what was expected.
  const CheckResult density = judgeStep("density after one step, " + name, got.density, expected.density, in.density,
                                    c.centredTransport ? continuityMistakes(in, c) : std::vector<Mistake>{});
  append(all, density);
  // The velocity divides by the new density: with that one wrong, the velocity is too, and says
  // nothing more.
  if (!density.passed) return all;
  for (int k = 0; k < 2; ++k) {
    const Grid& e = k == 0 ? expected.velocity.u : expected.velocity.v;
    const Grid& g = k == 0 ? got.velocity.u : got.velocity.v;
    append(all, judgeStep("velocity after one step, " + name + (k == 0 ? ", u" : ", v"), g, e, k == 0 ? in.velocity.u : in.velocity.v,
                      pressureMistakes(in, expected, c, k)));
  }
  return all;
}

// The interior cells of a grid (the closed forms below hold away from the walls).
Grid inside(const Grid& g) { return g.block(1, 1, g.rows() - 2, g.cols() - 2); }

// Closed forms, none from the chapter's code, through the same pass:
//   at rest       rho = rho0, u = 0 stays so exactly, step after step
//   stretched     rho = rho0, u = (a (x - 1/2), 0): div u = a, grad rho = 0, so rho' = rho0 (1 - a dt)
//   carried       u = (U, 0), rho = rho0 (1 + b x): div u = 0, so rho' = rho - dt U rho0 b
//   pushed        u = 0, rho = rho0 (1 + b (x - 1/2)), P = k (rho/rho0 - 1): u' = -dt k b / rho
CheckResult checkClosedForms(const gl::Program& pass) {
  CheckResult all{true, ""};
  const int nx = 40, ny = 36;
  OnePassConstants c;
  c.dx = 1.0f / nx;
  c.dt = 0.004f;
  c.nu = 0.01f;
  c.eos = EquationOfState{1.7f, 1.3f, 1, false};
  c.densityClamp = false;
  c.centredTransport = true;  // the transport term is densityStep's (the carried slope below)
  const float rho0 = c.eos.rho0;
  auto xOf = [&](Eigen::Index i) { return (float(i) + 0.5f) * c.dx; };
  auto field = [&](std::function<float(float)> f) {
    Grid g(ny, nx);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) g(j, i) = f(xOf(i));
    return g;
  };
  const Grid zero = Grid::Zero(ny, nx), rest = Grid::Constant(ny, nx, rho0);

  {  // at rest, 30 steps
    GasState s{rest, {zero, zero}};
    for (int n = 0; n < 30; ++n) s = gpuStep(pass, s, c);
    const float moved = std::max({(s.density - rho0).abs().maxCoeff(), s.velocity.u.abs().maxCoeff(), s.velocity.v.abs().maxCoeff()});
    const bool ok = moved == 0.0f;
    append(all, {ok, std::string(ok ? "ok  " : "FAIL") + "  a gas at rest (rho = rho0 = 1.3, u = 0) after 30 steps: " +
                         (ok ? "still exactly at rest" : format("moved by up to %.2e (a gas at rest must stay at rest exactly)", moved))});
  }
  {  // stretched
    const float a = 3.0f;
    const GasState s{rest, {field([&](float x) { return a * (x - 0.5f); }), zero}};
    const Grid got = inside(gpuStep(pass, s, c).density);
    const Grid expected = Grid::Constant(got.rows(), got.cols(), rho0 * (1 - a * c.dt));
    auto constant = [&](float v) { return [=, &got](const Grid&) { return Grid(Grid::Constant(got.rows(), got.cols(), v)); }; };
    append(all, judgeStep(format("closed form: a uniform gas stretched at div u = %.0f/s must thin to rho0 (1 - dt div u) (cells counted inside the walls)", a), got,
                      expected, inside(rest),
                      {{"the density grew where the gas is stretched: the compression term rho div(u) has the wrong sign",
                        constant(rho0 * (1 + a * c.dt))},
                       {"div(u) not multiplied by rho: the compression term is rho div(u)", constant(rho0 - a * c.dt)}},
                      true));
  }
  {  // carried
    const float U = 0.6f, b = 0.8f;
    const Grid rho = field([&](float x) { return rho0 * (1 + b * x); });
    const GasState s{rho, {Grid::Constant(ny, nx, U), zero}};
    const Grid got = inside(gpuStep(pass, s, c).density);
    const Grid expected = inside(rho).array() - c.dt * U * rho0 * b;
    const Grid wrongWay = inside(rho).array() + c.dt * U * rho0 * b;
    append(all, judgeStep(format("closed form: a density slope carried at u = %.1f must move downstream, rho' = rho - dt u . grad(rho) (cells counted inside the walls)", U),
                      got, expected, inside(rho),
                      {{"the density moved upstream: the transport term u . grad(rho) has the wrong sign",
                        [=](const Grid&) { return wrongWay; }}},
                      true));
  }
  {  // pushed
    const float b = 0.4f;
    const Grid rho = field([&](float x) { return rho0 * (1 + b * (x - 0.5f)); });
    const GasState s{rho, {zero, zero}};
    const Grid got = inside(gpuStep(pass, s, c).velocity.u);
    const float push = c.dt * c.eos.k * b;  // dt |grad P|
    const Grid expected = -push / inside(rho).array();
    append(all, judgeStep("closed form: a density slope at rest, pushed down the pressure gradient, u' = -dt grad(P) / rho (cells counted inside the walls)", got,
                      expected, Grid::Zero(got.rows(), got.cols()),
                      {{"pushed up the pressure gradient: the acceleration is -grad(P) / rho",
                        [=](const Grid&) { return Grid(push / inside(rho).array()); }},
                       {"1/rho missing: the acceleration divides grad(P) by the cell's density",
                        [=, &got](const Grid&) { return Grid(Grid::Constant(got.rows(), got.cols(), -push)); }}},
                      true));
  }
  return all;
}

// [listing check-one-pass-update]
CheckResult checkOnePassUpdate(const gl::ShaderLibrary& shaders) {
  // one_pass.frag #includes chapter 01's advect.glsl and chapter 02's equation_of_state.glsl too:
  // this check is about one_pass_update.glsl alone, so those are the course's own.
  const WithReferenceFiles isolated(shaders, {"01_advection/advect.glsl", "02_density_pressure/equation_of_state.glsl"});
  const gl::Program pass = gl::Program::fullscreen(isolated.library(), "03_one_pass_smoke/one_pass.frag");
  CheckResult all = checkClosedForms(pass);
  // Rough fields, none of k, rho0, dx or dt 1, so that a formula missing one shows. The first
  // two take the density's transport by centred differences (density_transport = centred,
  // GCE11 as written), where densityStep sees both of its terms; Tait's law and the density
  // clamp in the second. Then the chapter's default, the semi-Lagrangian transport, where it
  // sees the carried density and the compression term; and cells the gas has left (rho = 0:
  // every cell divides by the guard).
  OnePassConstants c;
  c.dx = 1.0f / 48;
  c.dt = 0.002f;
  c.nu = 0.02f;
  c.eos = EquationOfState{2.3f, 1.1f, 1, false};
  c.densityClamp = false;
  c.centredTransport = true;
  append(all, checkAgainstTwin(pass, "rough fields 48x40, linear law, centred transport", roughState(48, 40, 41, 0.7f, 1.5f, 0.4f), c));
  c.eos = EquationOfState{0.9f, 0.8f, 7, true};
  c.densityClamp = true;
  append(all, checkAgainstTwin(pass, "rough fields 40x44, gamma 7, clamps on, centred transport", roughState(40, 44, 47, 0.5f, 1.4f, 0.3f), c));
  c.eos = EquationOfState{2.3f, 1.1f, 1, false};
  c.densityClamp = false;
  c.centredTransport = false;
  append(all, checkAgainstTwin(pass, "rough fields 44x40, semi-Lagrangian transport", roughState(44, 40, 59, 0.7f, 1.5f, 0.4f), c));
  GasState empty = roughState(40, 40, 53, 0, 0, 0.3f);
  append(all, checkAgainstTwin(pass, "emptied cells (rho = 0)", empty, c));
  return all;
}
// [/listing]

// ---- 03.2: the vorticity confinement force --------------------------------------------------

// confinement.frag on the GPU: the velocity (as the one-pass state, u, v, rho, 0) and the curl in,
// the velocity after dt of the force out.
Velocity gpuConfine(const gl::Program& pass, const Velocity& vel, const Grid& w, float epsilon, float dx, float dt) {
  const int nx = int(w.cols()), ny = int(w.rows());
  const Grid one = Grid::Ones(ny, nx), zero = Grid::Zero(ny, nx);
  const Components out = Draw(pass)
                             .input("u_velocity", {&vel.u, &vel.v, &one, &zero})
                             .input("u_curl", {&w})
                             .set("u_epsilon", epsilon)
                             .set("u_dx", dx)
                             .set("u_dt", dt)
                             .read(nx, ny, 4);
  return {out[0], out[1]};
}

// |grad |w||, as confinement.frag takes the gradient (half the differences of the neighbours,
// the edge cell beyond a wall).
Grid gradientLength(const Grid& w) {
  auto swirl = [&w](int i, int j) { return std::abs(advection::fetchClamped(w, i, j)); };
  Grid out(w.rows(), w.cols());
  for (int j = 0; j < int(w.rows()); ++j)
    for (int i = 0; i < int(w.cols()); ++i)
      out(j, i) = std::hypot(0.5f * (swirl(i + 1, j) - swirl(i - 1, j)), 0.5f * (swirl(i, j + 1) - swirl(i, j - 1)));
  return out;
}

// The force done wrong, as the u or v it gives: built from the twin's step (its force f is
// (confine - vel) / dt), or from the twin with its inputs changed.
std::vector<Mistake> confinementMistakes(const Velocity& vel, const Grid& w, float epsilon, float dx, float dt, int component) {
  const Velocity right = one_pass_smoke::confine(vel, w, epsilon, dx, dt);
  const Grid fu = (right.u - vel.u) / dt, fv = (right.v - vel.v) / dt;
  const Grid length = gradientLength(w).array() + 1e-5f;
  auto pick = [=](const Velocity& v) { return component == 0 ? v.u : v.v; };
  auto fixed = [](Grid g) { return [g](const Grid&) { return g; }; };
  const Grid& base = component == 0 ? vel.u : vel.v;
  return {
      {"N not normalised: the force uses grad|w| itself, so it grows with the steepness of the swirl;\n"
       "      N is grad|w| / (|grad|w|| + 1e-5), a unit vector",
       fixed(base + dt * (component == 0 ? fu : fv).cwiseProduct(length))},
      {"the force along N: that only squeezes the vortex; it must point across N, (N.y, -N.x) times w",
       fixed(base + dt * (component == 0 ? Grid(-fv) : fu))},
      {"the force turns against the vortex (w x N instead of N x w): it slows every swirl down",
       fixed(pick(one_pass_smoke::confine(vel, w, -epsilon, dx, dt)))},
      {"|w| in place of w: a clockwise vortex (w < 0) must be pushed clockwise",
       fixed(pick(one_pass_smoke::confine(vel, Grid(w.abs()), epsilon, dx, dt)))},
      {"dx missing: the force is epsilon dx (N x w), so that it looks the same at every resolution",
       fixed(pick(one_pass_smoke::confine(vel, w, epsilon / dx, dx, dt)))},
  };
}

CheckResult checkConfinementTwin(const gl::Program& pass, const std::string& name, const Velocity& vel, const Grid& w,
                                 float epsilon, float dx, float dt) {
  const Velocity got = gpuConfine(pass, vel, w, epsilon, dx, dt), expected = one_pass_smoke::confine(vel, w, epsilon, dx, dt);
  CheckResult all{true, ""};
  for (int k = 0; k < 2; ++k)
    append(all, judgeStep("velocity after the force, " + name + (k == 0 ? ", u" : ", v"), k == 0 ? got.u : got.v,
                      k == 0 ? expected.u : expected.v, k == 0 ? vel.u : vel.v, confinementMistakes(vel, w, epsilon, dx, dt, k)));
  return all;
}

// A closed form: one Gaussian vortex w = W exp(-r^2 / s^2) centred on cell (ci, cj), r in cells.
// Half the differences of |w| over the neighbours are, exactly,
//   g = -|W| exp(-(r^2 + 1)/s^2) (sinh(2 x/s^2), sinh(2 y/s^2)),   (x, y) the cell's offset,
// so N = g/|g| and the force is epsilon dx w (N.y, -N.x): across N, turning with the vortex,
// as large as epsilon dx |w| whatever the slope. Compared where |g| >= 0.1, where the 1e-5
// guard changes the force by less than 1e-4 of itself.
CheckResult checkVortex(const gl::Program& pass, float W) {
  const int n = 41, ci = 20, cj = 20;
  const float s = 6.0f, epsilon = 0.8f, dx = 1.0f / n, dt = 0.05f;
  Grid w(n, n), fx(n, n), fy(n, n), gx(n, n), gy(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i - ci, y = j - cj, s2 = double(s) * s;
      w(j, i) = float(W * std::exp(-(x * x + y * y) / s2));
      const double scale = -std::abs(W) * std::exp(-(x * x + y * y + 1) / s2);
      gx(j, i) = float(scale * std::sinh(2 * x / s2));
      gy(j, i) = float(scale * std::sinh(2 * y / s2));
    }
  const Grid zero = Grid::Zero(n, n);
  const Velocity got = gpuConfine(pass, {zero, zero}, w, epsilon, dx, dt);
  // The expected velocity (dt f) where the closed form is sharp, and the learner's own elsewhere.
  const Grid length = (gx.square() + gy.square()).sqrt();
  Grid expectedU = got.u, expectedV = got.v, againstU = got.u, alongU = got.u;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    if (length.data()[k] < 0.1f) continue;
    const float nx = gx.data()[k] / length.data()[k], ny = gy.data()[k] / length.data()[k];
    const float f = epsilon * dx * w.data()[k] * dt;
    expectedU.data()[k] = f * ny;
    expectedV.data()[k] = -f * nx;
    againstU.data()[k] = -f * ny;
    alongU.data()[k] = f * nx;
  }
  const std::string what = std::string("closed form: a single ") + (W > 0 ? "counter-clockwise" : "clockwise") +
                           format(" vortex (w = %.0f at its centre)", W);
  auto fixed = [](Grid g) { return [g](const Grid&) { return g; }; };
  CheckResult all{true, ""};
  append(all, judgeStep(what + ", the force's u", got.u, expectedU, zero,
                    {{"the force turns against the vortex: it must spin the gas the way the vortex turns", fixed(againstU)},
                     {"the force along N, towards the vortex's centre: it must point across N", fixed(alongU)}},
                    true));
  append(all, judgeStep(what + ", the force's v", got.v, expectedV, zero, {}, true));
  return all;
}

// [listing check-confinement]
CheckResult checkConfinement(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(shaders, "03_one_pass_smoke/confinement.frag");
  CheckResult all{true, ""};
  append(all, checkVortex(pass, 30.0f));
  append(all, checkVortex(pass, -30.0f));
  // Rough velocity and its curl (the twin's curl pass): vortices of both signs and every slope.
  const int nx = 48, ny = 40;
  const float dx = 1.0f / nx;
  const Velocity vel{0.5f * (2.0f * noiseGrid(nx, ny, 61) - 1.0f), 0.5f * (2.0f * noiseGrid(nx, ny, 62) - 1.0f)};
  append(all, checkConfinementTwin(pass, "rough flow 48x40", vel, one_pass_smoke::curl(vel, float(nx)), 0.7f, dx, 0.05f));
  // A flat swirl: |w| the same everywhere, so grad|w| = 0: no force, and above all no NaN.
  append(all, checkConfinementTwin(pass, "uniform rotation (|w| flat)", vel, Grid::Constant(ny, nx, 12.0f), 0.7f, dx, 0.05f));
  return all;
}
// [/listing]

// ---- 03.3 how fast the centred transport grows ----------------------------------------------

// The wave of period four cells, of small amplitude on rho = 1, carried along a periodic row of
// cells at Courant number `courant` by the chapter's continuity line as GCE11 writes it (the
// centred gradient, one forward Euler step; dx = dt = 1, so u = courant): the first step after
// which its amplitude has doubled (0 when it has not within `most` steps).
int measuredDoubling(float courant, int most) {
  const int n = 64;
  std::vector<float> rho(n), next(n);
  for (int i = 0; i < n; ++i) rho[size_t(i)] = 1.0f + 1e-3f * std::cos(1.5707963f * float(i));
  auto amplitude = [&] {  // sqrt(2) x the rms of rho - 1: a single mode's amplitude, whatever its phase
    double sum = 0;
    for (float r : rho) sum += double(r - 1.0f) * double(r - 1.0f);
    return std::sqrt(2.0 * sum / n);
  };
  const double start = amplitude();
  for (int step = 1; step <= most; ++step) {
    for (int i = 0; i < n; ++i) {
      const float gradX = (rho[size_t((i + 1) % n)] - rho[size_t((i + n - 1) % n)]) / 2.0f;
      next[size_t(i)] = one_pass_smoke::densityStep(rho[size_t(i)], courant, 0.0f, gradX, 0.0f, 0.0f, 1.0f);
    }
    rho.swap(next);
    if (amplitude() >= 2.0 * start) return step;
  }
  return 0;
}

// [listing check-centred-growth]
CheckResult checkCentredGrowth(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "03_one_pass_smoke"), "centred_growth_check.frag");
  const std::vector<float> courants{0.1f, 0.25f, 0.5f, 1.0f, 2.0f};
  const std::vector<float> got = evaluateAt(pass, courants);
  const double ln2 = std::log(2.0);
  const std::vector<FormulaMistake> mistakes = {
      {"the wave never doubles: the centred transport stepped by forward Euler is stable. It is not: the\n"
       "      book's page 03 says it grows at every step; by how much is for you to find.",
       [](double) { return 1e9; }},
      {"the doubling of the wave's energy, |G|^2 = 1 + C^2: the amplitude grows by |G| = sqrt(1 + C^2) a step.",
       [=](double c) { return ln2 / std::log(1 + c * c); }},
      {"the small-C approximation ln(1 + C^2) ~ C^2: fine for a small C, a good deal off at 1 and 2.",
       [=](double c) { return 2 * ln2 / (c * c); }},
      {"the small-C approximation of the energy's doubling, ln 2 / C^2: the amplitude grows by\n"
       "      sqrt(1 + C^2) a step, and ln(1 + C^2) ~ C^2 only for a small C.",
       [=](double c) { return ln2 / (c * c); }},
      {"|G| = 1 + C: the growth is at right angles to the wave, G = 1 - i C sin(k dx), so |G|^2 = 1 + C^2 sin^2.",
       [=](double c) { return ln2 / std::log(1 + c); }},
      {"the centred difference taken over dx: its neighbours are 2 dx apart, so the worst wave has G = 1 - i C.",
       [=](double c) { return 2 * ln2 / std::log(1 + 4 * c * c); }},
  };
  // Two logarithms and a division in fp32: ~1e-6 relative. 1e-4; the nearest mistake (the small-C
  // approximation) is 0.25 % off at C = 0.1.
  CheckResult r = judgeFormula("stepsToDouble", courants, got, [=](double c) { return 2 * ln2 / std::log(1 + c * c); }, 1e-4,
                               mistakes);
  std::string measured;
  for (float c : courants) measured += format("%s C = %g: %d", measured.empty() ? "" : ",", c, measuredDoubling(c, 5000));
  r.report += "\n      measured with the chapter's continuity line (centred), the step after which the worst wave had\n"
              "      doubled (when your answer is right, the first whole step at or past it):" + measured;
  return r;
}
// [/listing]

const bool registered = registerCheck("one-pass-update", checkOnePassUpdate) &&
                        registerCheck("confinement-force", checkConfinement) && registerCheck("centred-growth", checkCentredGrowth);

}  // namespace
}  // namespace sf::exercises
