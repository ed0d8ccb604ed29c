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
  // u_p + (u^{n+1} - u^n) = (0.3 - 0.5, -1.25 - 1.25): -2.5 exactly, -0.2 to an ulp or two
  EXPECT_FLOAT_EQ(flip.x, 0.3f - 0.5f);
  EXPECT_FLOAT_EQ(flip.y, -2.5f);
  // linear in r between the two ends: a few roundings of values below 3 (1e-6 is 4 ulps there)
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
  const int n = 24;  // the column 6 x 12 cells, 288 particles: the direct-sum splat costs cells x particles
  Points x = latticeFill(n, 2, 0.0, 0.0, 0.25, 0.5), u = Points::Zero(x.rows(), 2);
  StepOptions o;
  o.mass = liquidMass(o.kernel, o.radius, 4);
  const Grid walls = wallDensity(n, o.kernel, o.radius, 1.0f);
  o.dt = float(0.5 / n / soundSpeed(o.forces, 1.2));  // half the acoustic limit at a squeezed 1.2
  const Eigen::Index count = x.rows();
  for (int s = 0; s < 200; ++s) step(x, u, walls, o, n);
  EXPECT_EQ(x.rows(), count);
  const float gap = kWallGap / n;
  EXPECT_TRUE(x.allFinite() && u.allFinite());
  EXPECT_GE(x.minCoeff(), gap);
  EXPECT_LE(x.maxCoeff(), 1.0f - gap);
  EXPECT_EQ(splatting::particlesInDomain(x), count);
}

// ---- the mass: a uniform fill splats density 1 -------------------------------------------------

// The whole box filled with a regular lattice of ppc = side^2 particles a cell, splatted with
// liquidMass: in the cells the kernel does not see a wall from, the density is 1 up to the
// lattice's own error, the midpoint rule of the kernel's integral on a lattice 1/side cells
// apart, which is what the tolerance allows. (A mass without its l^2 is off by a factor l^2,
// 4 at l = 2; one without the kernel's integral by 0.8 or 0.55.)
TEST(Mass, AUniformFillSplatsDensityOne) {
  const int n = 24;
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {1.0f, 2.0f, 3.0f, 4.5f, 6.0f}) {
      // a finer lattice for the small disks, so the midpoint rule has a few points per radius
      const int side = l < 2 ? 4 : 2;
      const Points x = latticeFill(n, side, 0, 0, 1, 1), u = Points::Zero(x.rows(), 2);
      const float m = liquidMass(kernel, l, side * side);
      const Grid rho = splatting::splatDirect(x, u, m, kernel, l, n).density;
      const int margin = int(std::ceil(l));
      const Grid inner = rho.block(margin, margin, n - 2 * margin, n - 2 * margin);
      // the lattice error, measured: at most 0.33 % for every case here (the exponential
      // kernel's cusp at r = 0 and both kernels' ends at r = l are where it comes from); 1 % allowed
      EXPECT_NEAR(inner.minCoeff(), 1.0, 0.01) << "kernel " << int(kernel) << " l " << l;
      EXPECT_NEAR(inner.maxCoeff(), 1.0, 0.01) << "kernel " << int(kernel) << " l " << l;
    }
}

// ---- the walls' share of the kernel -----------------------------------------------------------

namespace {

// In polar coordinates about the cell centre, the share of the ring of radius r (cells) past
// a wall at distance a: x < -a is the arc |phi| < acos(a/r), 2 acos(a/r) of 2 pi. Past two
// walls at once (x < -a and y < -b, a corner): the arc between asin(b/r) and acos(a/r).
double arcPastWall(double r, double a) { return r > a ? 2 * std::acos(a / r) : 0.0; }
double arcPastCorner(double r, double a, double b) {
  if (r * r <= a * a + b * b) return 0.0;
  return std::max(0.0, std::acos(a / r) - std::asin(b / r));
}

// The share of the kernel's weight outside the box for cell (i, j), by the midpoint rule in r
// on 5,000 rings (its own error, from the arc's square-root start at r = a, below 1e-5): sum over the walls of the weight past each, less the weight past two
// adjacent walls (counted twice). Opposite walls are never both within reach here (n > 2 l + 1).
double polarWallFraction(Kernel kernel, double l, int n, int i, int j) {
  const double d[4] = {i + 0.5, n - i - 0.5, j + 0.5, n - j - 0.5};  // left, right, bottom, top
  const int steps = 5000;
  double past = 0, whole = 0;
  for (int k = 0; k < steps; ++k) {
    const double r = (k + 0.5) * l / steps, w = formulaW(kernel, r, l) * r;
    whole += w * 2 * kPi;
    double arc = 0;
    for (double a : d) arc += arcPastWall(r, a);
    for (int x = 0; x < 2; ++x)
      for (int y = 2; y < 4; ++y) arc -= arcPastCorner(r, d[x], d[y]);
    past += w * arc;
  }
  return past / whole;
}

}  // namespace

// Every cell of a 20^2 grid against the polar answer. The 8 x 8 lattice cuts the walls exactly
// (they sit on lattice cell faces), so its error is the midpoint rule's on the kernel alone,
// of order (h / l)^2 for a lattice step h = 1/8 cell, partly cancelled by normalising with the
// same lattice's plane sum: measured 2.5e-3 / l^2 at most (the cubic spline at l = 1, 2, 3, 5.5:
// 2.5e-3, 6.9e-4, 2.8e-4, 9.7e-5; the exponential kernel about half that); 4e-3 / l^2 allowed.
// A lattice shifted by half a cell puts the wall half a cell nearer or farther (a change of
// order 0.1 at the edge).
TEST(WallFraction, MatchesAPolarQuadratureOfTheCutKernel) {
  const int n = 20;
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {1.0f, 2.0f, 3.0f, 5.5f}) {
      const Grid f = wallFraction(n, kernel, l);
      double worst = 0;
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          if (std::min({i + 0.5, n - i - 0.5, j + 0.5, n - j - 0.5}) < l)  // the rest: exactly 0, tested below
            worst = std::max(worst, std::abs(f(j, i) - polarWallFraction(kernel, l, n, i, j)));
      EXPECT_LT(worst, 4e-3 / (l * l)) << "kernel " << int(kernel) << " l " << l;
    }
}

TEST(WallFraction, IsZeroBeyondTheRadiusLargerInCornersAndSymmetric) {
  const int n = 24;
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {1.0f, 3.0f, 4.5f}) {
      const Grid f = wallFraction(n, kernel, l);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double nearest = std::min({i + 0.5, n - i - 0.5, j + 0.5, n - j - 0.5});
          if (nearest >= l) EXPECT_EQ(f(j, i), 0.0f) << i << "," << j;
          else EXPECT_GT(f(j, i), 0.0f) << i << "," << j;
          // the box's mirror symmetries: x -> 1 - x, y -> 1 - y, x <-> y (exact: the lattice
          // table is mirror-symmetric, but its sums run in another order, so a few ulps)
          EXPECT_NEAR(f(j, i), f(j, n - 1 - i), 1e-6);
          EXPECT_NEAR(f(j, i), f(n - 1 - j, i), 1e-6);
          EXPECT_NEAR(f(j, i), f(i, j), 1e-6);
        }
      // the edge cell sees a little less than half its disk cut away (its centre is half a cell
      // in), the corner cell more than the edge cell, less than the two edges' shares added
      const float edge = f(n / 2, 0), corner = f(0, 0);
      EXPECT_GT(edge, 0.0f);
      EXPECT_LT(edge, 0.5f);
      EXPECT_GT(corner, edge);
      EXPECT_LT(corner, 2 * edge);
      // falling away from the wall
      for (int i = 1; i < n / 2; ++i) EXPECT_LE(f(n / 2, i), f(n / 2, i - 1));
      EXPECT_EQ(wallDensity(n, kernel, l, 2.5f)(n / 2, 0), 2.5f * edge);
    }
}

// ---- the forces -------------------------------------------------------------------------------

namespace {
GridState gridOf(const Grid& rho) {
  const Eigen::Index n = rho.rows();
  return {rho, Grid::Zero(n, n), Grid::Zero(n, n), Grid::Ones(n, n)};
}
}  // namespace

// A box full of liquid at rest (the regular fill, splatted): with rho_walls the pressure sees
// rho + rho_walls = 1 up to the lattice error everywhere, so u^{n+1} is the fall dt g alone; without,
// the splat thins towards every wall (half the disk is missing there) and the pressure pulls
// the edge cells into the walls. The bound: the imbalance with rho_walls below a tenth of the
// pull without it (measured at l = 3: 1/340 for the exponential kernel, 1/130 for the cubic
// spline; what is left is the splat's lattice of 2 x 2 against rho_walls' 8 x 8).
TEST(Forces, WallDensityCancelsTheSuctionOfTheWalls) {
  const int n = 32;
  const float l = 3, dt = 1e-3f, dx = 1.0f / n;
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline}) {
    const Points x = latticeFill(n, 2, 0, 0, 1, 1), u = Points::Zero(x.rows(), 2);
    const GridState g = splatting::normalise(splatting::splatDirect(x, u, liquidMass(kernel, l, 4), kernel, l, n));
    Forces forces;
    const Velocity with = applyForces(g, wallDensity(n, kernel, l, 1.0f), forces, dt, dx);
    const Velocity without = applyForces(g, Grid::Zero(n, n), forces, dt, dx);
    // deviation from the pure fall (0, -g dt); the walls pass zeroes the normal component of
    // the edge cells, so those are left out of the vertical comparison
    const float fall = -forces.gravity * dt;
    const double devWith = std::max(with.u.abs().maxCoeff(), (with.v.middleRows(1, n - 2) - fall).abs().maxCoeff());
    const double devWithout =
        std::max(without.u.abs().maxCoeff(), (without.v.middleRows(1, n - 2) - fall).abs().maxCoeff());
    EXPECT_LT(devWith, 0.1 * devWithout) << "kernel " << int(kernel);
    // without rho_walls the liquid near the left wall is pulled left, near the right wall right,
    // near the floor down (faster than the fall)
    EXPECT_LT(without.u(n / 2, 1), -0.1f * std::abs(fall));
    EXPECT_GT(without.u(n / 2, n - 2), 0.1f * std::abs(fall));
    EXPECT_LT(without.v(1, n / 2), 1.1f * fall);
    // the walls: no normal velocity in the edge cells
    EXPECT_EQ(with.u(n / 2, 0), 0.0f);
    EXPECT_EQ(with.v(0, n / 2), 0.0f);
  }
}

// Hydrostatics, paper form: rho = rho0 + g (H - y) / k makes -k drho/dy = g, which cancels
// gravity; the central difference of a linear ramp is exact, so in every cell whose stencil stays
// inside (the edge rows read their mirror image) u^{n+1} = 0 up to the rounding of rho (about
// 1e-7 on differences of 2 g dx / k = 3e-3: 1e-4 of g dt; 1e-3 allowed).
TEST(Forces, AHydrostaticRampIsInBalance) {
  const int n = 32;
  const float dt = 2e-3f, dx = 1.0f / n;
  Forces forces;
  forces.k = 200;
  Grid rho(n, n);
  for (int j = 0; j < n; ++j) rho.row(j).setConstant(float(1.0 + forces.gravity * (1.0 - (j + 0.5) / n) / forces.k));
  const Velocity u = applyForces(gridOf(rho), Grid(), forces, dt, dx);
  const double gdt = forces.gravity * dt;
  EXPECT_LT(u.v.middleRows(1, n - 2).abs().maxCoeff(), 1e-3 * gdt);
  EXPECT_EQ(u.u.abs().maxCoeff(), 0.0f);  // no horizontal gradient at all
  // the same ramp twice as steep pushes up with g: u^{n+1} = +g dt
  const Grid steep = 2 * (rho - 1) + 1;
  const Velocity up = applyForces(gridOf(steep), Grid(), forces, dt, dx);
  EXPECT_NEAR(up.v(n / 2, n / 2), gdt, 1e-3 * gdt);
  // and the velocity it starts with is kept
  GridState moving = gridOf(rho);
  moving.u.setConstant(0.75f), moving.v.setConstant(-0.5f);
  const Velocity kept = applyForces(moving, Grid(), forces, dt, dx);
  EXPECT_NEAR(kept.u(n / 2, n / 2), 0.75, 1e-6);
  EXPECT_NEAR(kept.v(n / 2, n / 2), -0.5, 1e-3 * gdt + 1e-6);
}

// The eos form on a horizontal ramp rho = rho0 (1 + s x), no gravity: with gamma 1, P = k (rho / rho0 - 1)
// and a = -dP/dx / rho = -k s / (rho0 (1 + s x)) exactly (the central difference of a linear P is
// exact); with gamma 3 the central difference of P = k ((1 + s x)^3 - 1) is k (3 s (1 + s x)^2
// + s^3 dx^2), also exact. Float rounding of P (|P| < 500, 3e-5) on differences of about 10: 1e-5
// relative; 1e-4 allowed. With pressure_clamp and rho below rho0 everywhere, P = 0: no force.
TEST(Forces, TheEquationOfStateFormMatchesItsClosedForm) {
  const int n = 32;
  const float dt = 1e-3f, dx = 1.0f / n;
  const double s = 0.5, rho0 = 1.25, k = 200;
  Grid rho(n, n);
  for (int i = 0; i < n; ++i) rho.col(i).setConstant(float(rho0 * (1 + s * (i + 0.5) / n)));
  for (int gamma : {1, 3}) {
    Forces forces;
    forces.pressure = Pressure::EquationOfState;
    forces.k = float(k);
    forces.gravity = 0;
    forces.eos.rho0 = float(rho0);
    forces.eos.gamma = gamma;
    const Velocity u = applyForces(gridOf(rho), Grid(), forces, dt, dx);
    for (int i = 1; i < n - 1; ++i) {
      const double x = (i + 0.5) / n, q = 1 + s * x, h = 1.0 / n;
      const double dPdx = gamma == 1 ? k * s : k * (3 * s * q * q + s * s * s * h * h);
      const double a = -dPdx / (rho0 * q);
      EXPECT_NEAR(u.u(n / 2, i), dt * a, 1e-4 * std::abs(dt * a)) << "gamma " << gamma << " i " << i;
      EXPECT_EQ(u.v(n / 2, i), 0.0f);
    }
  }
  Forces clamped;
  clamped.pressure = Pressure::EquationOfState;
  clamped.gravity = 0;
  clamped.eos.rho0 = 2.0f;  // every cell below it
  clamped.eos.clamp = true;
  const Velocity none = applyForces(gridOf(rho), Grid(), clamped, dt, dx);
  EXPECT_EQ(none.u.abs().maxCoeff(), 0.0f);
}

// The eos form at a sharp edge (what a splat radius of one cell makes at the liquid's surface):
// liquid compressed to 1.4 rho0 in the left half, nothing in the right. Gamma 1, clamped: P =
// 0.4 k in the liquid, 0 beyond. The first empty cell sees the centred difference -0.4 k / (2 dx)
// and is pushed as a cell at rest density, a = 0.4 k / (2 dx rho0), not divided by its own
// density of zero; a thin cell (half rho0) the same. The last liquid cell divides by its 1.4
// rho0. Float rounding of P = 80 over a difference of 80: 1e-6 relative; 1e-5 allowed.
TEST(Forces, AnEmptyCellBesideCompressedLiquidIsPushedAsTheLiquidIs) {
  const int n = 16;
  const float dt = 1e-3f, dx = 1.0f / n;
  const double rho0 = 1.25, k = 200;
  Forces forces;
  forces.pressure = Pressure::EquationOfState;
  forces.k = float(k);
  forces.gravity = 0;
  forces.eos.rho0 = float(rho0);
  forces.eos.gamma = 1;
  forces.eos.clamp = true;
  for (double thin : {0.0, 0.5}) {
    Grid rho = Grid::Constant(n, n, float(thin * rho0));
    rho.leftCols(n / 2).setConstant(float(1.4 * rho0));
    const Velocity u = applyForces(gridOf(rho), Grid(), forces, dt, dx);
    const double atRest = dt * 0.4 * k / (2 * dx * rho0);
    EXPECT_NEAR(u.u(n / 2, n / 2), atRest, 1e-5 * atRest) << "the first cell beyond the edge, at " << thin << " rho0";
    EXPECT_NEAR(u.u(n / 2, n / 2 - 1), atRest / 1.4, 1e-5 * atRest) << "the last liquid cell";
    EXPECT_EQ(u.u(n / 2, n / 2 + 2), 0.0f) << "two cells beyond the edge: no pressure on either side";
  }
}

// rho_walls counts in the eos form as in the paper's: a uniform rho0 - rho_walls with rho_walls
// added back is uniform, so no force; the sound speeds are sqrt(k rho) and chapter 02's.
TEST(Forces, WallDensityAndSoundSpeedInBothForms) {
  const int n = 24;
  const Grid walls = wallDensity(n, Kernel::Exponential, 3, 1.0f);
  const Grid rho = Grid::Ones(n, n) - walls;
  for (Pressure p : {Pressure::Paper, Pressure::EquationOfState}) {
    Forces forces;
    forces.pressure = p;
    forces.gravity = 0;
    const Velocity u = applyForces(gridOf(rho), walls, forces, 1e-3f, 1.0f / n);
    // 1 - f + f rounds to 1 within an ulp: a difference of 1e-7 over 2 dx, times k dt
    EXPECT_LT(u.u.abs().maxCoeff(), 1e-5) << int(p);
    EXPECT_LT(u.v.abs().maxCoeff(), 1e-5) << int(p);
    const Velocity pulled = applyForces(gridOf(rho), Grid(), forces, 1e-3f, 1.0f / n);
    EXPECT_GT(pulled.u.abs().maxCoeff(), 1e-2) << int(p);  // and without it, the pull
  }
  Forces paper;
  paper.k = 200;
  EXPECT_NEAR(soundSpeed(paper, 1.0), std::sqrt(200.0), 1e-9);
  EXPECT_NEAR(soundSpeed(paper, 1.21), 1.1 * std::sqrt(200.0), 1e-9);
  Forces eos = paper;
  eos.pressure = Pressure::EquationOfState;
  eos.eos.rho0 = 2;
  eos.eos.gamma = 3;
  // c = sqrt(k gamma / rho0) (rho / rho0)^((gamma - 1) / 2): sqrt(300) at rho0, and
  // (1.5)^1 times that at 1.5 rho0
  EXPECT_NEAR(soundSpeed(eos, 2.0), std::sqrt(300.0), 1e-9);
  EXPECT_NEAR(soundSpeed(eos, 3.0), 1.5 * std::sqrt(300.0), 1e-9);
}

TEST(Twin, AcousticDensityCountsOnlyTheCellsTheLiquidReaches) {
  Grid rho = Grid::Zero(4, 4), walls = Grid::Constant(4, 4, 0.25f), extra = Grid::Zero(4, 4);
  rho(1, 1) = 1.0f;
  rho(1, 2) = 0.5f;
  extra(1, 2) = 0.75f;  // where the liquid is: counted
  extra(3, 3) = 9.0f;   // deep in an obstacle, no liquid: not
  EXPECT_FLOAT_EQ(float(acousticDensity(rho, walls, extra)), 1.5f) << "0.5 + 0.25 + 0.75 at (1, 2)";
  EXPECT_FLOAT_EQ(float(acousticDensity(rho, Grid(), Grid())), 1.0f) << "no walls, no extra";
  EXPECT_EQ(acousticDensity(Grid::Zero(4, 4), walls, extra), 0.0) << "no liquid: nothing";
}

// ---- the rest density -------------------------------------------------------------------------

TEST(RestDensity, TheMeanOverTheCellsInsideTheLiquid) {
  const int n = 8;
  Grid rho = Grid::Zero(n, n), walls = Grid::Zero(n, n);
  rho.block(0, 0, 2, 4).setConstant(1.0f);  // 8 cells at 1, with 0.5 walls under half of them
  walls.block(0, 0, 1, 4).setConstant(0.5f);
  rho(5, 5) = 1.4f;                        // at least 0.9 of the top (1.5 x 0.9 = 1.35): counted
  rho(6, 6) = 1.3f;                        // below it: not counted, nor the four cells at 1.0
  EXPECT_FLOAT_EQ(restDensityOf(rho, walls), (4 * 1.5f + 1.4f) / 5);
  rho(6, 6) = 1.36f;  // now counted
  EXPECT_FLOAT_EQ(restDensityOf(rho, walls), (4 * 1.5f + 1.4f + 1.36f) / 6);
  EXPECT_EQ(restDensityOf(Grid::Zero(n, n), Grid::Zero(n, n)), 1.0f);  // nothing splatted yet
}

// The independent answer: the units make a uniform fill splat 1 (liquidMass), so the rest
// density measured from the dam break's seeded column (jittered, 8 a cell, 64^2, radius 3) must be
// 1 to within the seeding's noise. Measured: 0.9997 (the 0.5-of-the-top rule gave 0.958: the cells
// under the surface, which the kernel reaches only in part, pulled it down 4 %, and the liquid then
// started squeezed 4 % above its rest density and burst outwards). 2 % allowed.
TEST(RestDensity, TheSeededColumnSplatsTheUnitsRestDensity) {
  const int n = 64, perCell = 8;
  const float l = 3;
  const Points x = splatting::seedParticles([](double px, double py) { return px < 0.25 && py < 0.5; }, n, perCell, 1, 1 << 20);
  const splatting::Splat s = splatting::splatDirect(x, Points::Zero(x.rows(), 2), liquidMass(Kernel::Exponential, l, perCell),
                                                    Kernel::Exponential, l, n);
  EXPECT_NEAR(restDensityOf(s.density, wallDensity(n, Kernel::Exponential, l, 1.0f)), 1.0, 0.02);
}

// ---- the blend over the particles and the move's order -----------------------------------------

// Grids linear in x and y, which the bilinear sample reproduces exactly between cell centres:
// each particle's blend must read both at its own position (in cells: x n).
TEST(Blend, EachParticleReadsBothGridsWhereItIs) {
  const int n = 16;
  Velocity before{Grid(n, n), Grid(n, n)}, after{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
      before.u(j, i) = x, before.v(j, i) = y;
      after.u(j, i) = 2 * x + y, after.v(j, i) = -y;
    }
  Points pos(3, 2), vel(3, 2);
  pos << 0.3f, 0.6f, 0.5f, 0.5f, 0.81f, 0.22f;
  vel << 1.0f, -1.0f, 0.0f, 0.0f, 0.5f, 2.0f;
  const Points start = vel;
  for (float r : {0.0f, 0.05f, 1.0f}) {
    vel = start;
    blend(pos, vel, before, after, r, n);
    for (int p = 0; p < 3; ++p) {
      const double x = pos(p, 0), y = pos(p, 1);
      const double pic[2] = {2 * x + y, -y}, change[2] = {(2 * x + y) - x, -y - y};
      for (int c = 0; c < 2; ++c)
        EXPECT_NEAR(vel(p, c), r * pic[c] + (1 - r) * (start(p, c) + change[c]), 1e-5) << "r " << r << " p " << p;
    }
  }
}

namespace {
// Solid rotation at omega about the centre: u = omega (-(y - 1/2), x - 1/2), exact under the
// bilinear sample (it is linear) away from the edge cells.
Velocity rotation(int n, float omega) {
  Velocity u{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      u.u(j, i) = -omega * ((j + 0.5f) / n - 0.5f);
      u.v(j, i) = omega * ((i + 0.5f) / n - 0.5f);
    }
  return u;
}

// The slope of log(error) against log(dt), least squares.
double order(const std::vector<double>& dt, const std::vector<double>& error) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = double(dt.size());
  for (size_t k = 0; k < dt.size(); ++k) {
    const double x = std::log(dt[k]), y = std::log(error[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}
}  // namespace

// A quarter turn of a solid rotation in 4, 8, 16, 32 steps: the midpoint rule's error falls as
// dt^2, Euler's as dt (Euler leaves the circle on its tangent; an rk2 that took its midpoint a
// whole step ahead would be first order too). Errors here are 1e-4 and more, against float
// rounding of 1e-6 over 32 steps, so the fitted order is within 0.15 of the true one.
TEST(Move, Rk2IsSecondOrderAndEulerFirstOnASolidRotation) {
  const int n = 64;
  const float omega = float(2 * kPi);
  const Velocity u = rotation(n, omega);
  const double turn = 0.25;  // seconds: a quarter turn at one turn a second
  for (Integrator integrator : {Integrator::RK2, Integrator::Euler}) {
    std::vector<double> dts, errors;
    for (int steps : {4, 8, 16, 32}) {
      const float dt = float(turn / steps);
      Vec2 x = {0.7f, 0.5f};
      for (int s = 0; s < steps; ++s) x = moveParticle(x, u, dt, n, integrator);
      dts.push_back(dt);
      errors.push_back(std::hypot(x.x - 0.5, x.y - 0.7));  // (0.7, 0.5) turned by 90 degrees
    }
    const double p = order(dts, errors);
    EXPECT_NEAR(p, integrator == Integrator::RK2 ? 2.0 : 1.0, 0.15) << "integrator " << int(integrator);
  }
}

// move() is moveParticle for every row, and moves nothing else.
TEST(Move, EveryParticleOfTheSet) {
  const int n = 32;
  const Velocity u = rotation(n, 3.0f);
  Points x(4, 2);
  x << 0.2f, 0.3f, 0.5f, 0.5f, 0.9f, 0.1f, 0.001f, 0.999f;
  for (Integrator integrator : {Integrator::RK2, Integrator::Euler}) {
    Points moved = x;
    move(moved, u, 0.01f, n, integrator);
    for (int p = 0; p < 4; ++p) {
      const Vec2 one = moveParticle({x(p, 0), x(p, 1)}, u, 0.01f, n, integrator);
      EXPECT_EQ(moved(p, 0), one.x);
      EXPECT_EQ(moved(p, 1), one.y);
    }
  }
}

// ---- the whole step: free fall ----------------------------------------------------------------

// One particle alone in the box, no pressure (k = 0): its splat's velocity is its own in every
// cell it reaches, the forces add -g dt, so with any r it falls freely: after N steps
// v = -g N dt, and moved through u^{n+1} each step, y = y0 - g dt^2 N (N + 1) / 2. Then it comes
// to the floor and stays above the centre of the edge cells: the walls pass zeroes v there, and
// the bilinear sample of u^{n+1} falls to that zero at y = dx / 2, so a particle moving through
// the grid slows to a stop on that line (the liquid's floor is the edge cells' centres).
TEST(Step, ALoneParticleFallsFreelyAndLands) {
  const int n = 32;
  for (float r : {0.0f, 0.05f, 1.0f})
    for (Integrator integrator : {Integrator::RK2, Integrator::Euler}) {
      StepOptions o;
      o.forces.k = 0;
      o.r = r;
      o.integrator = integrator;
      o.dt = 2e-3f;
      o.mass = liquidMass(o.kernel, o.radius, 1);
      Points x(1, 2), u = Points::Zero(1, 2);
      x << 0.4f, 0.9f;
      const int steps = 100;  // 0.2 s: 0.196 domain units down
      for (int s = 0; s < steps; ++s) step(x, u, Grid::Zero(n, n), o, n);
      const double g = o.forces.gravity, dt = o.dt;
      // 100 float steps, each rounding at 1e-7 relative: 1e-5 at most; 1e-4 allowed
      EXPECT_NEAR(u(0, 1), -g * steps * dt, 1e-4) << "r " << r;
      EXPECT_NEAR(x(0, 1), 0.9 - g * dt * dt * steps * (steps + 1) / 2, 1e-4) << "r " << r;
      EXPECT_NEAR(x(0, 0), 0.4, 1e-6);
      EXPECT_NEAR(u(0, 0), 0.0, 1e-6);
      for (int s = 0; s < 400; ++s) step(x, u, Grid::Zero(n, n), o, n);
      const double dx = 1.0 / n;
      EXPECT_GE(x(0, 1), 0.5 * dx) << "r " << r;
      EXPECT_LT(x(0, 1), 1.0 * dx) << "r " << r;  // in the edge cells' upper half, landed
      EXPECT_GT(u(0, 1), -0.5 * g * dt * 2) << "r " << r;  // the fall stopped
    }
}

// The step's grids: before is the splat (density, u^n), after u^{n+1} with the walls applied.
TEST(Step, ReturnsTheSplatAndTheNewVelocity) {
  const int n = 24;  // a block 19 cells wide: its middle is 9 cells from its edges, l = 3
  Points x = latticeFill(n, 2, 0.1, 0.1, 0.9, 0.9), u = Points::Constant(x.rows(), 2, 0.25f);
  StepOptions o;
  o.mass = liquidMass(o.kernel, o.radius, 4);
  const Grid walls = wallDensity(n, o.kernel, o.radius, 1.0f);
  const StepResult s = step(x, u, walls, o, n);
  // the middle of the block: density 1 (the lattice error, 1 %, as above), u^n = 0.25 on both
  // axes; u^{n+1} = u^n - g dt there: the regular fill's density is the same in every cell
  // away from the block's edges, so no gradient (the rounding of rho, 1e-7 / dx k dt: 1e-4)
  EXPECT_NEAR(s.before.density(n / 2, n / 2), 1.0, 0.01);
  EXPECT_NEAR(s.before.u(n / 2, n / 2), 0.25, 1e-6);
  EXPECT_NEAR(s.after.v(n / 2, n / 2), 0.25 - o.forces.gravity * o.dt, 1e-3);
  EXPECT_EQ(s.after.u(n / 2, 0), 0.0f);  // walls applied
  // jacobi > 0 projects: the divergence of u^{n+1} falls
  StepOptions p = o;
  p.jacobi = 40;
  Points x2 = latticeFill(n, 2, 0.1, 0.1, 0.9, 0.9), u2 = Points::Constant(x2.rows(), 2, 0.25f);
  const StepResult q = step(x2, u2, walls, p, n);
  EXPECT_LT(density_pressure::divergenceL2(q.after, 1.0f / n), 0.5 * density_pressure::divergenceL2(s.after, 1.0f / n));
}

// ---- the emitters -----------------------------------------------------------------------------

// 2.5 particles a step: 2, 3, 2, 3 ... (the half carried), floor(2.5 k) after k steps; all inside
// the disk with the emitter's velocity; uniform in it (the mean of s^2 / R^2 is 1/2 for a
// uniform disk, 1/3 if the radius were drawn uniform: 400 samples of a quantity of spread
// 0.29 give a mean within 0.05 of 1/2 with a margin of 3.4 sigma).
TEST(Emit, CountsCarriesPlacesInsideTheDiskAndReproduces) {
  Emitter e;
  e.x = 0.4, e.y = 0.8, e.radius = 0.05, e.u = 0.5, e.v = -1.0, e.rate = 2500;
  const double dt = 1e-3;
  std::vector<double> owed;
  std::uint64_t rng = 42;
  size_t total = 0;
  double r2 = 0;
  for (int k = 1; k <= 160; ++k) {
    const Emission out = emit({e}, owed, dt, 1000000, rng);
    total += size_t(out.positions.rows());
    EXPECT_EQ(total, size_t(std::floor(2.5 * k + 1e-9))) << "step " << k;
    EXPECT_FALSE(out.full);
    EXPECT_EQ(out.velocities.rows(), out.positions.rows());
    for (Eigen::Index p = 0; p < out.positions.rows(); ++p) {
      const double s = std::hypot(out.positions(p, 0) - e.x, out.positions(p, 1) - e.y);
      EXPECT_LE(s, e.radius * (1 + 1e-5));
      r2 += s * s / (e.radius * e.radius);
      EXPECT_EQ(out.velocities(p, 0), 0.5f);
      EXPECT_EQ(out.velocities(p, 1), -1.0f);
    }
  }
  EXPECT_NEAR(r2 / double(total), 0.5, 0.05);
  // the same seed, the same particles; another seed, others
  std::vector<double> o1, o2, o3;
  std::uint64_t s1 = 7, s2 = 7, s3 = 8;
  const Emission a = emit({e}, o1, 0.01, 100, s1), b = emit({e}, o2, 0.01, 100, s2), c = emit({e}, o3, 0.01, 100, s3);
  EXPECT_TRUE((a.positions == b.positions).all());
  EXPECT_EQ(s1, s2);
  EXPECT_FALSE((a.positions == c.positions).all());
  EXPECT_NE(s1, 7u);  // the state moved on
}

// Room for fewer than are due: exactly the room is used, `full` is set, and never more.
TEST(Emit, RespectsTheRoomAndSaysWhenFull) {
  Emitter a, b;
  a.rate = 3000, b.rate = 2000, b.x = 0.2;
  std::vector<double> owed;
  std::uint64_t rng = 1;
  const Emission enough = emit({a, b}, owed, 1e-3, 5, rng);  // 3 + 2 due, 5 of room
  EXPECT_EQ(enough.positions.rows(), 5);
  EXPECT_FALSE(enough.full);
  const Emission tight = emit({a, b}, owed, 1e-3, 4, rng);  // 5 due, 4 of room
  EXPECT_EQ(tight.positions.rows(), 4);
  EXPECT_TRUE(tight.full);
  const Emission none = emit({a, b}, owed, 1e-3, 0, rng);
  EXPECT_EQ(none.positions.rows(), 0);
  EXPECT_TRUE(none.full);
  // nothing due, nothing full: a rate that owes less than one
  Emitter slow;
  slow.rate = 100;
  std::vector<double> o;
  const Emission quiet = emit({slow}, o, 1e-3, 0, rng);
  EXPECT_EQ(quiet.positions.rows(), 0);
  EXPECT_FALSE(quiet.full);
  EXPECT_NEAR(o[0], 0.1, 1e-12);
}

// ---- what the tests and the book measure -------------------------------------------------------

TEST(Measures, SurgeFrontIsThe99thPercentileOfTheLowParticles) {
  // 1000 low particles at x = 0.001 ... 1.000 (shuffled), and 50 higher up far to the right
  Points x(1050, 2);
  for (int k = 0; k < 1000; ++k) x(k, 0) = float(((k * 389) % 1000 + 1) / 1000.0), x(k, 1) = 0.01f;
  for (int k = 1000; k < 1050; ++k) x(k, 0) = 0.999f, x(k, 1) = 0.3f;
  // rank ceil(0.99 * 1000) = 990: x = 0.990
  EXPECT_FLOAT_EQ(float(surgeFront(x, 0.0625)), 0.990f);
  // the band counts: raise it over the 50 and they are the top 50 of 1050 (rank 1040 is one of them)
  EXPECT_FLOAT_EQ(float(surgeFront(x, 0.5)), 0.999f);
  EXPECT_EQ(surgeFront(x, 0.005), 0.0);  // none that low
  Points one(1, 2);
  one << 0.3f, 0.0f;
  EXPECT_FLOAT_EQ(float(surgeFront(one, 0.1)), 0.3f);
}

TEST(Measures, EnergiesOfHandMadeSets) {
  Points u(2, 2), x(2, 2);
  u << 3, 4, 1, 0;
  x << 0.5f, 0.25f, 0.1f, 0.75f;
  EXPECT_DOUBLE_EQ(particleKineticEnergy(u, 2.0f), 0.5 * 2 * (25 + 1));
  EXPECT_NEAR(potentialEnergy(x, 2.0f, 9.81f), 2 * 9.81 * 1.0, 1e-5);
  EXPECT_EQ(potentialEnergy(x, 2.0f, 0.0f), 0.0);
}

// The liquid's mass is the splat's units: 1 / (ppc l^2 kernelIntegral).
TEST(Mass, ClosedForm) {
  EXPECT_NEAR(liquidMass(Kernel::Exponential, 3, 8), 1.0 / (8 * 9 * 2 * kPi * (kE - 2.5) / (kE - 1)), 1e-8);
  EXPECT_NEAR(liquidMass(Kernel::CubicSpline, 2, 4), 1.0 / (4 * 4 * 7 * kPi / 40), 1e-8);
}
