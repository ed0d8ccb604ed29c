// Chapter 04's checks, each run through the chapter's own shaders on inputs that expose the
// usual mistakes, against the CPU twins of chapters/04_splatting/splatting_cpu.h:
//   04.1  exponentialW() (kernel.glsl): on a table of distances and radii (kernel_table.frag),
//         then through the rasterizer splat (splat.vert, splat.geom, splat.frag) of 60 particles
//   04.2  normalisedVelocity() (normalise.glsl) through the normalise pass (normalise.frag), on
//         splat sums from empty cells through the weight guard to heavy ones
//   04.3  guardReach() (guard_reach.glsl) through check/guard_reach_check.frag, for guards from the
//         chapter's 1e-3 to 0.9 against 1 - ln(1 + guard (e - 1)), and the chapter's kernel
//         (splatting::exponentialW) at the learner's reach
// When a result is wrong, the report also says which common mistake it matches, if any.
#include <cmath>
#include <random>

#include "check.h"
#include "gl/particles.h"
#include "splatting_cpu.h"

namespace sf::exercises {
namespace {

using splatting::Grid;
using splatting::Points;

// ---- 04.1 the kernel -----------------------------------------------------------------------

constexpr int kTableWidth = 61, kTableRows = 11;  // r from 0 to 1.5 l in 60 steps; l = 1, 1.5, ... 6

// The table kernel_table.frag fills, with `w` in place of the kernel (the same float steps).
Grid kernelTable(float (*w)(float, float)) {
  Grid t(kTableRows, kTableWidth);
  for (int j = 0; j < kTableRows; ++j)
    for (int i = 0; i < kTableWidth; ++i) {
      const float l = 1.0f + 0.5f * float(j);
      t(j, i) = w(float(i) * (1.5f * l / float(kTableWidth - 1)), l);
    }
  return t;
}

const float kE = 2.718281828459045f;

std::vector<Mistake> kernelMistakes() {
  auto table = [](float (*w)(float, float)) { return [w](const Grid&) -> Grid { return kernelTable(w); }; };
  return {
      {"the kernel goes on below zero beyond r = l: (e^(1 - r/l) - 1) / (e - 1) is negative there.\n"
       "      The paper's W is 0 at and beyond r = l: return 0 there.",
       table([](float r, float l) { return (std::exp(1.0f - r / l) - 1.0f) / (kE - 1.0f); })},
      {"the '- 1' is missing from the numerator: e^(1 - r/l) / (e - 1) is e / (e - 1) at the centre\n"
       "      and never reaches 0 at r = l. Subtract 1 from the exponential.",
       table([](float r, float l) { return r < l ? std::exp(1.0f - r / l) / (kE - 1.0f) : 0.0f; })},
      {"the division by (e - 1) is missing: e^(1 - r/l) - 1 is e - 1 = 1.72 at the centre, where W\n"
       "      must be 1.",
       table([](float r, float l) { return r < l ? std::exp(1.0f - r / l) - 1.0f : 0.0f; })},
      {"r and l are exchanged in the exponent: e^(1 - l/r). It is r / l, the distance as a share of the\n"
       "      radius, that runs from 0 at the centre to 1 at the edge.",
       table([](float r, float l) { return r < l && r > 0 ? (std::exp(1.0f - l / r) - 1.0f) / (kE - 1.0f) : 0.0f; })},
      {"the exponential is not shifted: e^(-r/l) is 1 at the centre but 1/e = 0.37 at r = l, where W must\n"
       "      reach 0, so the disk ends in a step. Shift it to e^(1 - r/l) - 1 and scale it back to 1 at the centre.",
       table([](float r, float l) { return r < l ? std::exp(-r / l) : 0.0f; })},
      {"the exponential is not shifted, and not cut at r = l: e^(-r/l) is 1/e = 0.37 at r = l, where W must\n"
       "      reach 0, and goes on beyond. Shift it to e^(1 - r/l) - 1, scale it back to 1 at the centre, 0 from r = l.",
       table([](float r, float l) { return std::exp(-r / l); })},
      {"a straight hat, 1 - r/l: the right ends, but not the paper's curve between them. Use the\n"
       "      exponential of eq. 8.",
       table([](float r, float l) { return r < l ? 1.0f - r / l : 0.0f; })},
  };
}

CheckResult checkKernelTable(const gl::ShaderLibrary& shaders) {
  const gl::Program table = gl::Program::fullscreen(shaders, "04_splatting/kernel_table.frag", {{"WIDTH", std::to_string(kTableWidth)}});
  const Grid got = Draw(table).read(kTableWidth, kTableRows, 1)[0];
  const Grid expected = kernelTable(splatting::exponentialW);
  // exp on the GPU is accurate to a few ulps; W <= 1, so the two differ by ~1e-7. The mistakes
  // above are off by 0.05 or more in many cells, and one must match every cell (share 1).
  return judge("W(r, l) for r from 0 to 1.5 l (columns) and l from 1 to 6 cells (rows)", got, expected, 1e-5f, kernelMistakes(),
               nullptr, 1.0);
}

// The weight channel of a rasterizer splat of `x` with radius l, through the chapter's shaders.
Grid rasterizedWeight(const gl::ShaderLibrary& shaders, const Points& x, float l, int n) {
  gl::Program splat(shaders, {"04_splatting/splat.vert", "04_splatting/splat.frag", "04_splatting/splat.geom", "", {}, {}});
  gl::ParticleSet particles({size_t(x.rows()), 2, {}, "particles"});
  particles.upload(x, Points::Zero(x.rows(), 2));
  gl::Field target({n, n, 1, 4, gl::Precision::F32, gl::Filter::Nearest, "splat"});
  target.bindAsTarget();
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  splat.use();
  splat.set("u_cells", float(n));
  splat.set("u_radius", l);
  splat.set("u_mass", 1.0f);
  splat.set("u_kernel", 0);
  particles.drawPoints();
  glDisable(GL_BLEND);
  return target.downloadChannel(0);
}

CheckResult checkKernelSplat(const gl::ShaderLibrary& shaders) {
  const int n = 40;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> where(0.05f, 0.95f);
  Points x(60, 2);
  for (Eigen::Index k = 0; k < x.size(); ++k) x.data()[k] = where(rng);
  const float l = 2.7f;  // not a whole number of cells
  const Grid got = rasterizedWeight(shaders, x, l, n);
  const Grid expected = splatting::splatDirect(x, Points::Zero(x.rows(), 2), 1.0f, splatting::Kernel::Exponential, l, n).weight;
  // Sums of up to ~10 kernel values in another order: within 1e-5 of values below ~5.
  return compareGrids("the rasterizer splat of 60 particles, radius 2.7 cells, on 40x40", got, expected, 1e-5f);
}

// [listing check-kernel]
CheckResult checkKernel(const gl::ShaderLibrary& shaders) {
  // The kernel alone, then in the chapter's splat (which #includes 04_splatting/kernel.glsl).
  return combine({checkKernelTable(shaders), checkKernelSplat(shaders)});
}
// [/listing]

// ---- 04.2 the normalisation --------------------------------------------------------------

// Splat sums a 48x40 grid might hold: weights from 0 through the guard's neighbourhood up to
// ~20, momenta for velocities in [-2, 2], densities unlike the weights (so that dividing by the
// wrong channel shows), and a band of exactly zero weight and momentum.
std::vector<Grid> testSums(int nx, int ny) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), speed(-2.0f, 2.0f);
  std::vector<Grid> c(4, Grid(ny, nx));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      float w;
      if (j < 4) w = 0.0f;                                                             // empty cells
      else if (j < 12) w = splatting::kWeightGuard * (0.05f + 1.9f * unit(rng));       // around the guard
      else w = std::pow(10.0f, -3.0f + 4.3f * unit(rng));                              // 1e-3 to 20
      c[0](j, i) = w;
      c[1](j, i) = w * speed(rng);
      c[2](j, i) = w * speed(rng);
      c[3](j, i) = (0.3f + unit(rng)) * w + 0.5f * unit(rng);
    }
  c[0](5, 7) = splatting::kWeightGuard;  // exactly at the guard: a velocity there
  return c;
}

std::vector<Mistake> normaliseMistakes(const std::vector<Grid>& s, int channel) {
  const Grid& w = s[0];
  const Grid& p = s[channel];
  auto where = [](const Grid& cond, const Grid& a, float b) { return Grid((cond != 0).select(a, b)); };
  const Grid guard = (w >= splatting::kWeightGuard).cast<float>();
  return {
      {"there is no guard: the division by a zero weight gives NaN (0/0) and a tiny weight gives a\n"
       "      velocity decided by one far particle. Return vec2(0.0) where sums.x < WEIGHT_GUARD.",
       [=](const Grid&) -> Grid { return finite(p / w); }},
      {"the guard tests sums.x > 0.0: the empty cells are right, but a weight below WEIGHT_GUARD still\n"
       "      gives a velocity. Compare with WEIGHT_GUARD, not with zero.",
       [=](const Grid&) -> Grid { return where((w > 0).cast<float>(), p / w, 0.0f); }},
      {"below the guard the momentum comes out instead of 0: return vec2(0.0) there, not sums.yz.",
       [=](const Grid&) -> Grid { return where(guard, p / w, 0.0f) + where(1.0f - guard, p, 0.0f); }},
      {"the momentum is divided by the density (sums.w), not by the weight (sums.x): the velocity is\n"
       "      the weighted average of the particles' velocities, sum W u / sum W.",
       [=](const Grid&) -> Grid { return where(guard, p / s[3], 0.0f); }},
      {"the momentum is not divided at all: the velocity is sum W u / sum W.",
       [=](const Grid&) -> Grid { return where(guard, p, 0.0f); }},
      {"the weight is padded, sum W u / (sum W + WEIGHT_GUARD): no division by zero, but every\n"
       "      velocity comes out too small where the weight is small. Guard with a test instead.",
       [=](const Grid&) -> Grid { return Grid(p / (w + splatting::kWeightGuard)); }},
  };
}

// [listing check-normalise]
CheckResult checkNormalise(const gl::ShaderLibrary& shaders) {
  const int nx = 48, ny = 40;
  const gl::Program pass =
      gl::Program::fullscreen(shaders, "04_splatting/normalise.frag", {{"WEIGHT_GUARD", std::to_string(splatting::kWeightGuard)}});
  const std::vector<Grid> sums = testSums(nx, ny);
  const Components got = Draw(pass).input("u_splat", {&sums[0], &sums[1], &sums[2], &sums[3]}).read(nx, ny, 4);
  const splatting::GridState expected = splatting::normalise({sums[0], sums[1], sums[2], sums[3]});
  // One float division each side (the GPU's may be a reciprocal and a multiply, ~2 ulps): within
  // 1e-6 of velocities below 2. The mistakes differ by 1e-2 or more in many cells; one must
  // match 99.9 % of them.
  const float tolerance = 1e-5f;
  auto velocity = [&](int c, const char* name, const Grid& e) {
    return judge(std::string("the velocity's ") + name + " from the sums of a 48x40 splat", finite(got[size_t(c)]), e, tolerance,
                 normaliseMistakes(sums, c), nullptr, 0.999);
  };
  return combine({velocity(1, "u", expected.u), velocity(2, "v", expected.v)});
}
// [/listing]

// ---- 04.3 the guard's reach -----------------------------------------------------------------

// [listing check-guard-reach]
CheckResult checkGuardReach(const gl::ShaderLibrary& shaders) {
  const gl::Program pass = gl::Program::fullscreen(withCheckPasses(shaders, "04_splatting"), "guard_reach_check.frag");
  const std::vector<float> guards{1e-3f, 0.01f, 0.1f, 0.5f, 0.9f};
  const std::vector<float> got = evaluateAt(pass, guards);
  const double e = std::exp(1.0);
  const std::vector<FormulaMistake> mistakes = {
      {"the whole radius whatever the guard: W reaches 0 at r = l, so it falls below any guard a little before.",
       [](double) { return 1.0; }},
      {"the straight hat's reach, 1 - guard: the paper's kernel is the shifted exponential of 04.1.",
       [](double g) { return 1.0 - g; }},
      {"the first-order approximation ln(1 + x) ~ x: close for the chapter's tiny guard, off for larger ones.",
       [=](double g) { return 1.0 - g * (e - 1.0); }},
      {"the kernel's '- 1' lost: W = guard means e^(1 - r/l) - 1 = guard (e - 1), then solve for r / l.",
       [=](double g) { return 1.0 - std::log(g * (e - 1.0)); }},
      {"the unshifted kernel e^(-r/l): the paper's is shifted and scaled to reach 0 at r = l.",
       [](double g) { return -std::log(g); }},
      {"how far inside the edge the guard is passed, ln(1 + guard (e - 1)): the reach is 1 minus that.",
       [=](double g) { return std::log(1.0 + g * (e - 1.0)); }},
  };
  // A logarithm and a subtraction in fp32: ~1e-7 of values near 1, ~1e-6 relative at guard 0.9
  // (reach 0.06). 1e-4; the nearest mistake (first order) is 1.5e-6 off at the chapter's guard but
  // 4e-3 at 0.1.
  CheckResult r = judgeFormula("guardReach", guards, got, [=](double g) { return 1.0 - std::log(1.0 + g * (e - 1.0)); }, 1e-4,
                               mistakes);
  r.report += measuredItems(
      "measured, the chapter's kernel (splatting::exponentialW, l = 3 cells) at your reach, against each\n      guard:",
      guards, got, [](float reach) { return reach >= 0.0f && reach <= 1.0f; },
      [](float guard, float reach) { return format("guard %g: W = %.4g", guard, splatting::exponentialW(3.0f * reach, 3.0f)); });
  return r;
}
// [/listing]

const bool registered = registerCheck("splat-kernel", checkKernel) && registerCheck("velocity-normalisation", checkNormalise) &&
                        registerCheck("guard-reach", checkGuardReach);

}  // namespace
}  // namespace sf::exercises
