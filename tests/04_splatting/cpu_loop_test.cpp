// The benchmark's plain CPU loop (cpu_loop.h) does the splat it is timed for: the twin's sums
// on particles anywhere (inside, at the edges, outside the grid), whatever the number of
// threads, and the independent answers every splat keeps.
#include <gtest/gtest.h>

#include <random>

#include "cpu_loop.h"

namespace {

using splatting::CpuLoopSplat;
using splatting::Kernel;
using splatting::Points;

// N particles uniform over [-0.05, 1.05)^2 (some beyond each edge), velocities in [-1, 1).
void scattered(int count, Points* x, Points* u) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> place(-0.05f, 1.05f), speed(-1, 1);
  *x = Points(count, 2), *u = Points(count, 2);
  for (int p = 0; p < count; ++p) (*x)(p, 0) = place(rng), (*x)(p, 1) = place(rng), (*u)(p, 0) = speed(rng), (*u)(p, 1) = speed(rng);
}

float maxAbsDiff(const sf::cpu::Grid& a, const sf::cpu::Grid& b) { return (a - b).abs().maxCoeff(); }

}  // namespace

TEST(CpuLoop, MatchesTheDirectSumOnEveryThreadCount) {
  const int n = 24;
  Points x, u;
  scattered(700, &x, &u);
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {1.0f, 2.5f, 4.0f}) {
      const splatting::Splat direct = splatting::splatDirect(x, u, 0.5f, kernel, l, n);
      for (int threads : {1, 2, 3, 7}) {
        CpuLoopSplat loop(n, threads);
        ASSERT_EQ(loop.threads(), threads);
        loop.run(x, u, kernel, l);
        const splatting::Splat s = loop.splat(0.5f);
        // The same float terms in another order: sums of ~50 terms below ~30.
        EXPECT_LT(maxAbsDiff(s.weight, direct.weight), 1e-4f) << threads << " threads, l = " << l;
        EXPECT_LT(maxAbsDiff(s.momentumU, direct.momentumU), 1e-4f) << threads << " threads, l = " << l;
        EXPECT_LT(maxAbsDiff(s.momentumV, direct.momentumV), 1e-4f) << threads << " threads, l = " << l;
        EXPECT_LT(maxAbsDiff(s.density, direct.density), 1e-4f) << threads << " threads, l = " << l;
      }
    }
}

TEST(CpuLoop, KeepsTheMassAndAUniformVelocity) {
  // Away from the edges, N particles give N times one particle's total weight, and a uniform
  // velocity comes back from momentum / weight in every cell the particles reach.
  const int n = 32;
  const float l = 3;
  CpuLoopSplat one(n, 2);
  Points x1(1, 2), u1(1, 2);
  x1 << 0.51f, 0.47f;
  u1 << 0.25f, -0.75f;
  one.run(x1, u1, Kernel::Exponential, l);
  const double single = one.splat(1).weight.sum();

  std::mt19937 rng(5);
  std::uniform_real_distribution<float> inner(0.25f, 0.75f);
  Points x(300, 2), u(300, 2);
  for (int p = 0; p < 300; ++p) x(p, 0) = inner(rng), x(p, 1) = inner(rng), u(p, 0) = 0.25f, u(p, 1) = -0.75f;
  CpuLoopSplat loop(n, 3);
  loop.run(x, u, Kernel::Exponential, l);
  const splatting::Splat s = loop.splat(1);
  // A particle's total weight depends a little on where it sits among the cell centres.
  EXPECT_NEAR(s.weight.sum() / 300, single, 0.02 * single);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (s.weight(j, i) > 1e-3f) {
        EXPECT_NEAR(s.momentumU(j, i) / s.weight(j, i), 0.25f, 1e-5f) << i << "," << j;
        EXPECT_NEAR(s.momentumV(j, i) / s.weight(j, i), -0.75f, 1e-5f) << i << "," << j;
      }
}

TEST(CpuLoop, ARunForgetsTheRunBefore) {
  const int n = 16;
  Points x, u;
  scattered(200, &x, &u);
  CpuLoopSplat loop(n, 2);
  loop.run(x, u, Kernel::Exponential, 2);
  loop.run(x.topRows(50), u.topRows(50), Kernel::Exponential, 2);
  const splatting::Splat direct = splatting::splatDirect(x.topRows(50), u.topRows(50), 1, Kernel::Exponential, 2, n);
  EXPECT_LT(maxAbsDiff(loop.splat(1).weight, direct.weight), 1e-5f);
}
