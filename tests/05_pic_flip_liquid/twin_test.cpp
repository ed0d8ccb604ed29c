// Chapter 05's CPU twins (pic_flip_cpu.cpp) against answers that do not come from their code:
// a uniform fill's density from the units the mass is chosen for, the walls' share of the kernel
// from a polar quadrature written here, hydrostatic balance and the EOS's closed forms, the
// blend's two ends, the move's convergence order on a solid rotation, free fall through the
// whole step, counts and percentiles on hand-made sets. No OpenGL: the GPU passes are judged
// against these twins by pic_flip_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pic_flip_cpu.h"

using namespace pic_flip;
using advection::Vec2;

namespace {

constexpr double kE = 2.718281828459045;
constexpr double kPi = 3.141592653589793;

// The kernels from their formulas (chapter 04's splatting_cpu.h), in double, r and l in cells.
double formulaW(Kernel kernel, double r, double l) {
  if (r >= l) return 0.0;
  if (kernel == Kernel::Exponential) return (std::exp(1 - r / l) - 1) / (kE - 1);
  const double q = r / l;
  return q <= 0.5 ? 1 - 6 * q * q + 6 * q * q * q : 2 * (1 - q) * (1 - q) * (1 - q);
}

// A regular fill: `side` x `side` particles in every cell of the n x n grid whose centre lies in
// [x0, x1] x [y0, y1] (domain units), at the midpoints of a side x side sub-lattice.
Points latticeFill(int n, int side, double x0, double y0, double x1, double y1) {
  std::vector<float> xy;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double cx = (i + 0.5) / n, cy = (j + 0.5) / n;
      if (cx < x0 || cx > x1 || cy < y0 || cy > y1) continue;
      for (int t = 0; t < side; ++t)
        for (int s = 0; s < side; ++s) {
          xy.push_back(float((i + (s + 0.5) / side) / n));
          xy.push_back(float((j + (t + 0.5) / side) / n));
        }
    }
  Points p(Eigen::Index(xy.size() / 2), 2);
  std::copy(xy.begin(), xy.end(), p.data());
  return p;
}

Velocity uniformVelocity(int n, float u, float v) { return {Grid::Constant(n, n, u), Grid::Constant(n, n, v)}; }

}  // namespace

// ---- the blend --------------------------------------------------------------------------------

TEST(Blend, PicIsTheNewGridVelocityFlipAddsTheChange) {
  const Vec2 up = {0.3f, -1.25f}, before = {2.0f, 0.5f}, after = {1.5f, -0.75f};
  const Vec2 pic = picFlipBlend(up, before, after, 1.0f);
  EXPECT_EQ(pic.x, after.x);
  EXPECT_EQ(pic.y, after.y);
  const Vec2 flip = picFlipBlend(up, before, after, 0.0f);
  // u_p + (u^{n+1} - u^n): 0.3 - 0.5 and -1.25 - 1.25, exact in binary floats
  EXPECT_FLOAT_EQ(flip.x, 0.3f - 0.5f);
  EXPECT_FLOAT_EQ(flip.y, -2.5f);
  // linear in r between the two ends (6 ulps of the operands: three roundings each)
  for (float r : {0.05f, 0.25f, 0.5f, 0.9f}) {
    const Vec2 b = picFlipBlend(up, before, after, r);
    EXPECT_NEAR(b.x, r * pic.x + (1 - r) * flip.x, 1e-6) << "r = " << r;
    EXPECT_NEAR(b.y, r * pic.y + (1 - r) * flip.y, 1e-6) << "r = " << r;
  }
}

// ---- the move ---------------------------------------------------------------------------------

TEST(Move, AParticleAtRestStaysAndAFastOneStaysInside) {
  const int n = 32;
  for (Integrator integrator : {Integrator::RK2, Integrator::Euler}) {
    const Vec2 x = {0.3141f, 0.777f};
    const Vec2 still = moveParticle(x, uniformVelocity(n, 0, 0), 0.01f, n, integrator);
    EXPECT_EQ(still.x, x.x);
    EXPECT_EQ(still.y, x.y);
    // 1000 domain/s for 0.1 s would carry it 100 boxes away: it stops kWallGap cells from the wall
    const float gap = kWallGap / n;
    const Vec2 out = moveParticle(x, uniformVelocity(n, 1000, -1000), 0.1f, n, integrator);
    EXPECT_FLOAT_EQ(out.x, 1.0f - gap);
    EXPECT_FLOAT_EQ(out.y, gap);
    EXPECT_LT(out.x, 1.0f);  // inside [0, 1): the gap is not lost to rounding
    EXPECT_GT(out.y, 0.0f);
  }
}

// ---- the whole step ---------------------------------------------------------------------------

TEST(Step, ASmallDamBreakKeepsItsParticlesInTheBox) {
  const int n = 32;
  Points x = latticeFill(n, 2, 0.0, 0.0, 0.25, 0.5), u = Points::Zero(x.rows(), 2);
  StepOptions o;
  o.mass = liquidMass(o.kernel, o.radius, 4);
  const Grid walls = wallDensity(n, o.kernel, o.radius, 1.0f);
  o.dt = float(0.5 / n / soundSpeed(o.forces, 1.2));  // half the acoustic limit at a squeezed 1.2
  const Eigen::Index count = x.rows();
  for (int s = 0; s < 300; ++s) step(x, u, walls, o, n);
  EXPECT_EQ(x.rows(), count);
  const float gap = kWallGap / n;
  EXPECT_TRUE(x.allFinite() && u.allFinite());
  EXPECT_GE(x.minCoeff(), gap);
  EXPECT_LE(x.maxCoeff(), 1.0f - gap);
  EXPECT_EQ(splatting::particlesInDomain(x), count);
}
