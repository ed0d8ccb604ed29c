// Chapter 09's CPU twin (wcsph_cpu.cpp) against answers that do not come from its code: the
// kernel's integral over the plane by a polar quadrature and its gradient against finite
// differences, the counting sort against a brute-force binning, a lattice's summation density
// against rho0, a settled column against hydrostatic pressure rho0 g depth, and the momentum of
// two blocks that collide with nothing else around. No OpenGL: wcsph_test.cpp judges the GPU's
// passes against this twin. Label ch09_twin too: the mutants made alike in a pass and the twin
// run these tests alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "bins.h"
#include "wcsph_cpu.h"

using namespace measuring;
using namespace measuring::test;

namespace {

constexpr double kPi = 3.141592653589793;

// A dam-break-like set of constants for a lattice of spacing dp (config = wcsph's rules).
Constants constantsFor(float dp, float speedScale, float gravity, bool walls) {
  Constants k;
  k.spacing = dp, k.h = 1.3f * dp, k.mass = latticeMass(kRho0, dp, k.h), k.gravity = gravity, k.walls = walls;
  k.c0 = 10 * speedScale, k.gamma = 7, k.alpha = 0.1f;
  k.wallPush = 10 * speedScale * speedScale / dp;
  return k;
}

}  // namespace

TEST(Kernel, IntegratesToOneOverThePlane) {
  // A polar quadrature written here: the midpoint rule in r, times 2 pi r (the kernel is radial).
  for (float h : {0.01f, 0.05f, 1.0f}) {
    const int steps = 20000;
    double sum = 0;
    for (int s = 0; s < steps; ++s) {
      const double r = (s + 0.5) * 2.0 * h / steps;
      sum += double(kernelW(float(r), h)) * 2 * kPi * r * (2.0 * h / steps);
    }
    EXPECT_NEAR(sum, 1.0, 1e-5) << "h = " << h << ": a 2D kernel integrates to 1 (a 3D normalisation would not)";
    EXPECT_EQ(kernelW(2.0f * h, h), 0.0f) << "the support ends at 2h";
  }
}

TEST(Kernel, GradientIsTheDerivativeAndOdd) {
  const float h = 0.02f;
  for (float r : {0.001f, 0.01f, 0.02f, 0.03f, 0.039f}) {
    const double e = 1e-5;
    const double fd = (double(kernelW(r + float(e), h)) - double(kernelW(r - float(e), h))) / (2 * e);
    EXPECT_NEAR(kernelDW(r, h), fd, 1e-3 * std::abs(fd) + 1e-2) << "dW/dr at r = " << r;
    EXPECT_LT(kernelDW(r, h), 0.0f) << "the kernel falls with r";
    // grad W(x) = W'(|x|) x / |x|: at -x it is the opposite vector, so a pair's forces cancel.
    const float gx = kernelDW(r, h) * 0.6f, gy = kernelDW(r, h) * 0.8f;
    const float mx = kernelDW(r, h) * -0.6f, my = kernelDW(r, h) * -0.8f;
    EXPECT_EQ(gx, -mx);
    EXPECT_EQ(gy, -my);
  }
  EXPECT_EQ(kernelDW(0.0f, h), 0.0f) << "the gradient is 0 at the centre (no self-force)";
}

TEST(CountingSort, EqualsBruteForceBinning) {
  const int across = 8;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> xy;
  for (int p = 0; p < 300; ++p) xy.push_back(u(rng)), xy.push_back(u(rng));
  for (int k = 0; k <= across; ++k) xy.push_back(float(k) / across), xy.push_back(0.5f);         // on cell edges
  for (int k = 0; k <= across; ++k) xy.push_back(0.3f), xy.push_back(float(k) / across);
  xy.insert(xy.end(), {-0.2f, 0.5f, 1.3f, 0.5f, 0.5f, -3.0f, 2.0f, 2.0f, -1.0f, -1.0f, 1.0f, 1.0f});  // outside the box
  const Points x = pointsOf(xy);
  const CellLists l = countingSort(x, {across});
  EXPECT_EQ(listsOf(l, across * across), bruteForceBins(x, across));
  EXPECT_EQ(l.start.back(), int(x.rows())) << "start[cells] is the particle count";
  for (int c = 0; c < across * across; ++c) EXPECT_EQ(l.start[size_t(c) + 1] - l.start[size_t(c)], l.counts[size_t(c)]) << "cell " << c;
}

TEST(CountingSort, AllInOneCell) {
  std::vector<float> xy;
  for (int p = 0; p < 50; ++p) xy.push_back(0.51f + 0.001f * float(p % 7)), xy.push_back(0.52f);
  const Points x = pointsOf(xy);
  const int across = 10;
  const CellLists l = countingSort(x, {across});
  EXPECT_EQ(listsOf(l, across * across), bruteForceBins(x, across));
  EXPECT_EQ(l.counts[55], 50);
}

TEST(Density, UniformLatticeSumsToRestDensity) {
  // m = rho0 dp^2: a lattice's summation is the kernel's integral by the midpoint rule, so an
  // interior particle's density is rho0 within the rule's error at h = 1.3 dp (stated: 1.5 %;
  // a kernel normalised for 3D, or a neighbour cell missed, is far outside it). latticeMass
  // corrects for that error: with it the same lattice sums to rho0 to rounding.
  const float dp = 0.01f;
  const Points x = latticeIn(0.2f, 0.2f, 0.8f, 0.8f, dp);
  Constants k = constantsFor(dp, 1, 0, false);
  k.mass = kRho0 * dp * dp;
  const CellGrid g = cellGridFor(k.h);
  const Eigen::VectorXf rho = density(x, countingSort(x, g), g, k);
  int interior = 0;
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (x(i, 0) < 0.3f || x(i, 0) > 0.7f || x(i, 1) < 0.3f || x(i, 1) > 0.7f) continue;
    ++interior;
    EXPECT_NEAR(rho(i) / kRho0, 1.0, 0.015) << "particle " << i;
    EXPECT_NEAR(rho(i) * latticeMass(kRho0, dp, k.h) / k.mass / kRho0, 1.0, 1e-5) << "particle " << i;
  }
  EXPECT_GT(interior, 1000);
}

TEST(Physics, SettledColumnIsHydrostatic) {
  // A column 0.2 m deep over the floor of a 0.3 m wide box, settled from rest under gravity: the
  // pressure grows with depth as rho0 g. Judged by the least-squares slope of the particles'
  // pressure against height between a fifth and four fifths of the depth, away from the side
  // walls: within 10 % of -rho0 g (the weak compressibility's noise; the surface's thin layer
  // and the floor's are outside the band), and the pressure at mid depth within 5 % of
  // rho0 g (H / 2 - h): summation density leaves the top layer, about h thick, short of
  // neighbours and so below rho0, where the clamped pressure is 0; the liquid's weight is
  // carried from there down.
  const float dp = 0.01f, depth = 0.2f, width = 0.3f, g = 9.81f;
  State s;
  s.x = latticeIn(0, 0, width, depth, dp);
  s.v = Points::Zero(s.x.rows(), 2);
  Constants k = constantsFor(dp, std::sqrt(2 * g * depth), g, true);
  k.alpha = 0.5f;  // a viscous liquid settles sooner; the balance does not depend on it
  double t = 0;
  while (t < 0.6) {
    t += step(s, k);
    for (Eigen::Index i = 0; i < s.x.rows(); ++i)  // a wall at x = width: the liquid's box is narrower than the domain
      if (s.x(i, 0) > width - 0.5f * dp) s.x(i, 0) = width - 0.5f * dp, s.v(i, 0) = std::min(s.v(i, 0), 0.0f);
  }
  const double surface = double(s.x.rows()) * k.mass / (kRho0 * width);  // the depth the mass fills at rho0
  double sy = 0, sp = 0, syy = 0, syp = 0, n = 0;
  for (Eigen::Index i = 0; i < s.x.rows(); ++i) {
    const double y = s.x(i, 1);
    if (y < 0.2 * surface || y > 0.8 * surface || s.x(i, 0) < 3 * dp || s.x(i, 0) > width - 3 * dp) continue;
    const double p = pressure(s.rho(i), k);
    sy += y, sp += p, syy += y * y, syp += y * p, ++n;
  }
  ASSERT_GT(n, 100);
  const double slope = (n * syp - sy * sp) / (n * syy - sy * sy), mid = (sp - slope * sy) / n + slope * 0.5 * surface;
  EXPECT_NEAR(slope, -kRho0 * g, 0.1 * kRho0 * g) << "dP/dy (Pa/m)";
  const double hydrostatic = kRho0 * g * (0.5 * surface - k.h);
  EXPECT_NEAR(mid, hydrostatic, 0.05 * hydrostatic) << "P at mid depth (Pa)";
}

TEST(Physics, FreeCollisionConservesMomentum) {
  // Two blocks of different sizes meet head on, off centre, with no walls and no gravity: every
  // pair's pressure and viscous terms are equal and opposite, so sum m v stays what it was to
  // fp32 rounding (a relative 1e-5 of the blocks' sum m |v| over the run).
  const float dp = 0.01f;
  State s;
  const Points left = latticeIn(0.2f, 0.3f, 0.4f, 0.5f, dp), right = latticeIn(0.45f, 0.35f, 0.6f, 0.6f, dp);
  s.x = Points(left.rows() + right.rows(), 2);
  s.x << left, right;
  s.v = Points(s.x.rows(), 2);
  for (Eigen::Index i = 0; i < s.x.rows(); ++i) s.v(i, 0) = i < left.rows() ? 1.5f : -2.0f, s.v(i, 1) = i < left.rows() ? 0.2f : 0.0f;
  const Constants k = constantsFor(dp, 2.0f, 0, false);
  auto momentum = [&](int c) { return double(k.mass) * s.v.col(c).cast<double>().sum(); };
  const double px = momentum(0), py = momentum(1);
  const double scale = double(k.mass) * s.v.square().rowwise().sum().sqrt().cast<double>().sum();
  double largestForce = 0;
  for (int n = 0; n < 300; ++n) {
    step(s, k);
    largestForce = std::max(largestForce, maxNorm(s.a));
  }
  EXPECT_GT(largestForce, 100.0) << "the blocks did collide";
  EXPECT_NEAR(momentum(0), px, 1e-5 * scale);
  EXPECT_NEAR(momentum(1), py, 1e-5 * scale);
}
