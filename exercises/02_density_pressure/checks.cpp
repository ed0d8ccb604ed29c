// Chapter 02's checks, each run through the chapter's own passes on noise that exposes the usual
// mistakes, against the CPU twins of chapters/02_density_pressure/density_pressure_cpu.h:
//   02.1  pressureOf() and pressureAcceleration() (equation_of_state.glsl) through
//         equation_of_state.frag (three laws) and pressure_gradient.frag (rough fields, and cells
//         the gas has left)
//   02.2  jacobiStep() (jacobi.glsl) through jacobi.frag, a few iterations on two grids
//   02.3  acousticEdge() (acoustic_edge.glsl) through check/acoustic_edge_check.frag, for 1, 2
//         and 3 dimensions against 2 / sqrt(dims), and what that edge does to the sound step
//         measured on small periodic grids
// When a result is wrong, the report also says which common mistake it matches, if any.
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <tuple>

#include "check.h"
#include "density_pressure_cpu.h"

namespace sf::exercises {
namespace {

using density_pressure::EquationOfState;
using density_pressure::Grid;
using density_pressure::Velocity;

// Both sides do the same fp32 operations; the GPU may fuse a multiply-add or divide through a
// reciprocal, a few ulps of the largest value involved (~1e-7 relative). pow() in place of the
// repeated product is also right and differs by ~1e-6 relative. So 1e-5 of the field's scale;
// every mistake below is off by 1e-2 of the scale or more in most cells.
constexpr float kRelativeTolerance = 1e-5f;

// ---- 02.1: the equation of state ----------------------------------------------------------

// Noise of density between lo and hi, with a block of cells exactly at rho0 (where P must be 0).
Grid densityField(int nx, int ny, unsigned seed, float lo, float hi, float rho0) {
  Grid g = lo + (hi - lo) * noiseGrid(nx, ny, seed);
  g.block(2, 2, 6, 9) = rho0;
  return g;
}

Grid pressureWith(const Grid& rho, const std::function<float(float)>& law) {
  Grid p(rho.rows(), rho.cols());
  for (Eigen::Index k = 0; k < rho.size(); ++k) p.data()[k] = law(rho.data()[k]);
  return p;
}

std::vector<Mistake> pressureMistakes(const Grid& rho, const EquationOfState& e) {
  auto power = [](float r, int n) { return std::pow(r, float(n)); };
  auto law = [&rho](std::function<float(float)> f) { return [f, &rho](const Grid&) { return pressureWith(rho, f); }; };
  return {
      {"k (rho - rho0): the density not divided by rho0 before the power (the law is in rho / rho0)",
       law([=](float rho) { float p = e.k * (power(rho, e.gamma) - power(e.rho0, e.gamma)); return e.clamp ? std::max(p, 0.0f) : p; })},
      {"gamma left out: k (rho/rho0 - 1) whatever gamma is",
       law([=](float rho) { float p = e.k * (rho / e.rho0 - 1); return e.clamp ? std::max(p, 0.0f) : p; })},
      {"the - 1 missing: k (rho/rho0)^gamma is k, not 0, at rest density, and pushes a gas at rest",
       law([=](float rho) { float p = e.k * power(rho / e.rho0, e.gamma); return e.clamp ? std::max(p, 0.0f) : p; })},
      {"the clamp max(P, 0) missing when clampNegative is true",
       law([=](float rho) { return e.k * (power(rho / e.rho0, e.gamma) - 1); })},
      {"the clamp max(P, 0) applied although clampNegative is false",
       law([=](float rho) { return std::max(e.k * (power(rho / e.rho0, e.gamma) - 1), 0.0f); })},
  };
}

CheckResult checkPressure(const gl::Program& pass, const std::string& name, const Grid& rho, const EquationOfState& eos) {
  const Grid got = Draw(pass)
                       .input("u_density", {&rho})
                       .set("u_k", eos.k)
                       .set("u_rho0", eos.rho0)
                       .set("u_gamma", eos.gamma)
                       .set("u_clamp", int(eos.clamp))
                       .read(int(rho.cols()), int(rho.rows()), 1)[0];
  const Grid expected = density_pressure::pressure(rho, eos);
  const std::string what = "pressure, " + name + format(" (k %.2f, rho0 %.2f, gamma %d", eos.k, eos.rho0, eos.gamma) +
                           (eos.clamp ? ", clamped)" : ")");
  // A pressure of 0 everywhere is the stub's, and said so rather than matched against the mistakes.
  const bool stub = got.abs().maxCoeff() == 0.0f;
  CheckResult r = judge(what, got, expected, scaledTolerance(expected, kRelativeTolerance),
                        stub ? std::vector<Mistake>{} : pressureMistakes(rho, eos));
  if (!r.passed && stub) r.report += "\n      the pressure is 0 everywhere: is pressureOf still the stub?";
  return r;
}

// The gradient pass done wrong, as the u or v it gives (component 0 or 1).
std::vector<Mistake> gradientMistakes(const Velocity& u, const Grid& p, const Grid& rho, float dt, float dx, float rho0, int component) {
  using density_pressure::scalarAt;
  // A pressure gradient pass with the pressure read by `at`, differences taken by `diff` and the
  // acceleration divided by `by(rho)`.
  auto step = [=](std::function<float(int, int)> at, std::function<float(float, float, float)> diff,
                  std::function<float(float)> by, float sign) {
    return [=](const Grid&) {
      Grid out(p.rows(), p.cols());
      for (int j = 0; j < int(p.rows()); ++j)
        for (int i = 0; i < int(p.cols()); ++i) {
          const float g = component == 0 ? diff(at(i + 1, j), at(i, j), at(i - 1, j)) : diff(at(i, j + 1), at(i, j), at(i, j - 1));
          out(j, i) = (component == 0 ? u.u : u.v)(j, i) + dt * (sign * g / by(std::max(rho(j, i), 1e-6f * rho0)));
        }
      return out;
    };
  };
  auto mirrored = [=](int i, int j) { return scalarAt(p, i, j); };
  auto zeroOutside = [=](int i, int j) {
    return i < 0 || j < 0 || i >= int(p.cols()) || j >= int(p.rows()) ? 0.0f : p(j, i);
  };
  auto central = [=](float next, float, float last) { return (next - last) / (2.0f * dx); };
  auto oneSided = [=](float next, float here, float) { return (next - here) / dx; };
  auto wide = [=](float next, float, float last) { return (next - last) / dx; };
  auto divided = [](float r) { return r; };
  auto notDivided = [](float) { return 1.0f; };
  auto byRestDensity = [=](float) { return rho0; };
  return {
      {"the wrong sign: the gas is pushed towards high pressure (the acceleration is -grad(P) / rho)",
       step(mirrored, central, divided, 1.0f)},
      {"not divided by rho: that is grad(P), the force on a unit volume, not the acceleration",
       step(mirrored, central, notDivided, -1.0f)},
      {"divided by rho0, the rest density: the push is grad(P) / rho with the cell's own density (guarded),\n"
       "      so that the same pressure difference moves thin gas faster than dense gas",
       step(mirrored, central, byRestDensity, -1.0f)},
      {"a one-sided difference (P[i+1] - P[i]) / dx: the chapter's differences are central, over 2 dx",
       step(mirrored, oneSided, divided, -1.0f)},
      {"(P[i+1] - P[i-1]) / dx: the two neighbours are 2 dx apart",
       step(mirrored, wide, divided, -1.0f)},
      {"the pressure beyond the walls read as 0 (texelFetch outside the texture): read it with scalarAt",
       step(zeroOutside, central, divided, -1.0f)},
  };
}

CheckResult checkGradient(const gl::Program& pass, const std::string& name, const Velocity& u, const Grid& p, const Grid& rho,
                          float dt, float dx, float rho0) {
  const Components got = Draw(pass)
                             .input("u_velocity", {&u.u, &u.v})
                             .input("u_pressure", {&p})
                             .input("u_density", {&rho})
                             .set("u_dt", dt)
                             .set("u_dx", dx)
                             .set("u_rho0", rho0)
                             .read(int(p.cols()), int(p.rows()), 2);
  const Velocity expected = density_pressure::pressureGradientStep(u, p, rho, dt, dx, rho0);
  CheckResult all{true, ""};
  for (int c = 0; c < 2; ++c) {
    const Grid& e = c == 0 ? expected.u : expected.v;
    const Grid& before = c == 0 ? u.u : u.v;
    const float tolerance = scaledTolerance(e, kRelativeTolerance);
    // A mistake close to no change (the unguarded division with the small dt) must not claim a
    // result that is its input.
    const std::vector<Mistake> mistakes = unlessUnchanged(gradientMistakes(u, p, rho, dt, dx, rho0, c), got[c], before, tolerance);
    append(all, judge("velocity after the pressure push, " + name + (c == 0 ? ", u" : ", v"), got[c], e, tolerance, mistakes, &before));
  }
  return all;
}

// [listing check-equation-of-state]
CheckResult checkEquationOfState(const gl::ShaderLibrary& shaders) {
  // The chapter's passes, which #include 02_density_pressure/equation_of_state.glsl from `shaders`.
  const gl::Program state = gl::Program::fullscreen(shaders, "02_density_pressure/equation_of_state.frag");
  const gl::Program gradient = gl::Program::fullscreen(shaders, "02_density_pressure/pressure_gradient.frag");
  CheckResult all{true, ""};
  // Three laws, none with k = 1 or rho0 = 1, so that a formula missing either shows.
  append(all, checkPressure(state, "the paper's linear law", densityField(40, 48, 3, 0.3f, 2.6f, 1.3f), {2.7f, 1.3f, 1, false}));
  append(all, checkPressure(state, "Tait, gamma 7", densityField(48, 40, 5, 0.5f, 1.6f, 0.8f), {0.6f, 0.8f, 7, false}));
  append(all, checkPressure(state, "gamma 3, clamped", densityField(40, 40, 9, 0.4f, 2.0f, 1.1f), {1.9f, 1.1f, 3, true}));
  // The push: rough pressure and velocity, a density between 0.5 and 2; then the same where
  // the gas is gone (rho = 0 everywhere, so every cell divides by the guard 1e-6 rho0; dt is
  // small enough to keep the result near 1).
  const int nx = 48, ny = 40;
  const Grid p = 3.0f * noiseGrid(nx, ny, 21) - 1.0f;
  const Grid rho = 0.5f + 1.5f * noiseGrid(nx, ny, 22);
  const Velocity u{noiseGrid(nx, ny, 23) - 0.5f, noiseGrid(nx, ny, 24) - 0.5f};
  append(all, checkGradient(gradient, "rough fields 48x40", u, p, rho, 0.013f, 1.0f / 48, 1.2f));
  append(all, checkGradient(gradient, "emptied cells (rho = 0)", u, p, Grid::Zero(ny, nx), 2e-8f, 1.0f / 48, 1.2f));
  return all;
}
// [/listing]

// ---- 02.2: one Jacobi iteration -----------------------------------------------------------

constexpr int kIterations = 3;

// One Jacobi step with phi read by `at`, neighbours `reach` cells away, and the divergence term
// `dx2div` times dx^2 div (what the mistakes change).
Grid jacobiWith(const Grid& phi, const Grid& div, float dx, int reach, float sign, float scale,
                const std::function<float(const Grid&, int, int)>& at) {
  Grid out(phi.rows(), phi.cols());
  for (int j = 0; j < int(phi.rows()); ++j)
    for (int i = 0; i < int(phi.cols()); ++i) {
      const float far = at(phi, i + reach, j) + at(phi, i - reach, j) + at(phi, i, j + reach) + at(phi, i, j - reach);
      out(j, i) = 0.25f * far - sign * scale * dx * dx * div(j, i);
    }
  return out;
}

std::vector<Mistake> jacobiMistakes(const Grid& div, float dx) {
  auto mirrored = [](const Grid& g, int i, int j) { return density_pressure::scalarAt(g, i, j); };
  auto clamped = [](const Grid& g, int i, int j) {
    return g(std::clamp(j, 0, int(g.rows()) - 1), std::clamp(i, 0, int(g.cols()) - 1));
  };
  auto zero = [](const Grid& g, int i, int j) {
    return i < 0 || j < 0 || i >= int(g.cols()) || j >= int(g.rows()) ? 0.0f : g(j, i);
  };
  auto with = [=](int reach, float sign, float scale, std::function<float(const Grid&, int, int)> at) {
    return [=](const Grid& phi) { return jacobiWith(phi, div, dx, reach, sign, scale, at); };
  };
  return {
      {"the neighbours one cell apart: that is the compact five-point Laplacian, which is not the divergence\n"
       "      of this chapter's central gradient (README: why the stencil reaches two cells)",
       with(1, 1, 1, mirrored)},
      {"the compact five-point stencil, dx^2 div / 4: the neighbours must be two cells apart (README)",
       with(1, 1, 0.25f, mirrored)},
      {"the divergence term with the wrong sign", with(2, -1, 1, mirrored)},
      {"the divergence term divided by 4 as well: only the neighbours' sum is divided by 4", with(2, 1, 0.25f, mirrored)},
      {"dx^2 missing from the divergence term", with(2, 1, 1 / (dx * dx), mirrored)},
      {"the cells beyond a wall clamped to the edge cell (fetchClamped): two cells beyond the wall is the\n"
       "      second cell, in the mirror; read phi with scalarAt",
       with(2, 1, 1, clamped)},
      {"the cells beyond a wall read as 0 (texelFetch outside the texture); read phi with scalarAt",
       with(2, 1, 1, zero)},
  };
}

// [listing check-jacobi]
CheckResult checkJacobi(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(shaders, "02_density_pressure/jacobi.frag");
  CheckResult all{true, ""};
  for (const auto& [nx, ny, seed] : {std::tuple{48, 40, 31u}, std::tuple{36, 44, 32u}}) {  // non-square: swapped axes show
    const float dx = 1.0f / float(nx);
    const Grid div = 40.0f * (noiseGrid(nx, ny, seed) - 0.5f);  // ~ a rough velocity's D u
    gl::PingPong phi({nx, ny, 1, 1, gl::Precision::F32});
    phi.read().upload(Grid(0.01f * (noiseGrid(nx, ny, seed + 100) - 0.5f)));
    const gl::Field divergence = upload({&div});
    const std::string what = format("phi %dx%d", nx, ny);
    CheckResult last;
    for (int k = 1; k <= kIterations; ++k) {
      const Grid before = phi.read().downloadChannel(0);
      Draw(pass).input("u_phi", phi.read()).input("u_divergence", divergence).set("u_dx", dx).into(phi.write());
      phi.swap();
      const Grid expected = density_pressure::jacobiStep(before, div, dx);
      const float tolerance = scaledTolerance(expected, kRelativeTolerance) * 0.01f;  // phi ~ 1e-2: 1e-5 of its own scale
      last = judge(what + ", iteration " + std::to_string(k) + " of " + std::to_string(kIterations),
                   phi.read().downloadChannel(0), expected, tolerance, jacobiMistakes(div, dx), &before);
      if (!last.passed) break;
    }
    append(all, last);
  }
  return all;
}
// [/listing]

// ---- 02.3: the edge of the sound step ------------------------------------------------------

// The chapter's sound step, linearised about rest, on a periodic grid of `dims` dimensions and
// `n` cells a side, in units where dx = c = rho0 = 1 and so dt = `courant`: the continuity first,
// rho -= dt D u, then the push of the new density, u -= dt G rho, D and G central over the two
// neighbours. How much the largest density disturbance grew in `steps` steps from noise.
double soundGrowth(int dims, int n, double courant, int steps) {
  size_t cells = 1;
  std::vector<size_t> stride;
  for (int axis = 0; axis < dims; ++axis) stride.push_back(cells), cells *= size_t(n);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  std::vector<double> rho(cells);
  for (double& r : rho) r = noise(rng);
  std::vector<std::vector<double>> u(size_t(dims), std::vector<double>(cells, 0.0));
  // The neighbour of cell k one step along `axis` (+1 or -1), the grid wrapped around.
  auto next = [&](size_t k, int axis, int step) {
    const size_t s = stride[size_t(axis)], at = (k / s) % size_t(n), to = (at + size_t(n + step)) % size_t(n);
    return k - at * s + to * s;
  };
  auto largest = [&] {
    double m = 0;
    for (double r : rho) m = std::max(m, std::abs(r));
    return m;
  };
  const double start = largest();
  for (int step = 0; step < steps; ++step) {
    for (size_t k = 0; k < cells; ++k)  // reads u only: in place
      for (int a = 0; a < dims; ++a) rho[k] -= courant * 0.5 * (u[size_t(a)][next(k, a, 1)] - u[size_t(a)][next(k, a, -1)]);
    for (int a = 0; a < dims; ++a)  // reads the new rho only: in place
      for (size_t k = 0; k < cells; ++k) u[size_t(a)][k] -= courant * 0.5 * (rho[next(k, a, 1)] - rho[next(k, a, -1)]);
  }
  return largest() / start;
}

// [listing check-acoustic-edge]
CheckResult checkAcousticEdge(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "02_density_pressure"), "acoustic_edge_check.frag");
  const std::vector<float> dims{1, 2, 3};
  const std::vector<float> got = evaluateAt(pass, dims);
  const std::vector<FormulaMistake> mistakes = {
      {"the rule of thumb dt = dx / c: safe, but not the edge. The book's analysis of the step finds more room.",
       [](double) { return 1.0; }},
      {"the page's two-dimensional edge for every grid: the worst mode's sigma has a term for every axis.",
       [](double) { return std::sqrt(2.0); }},
      {"the one-dimensional edge for every grid: the worst mode's sigma has a term for every axis.",
       [](double) { return 2.0; }},
      {"2 / dims: sigma^2 sums a term per axis, so sigma grows as the square root of dims, not as dims.",
       [](double d) { return 2.0 / d; }},
      {"4 / dims: that is the edge of (c dt / dx)^2, the square root not taken.", [](double d) { return 4.0 / d; }},
      {"1 / sqrt(dims): the roots stay on the unit circle while c dt sigma <= 2, not 1.",
       [](double d) { return 1.0 / std::sqrt(d); }},
      {"the ratio upside down: the edge falls as the dimensions add up, it does not grow.",
       [](double d) { return std::sqrt(d) / 2.0; }},
  };
  // The answer is one division and a square root: fp32 rounding is 1e-7. Every mistake is off by
  // 5 % or more for at least one of the three.
  CheckResult r = judgeFormula("acousticEdge", dims, got, [](double d) { return 2.0 / std::sqrt(d); }, 1e-5, mistakes);
  // What the learner's edge does: the sound step just below and just above it, from noise.
  const int sides[] = {64, 32, 16}, steps = 200;
  for (size_t k = 0; k < dims.size(); ++k) {
    if (!(got[k] > 0.0f && got[k] < 100.0f)) continue;
    const int d = int(dims[k]);
    r.report += format("\n      measured, %dD periodic grid of %d cells a side, %d steps from noise: the sound grew x%.3g at", d,
                       sides[k], steps, soundGrowth(d, sides[k], 0.98 * got[k], steps)) +
                format(" 0.98 x your edge and x%.3g at 1.02 x", soundGrowth(d, sides[k], 1.02 * got[k], steps));
  }
  return r;
}
// [/listing]

const bool registered = registerCheck("equation-of-state", checkEquationOfState) &&
                        registerCheck("jacobi-iteration", checkJacobi) && registerCheck("acoustic-edge", checkAcousticEdge);

}  // namespace
}  // namespace sf::exercises
