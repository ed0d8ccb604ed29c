// Chapter 00's check, the pattern of every chapter's (check.h's harness does the GPU's part):
//   00.1  diffuse() (diffusion_stencil.glsl) through the chapter's own pass (diffuse.frag), a few
//         steps on noise and on a field with structure only along the walls, against the CPU
//         twin hello::diffuseStep; a wrong step names the wrong walls it matches.
#include "check.h"
#include "diffusion_cpu.h"

namespace sf::exercises {
namespace {

using hello::Grid;

// Both sides compute the same five-point sum in fp32; the GPU may fuse multiply-adds or add in
// another order, so the two differ by rounding only: a few ulps (~1e-7) of values <= 1 per step.
// A wrong stencil is off by alpha times a difference between neighbours, which these fields
// make at least 1e-3 (100 times the tolerance) in the cells it gets wrong.
constexpr float kTolerance = 1e-5f;
constexpr int kSteps = 4;

// Uniform inside, structure only along the walls: a hot west column, a ramp along the south row
// and one warm corner. Any stencil that treats the outside as zero, or wraps around to the
// opposite wall, gets the edge cells wrong while the inside stays right.
Grid wallField(int nx, int ny) {
  Grid u = Grid::Constant(ny, nx, 0.25f);
  u.col(0) = 1.0f;
  for (int i = 0; i < nx; ++i) u(0, i) = 0.25f + 0.5f * float(i) / float(nx - 1);
  u(ny - 1, nx - 1) = 0.8f;
  return u;
}

// ---- what wrong walls give, to name the mistake --------------------------------------------

// One step of the right stencil whose neighbours beyond the walls are `outside(u, i, j)`
// (i, j possibly off the grid), in place of the cell itself.
template <class Outside>
Grid stepWithWalls(const Grid& u, float alpha, Outside outside) {
  const Eigen::Index ny = u.rows(), nx = u.cols();
  auto at = [&](Eigen::Index i, Eigen::Index j) {
    return i >= 0 && j >= 0 && i < nx && j < ny ? u(j, i) : outside(u, i, j);
  };
  Grid out(ny, nx);
  for (Eigen::Index j = 0; j < ny; ++j)
    for (Eigen::Index i = 0; i < nx; ++i)
      out(j, i) = u(j, i) + alpha * (at(i + 1, j) + at(i - 1, j) + at(i, j + 1) + at(i, j - 1) - 4.0f * u(j, i));
  return out;
}

// The walls done wrong, each as one step with `alpha` and the words that name it.
std::vector<Mistake> wallMistakes(float alpha) {
  auto zero = [](const Grid&, Eigen::Index, Eigen::Index) { return 0.0f; };
  auto wrapped = [](const Grid& g, Eigen::Index i, Eigen::Index j) {
    const Eigen::Index nx = g.cols(), ny = g.rows();
    return g((j + ny) % ny, (i + nx) % nx);
  };
  return {
      {"the neighbours beyond the walls read as 0, as texelFetch outside the texture often does (its\n"
       "      result there is undefined): heat leaks out through every wall. Read the neighbours with\n"
       "      fetchClamped, so that beyond a wall is the edge cell itself.",
       [=](const Grid& u) { return stepWithWalls(u, alpha, zero); }},
      {"the neighbours wrap around to the opposite wall (a periodic grid): heat crosses from one wall\n"
       "      to the other. Read the neighbours with fetchClamped, so that beyond a wall is the edge cell.",
       [=](const Grid& u) { return stepWithWalls(u, alpha, wrapped); }},
  };
}

// kSteps steps on the GPU (the pass reads its own last output, as in the chapter) and on the
// CPU, compared after each step; the first wrong step is reported.
CheckResult compareSteps(const std::string& name, const gl::Program& pass, const Grid& start, float alpha) {
  gl::PingPong state({int(start.cols()), int(start.rows()), 1, 1, gl::Precision::F32});
  state.read().upload(start);
  Grid cpu = start;
  const std::string what = name + " " + std::to_string(start.cols()) + "x" + std::to_string(start.rows()) +
                           " field, alpha " + std::to_string(alpha).substr(0, 4);
  for (int step = 1; step <= kSteps; ++step) {
    Draw(pass).input("u_field", state.read()).set("u_alpha", alpha).into(state.write());
    state.swap();
    const Grid before = cpu;
    cpu = hello::diffuseStep(cpu, alpha);
    // A mistake must give the learner's result in every cell (share 1).
    const CheckResult result = judge(what + ", step " + std::to_string(step) + " of " + std::to_string(kSteps),
                                     state.read().downloadChannel(0), cpu, kTolerance, wallMistakes(alpha), &before, 1.0);
    if (!result.passed) return result;
  }
  return compareGrids(what + ", " + std::to_string(kSteps) + " steps", state.read().downloadChannel(0), cpu, kTolerance);
}

// [listing check-diffusion-stencil]
CheckResult checkDiffusionStencil(const gl::ShaderLibrary& shaders) {
  // The chapter's pass, which #includes 00_hello_grid/diffusion_stencil.glsl from `shaders`.
  const gl::Program pass = gl::Program::fullscreen(shaders, "00_hello_grid/diffuse.frag");
  // Two alphas, so that a stencil with a number in place of alpha fails one of them.
  return combine({compareSteps("random", pass, noiseGrid(48, 40, 7) /* non-square: swapped axes show */, 0.23f),
                  compareSteps("walls", pass, wallField(40, 48), 0.1f)});
}
// [/listing]

const bool registered = registerCheck("diffusion-stencil", checkDiffusionStencil);

}  // namespace
}  // namespace sf::exercises
