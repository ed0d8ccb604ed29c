// Chapter 04 against answers that do not come from its code: the kernels written here from their
// formulas ([GV12] eq. 8; the cubic B-spline of Monaghan & Lattanzio 1985), sums over the cell
// centres done here in double, the velocity a weighted average must reproduce, the integral of
// W over the plane, and what integer addition promises that float addition does not. The CPU
// twin (splatting_test.cpp) checks that the GPU does what the CPU does; these check the physics
// of both, for every method: the rasterizer, float atomics, fixed-point atomics and the gather.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "gl/paths.h"
#include "splatting.h"
#include "support/gl_environment.h"
#include "support/solver_fixture.h"

using namespace splatting;
using sf::cpu::Grid;

namespace {

constexpr double kE = 2.718281828459045;
constexpr double kPi = 3.141592653589793;
constexpr int kN = 64;  // the fixture's resolution

// The kernels from their definitions, in double, r and l in cells.
double paperW(double r, double l) { return r < l ? (std::exp(1 - r / l) - 1) / (kE - 1) : 0.0; }
double cubicW(double r, double l) {
  const double q = 2 * r / l;  // Monaghan's M4 on [0, 2), scaled to W(0) = 1 and support l
  if (q >= 2) return 0.0;
  return q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2 - q) * (2 - q) * (2 - q);
}
double formulaW(const std::string& kernel, double r, double l) { return kernel == "cubic" ? cubicW(r, l) : paperW(r, l); }

// Each method the chapter has, as the parameters choose it.
struct Way {
  std::string label;
  Method method;
  std::string atomics;  // the `atomics` parameter ("" for the rasterizer)
};
const std::vector<Way> kWays = {{"rasterizer", Method::Rasterizer, ""},
                                {"float atomics", Method::Atomics, "float"},
                                {"fixed-point atomics", Method::Atomics, "fixed"},
                                {"gather", Method::Gather, ""}};

struct Fixture : sf::test::SolverFixture<Splatting> {
  explicit Fixture(std::vector<std::string> sets = {}) : SolverFixture(declareParameters, withStill(sets)) {}
  static std::vector<std::string> withStill(std::vector<std::string> sets) {
    sets.insert(sets.begin(), "motion=still");
    return sets;
  }
};

// Whether this context can run a way; the reason when it cannot, said once per test (llvmpipe
// has all three: a context without them tests fewer, and says so).
bool available(Splatting& sim, const Way& way, std::string* why) {
  if (way.method == Method::Rasterizer) return true;
  if (!sim.atomics().compute) *why = "no compute shaders: " + sim.atomics().why;  // atomics and gather
  else if (way.atomics == "float" && !sim.atomics().floatAdd) *why = "no GL_NV_shader_atomic_float";
  else return true;
  static std::string said;
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  if (said != test + way.label) std::printf("[   NOTE   ] %s not tested here: %s\n", way.label.c_str(), why->c_str());
  said = test + way.label;
  return false;
}

// The splat of `x`, `u` by `way`, with the solver's parameters as they are.
GridState splatBy(Fixture& f, Splatting& sim, const Way& way, const Points& x, const Points& u, Splat* sums = nullptr) {
  if (!way.atomics.empty()) f.params.assign("atomics=" + way.atomics);
  sim.setParticles(x, u);
  sim.splat(way.method);
  if (sums) *sums = sim.readSplat();
  return sim.readGrid();
}

// The sums of the splat at every cell centre, here, in double: what each cell must hold.
struct Expected {
  std::vector<double> weight, momentumU, momentumV, reach;  // reach: how many particles have W > 0 there
  double at(const std::vector<double>& v, int i, int j) const { return v[size_t(j) * kN + i]; }
};
Expected expectedSums(const Points& x, const Points& u, const std::string& kernel, double l) {
  Expected e;
  for (auto* v : {&e.weight, &e.momentumU, &e.momentumV, &e.reach}) v->assign(size_t(kN) * kN, 0.0);
  for (int p = 0; p < x.rows(); ++p) {
    const double px = double(x(p, 0)) * kN, py = double(x(p, 1)) * kN;  // in cells
    // Only the cells within l + 1 of the particle can be reached (the rest would add W = 0).
    const int i0 = int(std::max(0.0, std::floor(px - l - 1))), i1 = int(std::min(kN - 1.0, std::ceil(px + l + 1)));
    const int j0 = int(std::max(0.0, std::floor(py - l - 1))), j1 = int(std::min(kN - 1.0, std::ceil(py + l + 1)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double r = std::hypot(i + 0.5 - px, j + 0.5 - py);
        const double w = formulaW(kernel, r, l);
        if (w <= 0) continue;
        const size_t k = size_t(j) * kN + i;
        e.weight[k] += w, e.momentumU[k] += w * u(p, 0), e.momentumV[k] += w * u(p, 1), e.reach[k] += 1;
      }
  }
  return e;
}

// N particles: positions in cells converted to domain units.
Points inCells(const std::vector<std::pair<double, double>>& cells) {
  Points x(Eigen::Index(cells.size()), 2);
  for (size_t p = 0; p < cells.size(); ++p) x(Eigen::Index(p), 0) = float(cells[p].first / kN), x(Eigen::Index(p), 1) = float(cells[p].second / kN);
  return x;
}

Points constantVelocity(Eigen::Index n, float u, float v) {
  Points out(n, 2);
  out.col(0).setConstant(u);
  out.col(1).setConstant(v);
  return out;
}

// Uniform positions in [lo, hi)^2 (domain units) from a fixed generator, velocities in [-1, 1).
void randomParticles(int n, double lo, double hi, unsigned seed, Points* x, Points* u) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(lo, hi), vel(-1, 1);
  *x = Points(n, 2), *u = Points(n, 2);
  for (int p = 0; p < n; ++p) (*x)(p, 0) = float(pos(rng)), (*x)(p, 1) = float(pos(rng)), (*u)(p, 0) = float(vel(rng)), (*u)(p, 1) = float(vel(rng));
}

bool finite(const Grid& g) { return g.isFinite().all(); }

}  // namespace

// ---- one particle: the splat is the kernel ------------------------------------------------------

// One particle away from the walls, off the cell centres, with a velocity: at every cell the
// weight is W(r, l) from the formula, the density m W, the momentum W u, and the velocity u
// wherever W reaches the guard (0 elsewhere). For both kernels, radii from 1 to 6 (a fraction
// too), every method. Tolerance 2e-5: the shader's distance in fp32 from positions ~30 cells
// (a few 1e-6 cells, times |dW/dr| <= 1.6/l) and its exp (a few ulps of 1); fixed point adds
// at most half its unit, 1/(2 * 65536) = 7.6e-6, per contribution. A wrong kernel (W without
// its -1, r/l scaled by 2, the cubic's second piece for the first, no clamp at r = l), a radius
// in domain units or a cell-centre offset of half a cell are all off by 1e-2 or more.
TEST(SplatPhysics, OneParticleSplatsTheKernelAtTheCellCentres) {
  const Points x = inCells({{20.3, 30.7}});
  const Points u = constantVelocity(1, 0.25f, -0.5f);
  for (const std::string kernel : {"exponential", "cubic"})
    for (const double l : {1.0, 2.5, 3.0, 6.0}) {
      Fixture f({"kernel=" + kernel, "radius=" + std::to_string(l), "mass=0.75"});
      auto sim = f.make();
      const double mass = f.params.number("mass");
      const Expected e = expectedSums(x, u, kernel, l);
      for (const Way& way : kWays) {
        std::string why;
        if (!available(*sim, way, &why)) continue;
        Splat sums;
        const GridState g = splatBy(f, *sim, way, x, u, &sums);
        const std::string what = way.label + ", " + kernel + " kernel, l = " + std::to_string(l);
        int reached = 0, bad = 0;
        for (int j = 0; j < kN; ++j)
          for (int i = 0; i < kN; ++i) {
            const double w = e.at(e.weight, i, j);
            reached += w > 0;
            const bool ok = std::abs(sums.weight(j, i) - w) <= 2e-5 && std::abs(sums.density(j, i) - mass * w) <= 2e-5 &&
                            std::abs(sums.momentumU(j, i) - 0.25 * w) <= 2e-5 && std::abs(sums.momentumV(j, i) + 0.5 * w) <= 2e-5 &&
                            std::abs(g.density(j, i) - mass * w) <= 2e-5 && std::abs(g.weight(j, i) - w) <= 2e-5;
            if (!ok && bad++ < 3)
              ADD_FAILURE() << what << ": cell (" << i << ", " << j << ") at r = " << std::hypot(i + 0.5 - 20.3, j + 0.5 - 30.7)
                            << " cells: weight " << sums.weight(j, i) << " (W = " << w << "), density " << sums.density(j, i)
                            << " (m W = " << mass * w << "), momentum (" << sums.momentumU(j, i) << ", " << sums.momentumV(j, i)
                            << ") (W u = (" << 0.25 * w << ", " << -0.5 * w << "))";
            // The velocity: the particle's own wherever its weight passes the guard (away from
            // the guard by 1e-5, where the rounding above cannot put it on the other side).
            if (w >= kWeightGuard + 1e-5) {
              EXPECT_NEAR(g.u(j, i), 0.25, 2e-5 / w + 1e-6) << what << ": cell (" << i << ", " << j << "), W = " << w;
              EXPECT_NEAR(g.v(j, i), -0.5, 2e-5 / w + 1e-6) << what << ": cell (" << i << ", " << j << "), W = " << w;
            } else if (w < kWeightGuard - 1e-5) {
              EXPECT_EQ(g.u(j, i), 0.0f) << what << ": cell (" << i << ", " << j << "), W = " << w << " is below the guard";
              EXPECT_EQ(g.v(j, i), 0.0f) << what << ": cell (" << i << ", " << j << "), W = " << w << " is below the guard";
            }
          }
        EXPECT_EQ(bad, 0) << what << ": " << bad << " cells differ from the kernel";
        // The disk of radius l holds about pi l^2 centres: the splat reached the cells it should.
        EXPECT_GT(reached, 2) << what;
      }
    }
}

// ---- totals: every particle adds the same, whatever the method --------------------------------

// N particles at the same place inside their cells, whole cells apart, with their disks inside
// the grid: each adds exactly S = m sum over the cell centres of W(r, l), computed here, so the
// total density is N m S — proportional to N — for every method. Float sums of a few thousand
// terms of ~1: relative rounding ~1e-6 (1e-5 allowed); fixed point adds at most half a unit,
// 7.6e-6, per contribution (N ~ 28 per particle here), so N * 28 * 7.6e-6 is added to the
// allowance. A splat that loses particles, counts one twice, or weights by the wrong mass
// fails by a whole S.
TEST(SplatPhysics, TotalMassIsProportionalToTheParticleCountForEveryMethod) {
  const double l = 3;
  double perParticle = 0;  // sum of W over the cell centres for a particle at (0.3, 0.7) in its cell
  for (int j = -8; j <= 8; ++j)
    for (int i = -8; i <= 8; ++i) perParticle += paperW(std::hypot(i + 0.5 - 0.3, j + 0.5 - 0.7), l);
  // ...which is close to the integral of W over the plane, 2 pi l^2 (e - 5/2)/(e - 1) (the book's
  // formula): within 1 % at l = 3. A kernel with the wrong normalisation misses it by far more.
  EXPECT_NEAR(perParticle / (2 * kPi * l * l * (kE - 2.5) / (kE - 1)), 1.0, 0.01);

  Fixture f({"kernel=exponential", "radius=3", "mass=0.5"});
  auto sim = f.make();
  const double mass = f.params.number("mass");
  for (const Way& way : kWays) {
    std::string why;
    if (!available(*sim, way, &why)) continue;
    for (int side : {1, 3, 9}) {  // 1, 9 and 81 particles, 6 cells apart, from cell (8, 8)
      std::vector<std::pair<double, double>> cells;
      for (int a = 0; a < side; ++a)
        for (int b = 0; b < side; ++b) cells.push_back({8 + 6 * a + 0.3, 8 + 6 * b + 0.7});
      const Points x = inCells(cells);
      const GridState g = splatBy(f, *sim, way, x, constantVelocity(x.rows(), 0.1f, 0.2f));
      const double n = double(cells.size()), total = g.density.cast<double>().sum();
      const double allowed = 1e-5 * n * mass * perParticle + (way.atomics == "fixed" ? n * 30 * 7.7e-6 : 0);
      EXPECT_NEAR(total, n * mass * perParticle, allowed) << way.label << ", " << n << " particles";
    }
  }
}

// Two thousand particles at random (over one another, with velocities): the methods splat the
// same total, and it is the sum over particles and cells computed here in double. 1e-5
// relative for float sums; fixed point adds its half unit per contribution of m W (~2000 x 28
// of them: 0.43 at most, over a total of ~2000 x 5 x 0.5).
TEST(SplatPhysics, EveryMethodSplatsTheSameTotal) {
  Points x, u;
  randomParticles(2000, 0.2, 0.8, 11, &x, &u);
  Fixture f({"kernel=cubic", "radius=3", "mass=0.5"});
  auto sim = f.make();
  const Expected e = expectedSums(x, u, "cubic", 3);
  const double want = 0.5 * std::accumulate(e.weight.begin(), e.weight.end(), 0.0);
  const double contributions = std::accumulate(e.reach.begin(), e.reach.end(), 0.0);
  for (const Way& way : kWays) {
    std::string why;
    if (!available(*sim, way, &why)) continue;
    const GridState g = splatBy(f, *sim, way, x, u);
    const double total = g.density.cast<double>().sum();
    EXPECT_NEAR(total, want, 1e-5 * want + (way.atomics == "fixed" ? contributions * 0.5 / 65536 : 0)) << way.label;
  }
}

// A region filled evenly, away from its edges, splats rho = m ppc l^2 * integral of W over the
// unit disk: 2 pi (e - 5/2)/(e - 1) for the paper's kernel, 7 pi / 40 for the cubic (each worked
// out by hand on the book page). Jittered particles, 4 a cell, l = 3: the cell-to-cell noise is
// ~1.4 % (the book's table) and the mean over the 24 x 24 interior cells averages it to ~0.1 %;
// each particle's sum over the cell centres is within 0.7 % of the integral. 1 % allowed. A
// kernel scaled to the wrong support (q = r/l for the cubic's 2r/l) misses by 30 % or more.
TEST(SplatPhysics, UniformFillSplatsTheKernelsIntegral) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0, 1);
  std::vector<std::pair<double, double>> cells;
  for (int j = 12; j < 52; ++j)
    for (int i = 12; i < 52; ++i)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) cells.push_back({i + (a + jitter(rng)) / 2, j + (b + jitter(rng)) / 2});
  const Points x = inCells(cells);
  const Points u = constantVelocity(x.rows(), 0, 0);
  for (const std::string kernel : {"exponential", "cubic"}) {
    const double integral = kernel == "cubic" ? 7 * kPi / 40 : 2 * kPi * (kE - 2.5) / (kE - 1);
    Fixture f({"kernel=" + kernel, "radius=3", "mass=1"});
    auto sim = f.make();
    for (const Way& way : kWays) {
      std::string why;
      if (!available(*sim, way, &why)) continue;
      const GridState g = splatBy(f, *sim, way, x, u);
      const double mean = g.density.block(20, 20, 24, 24).cast<double>().mean();  // 8 cells from the fill's edge
      EXPECT_NEAR(mean / (4 * 9 * integral), 1.0, 0.01) << way.label << ", " << kernel << ": mean density " << mean;
    }
  }
}

// ---- velocity: a weighted average, guarded ------------------------------------------------------

// Particles that all move with one velocity u0 give exactly u0 wherever the weight reaches the
// guard, whatever their number and places, and 0 (never NaN or Inf) where it does not: the
// average of equal values is that value. With u0 = (0.5, -0.25), a power of two times W is
// exact in fp32 and the rasterizer adds W and W u0 in one blend, in the same order, so its
// quotient is u0 to the bit. The other methods: float atomics may add the two sums in different
// orders (a few ulps each, relative ~1e-6 over K terms); fixed point rounds W and W u0 apart, so
// |u - u0| <= K (1 + |u0|) / (2 S w) at a cell of weight w that K particles reach (S = 65536):
// up to 1e-2 near the guard, which this bound follows cell by cell.
TEST(SplatPhysics, UniformVelocityIsReproducedAboveTheGuardAndZeroBelow) {
  Points x, unused;
  randomParticles(300, 0.3, 0.6, 5, &x, &unused);  // a patch of 19 x 19 cells and empty cells around it
  for (const auto& [u0, v0] : {std::pair<float, float>{0.5f, -0.25f}, {0.3f, -0.45f}}) {
    const Points u = constantVelocity(x.rows(), u0, v0);
    Fixture f({"kernel=exponential", "radius=2", "mass=0.3"});  // m != 1: a velocity divided by the density is wrong
    auto sim = f.make();
    const Expected e = expectedSums(x, u, "exponential", 2);
    for (const Way& way : kWays) {
      std::string why;
      if (!available(*sim, way, &why)) continue;
      const GridState g = splatBy(f, *sim, way, x, u);
      const std::string what = way.label + ", u0 = (" + std::to_string(u0) + ", " + std::to_string(v0) + ")";
      ASSERT_TRUE(finite(g.u) && finite(g.v) && finite(g.density) && finite(g.weight)) << what << ": NaN or Inf in the grid";
      // "Exact": two ulps of u0 (1.2e-7), as GLSL lets a division be off by 2.5 ulps.
      const bool exact = way.method == Method::Rasterizer && u0 == 0.5f;
      int above = 0, below = 0;
      for (int j = 0; j < kN; ++j)
        for (int i = 0; i < kN; ++i) {
          const double w = g.weight(j, i), k = e.at(e.reach, i, j);
          if (w >= kWeightGuard) {
            ++above;
            const double allowed = exact ? 1.2e-7 : 4e-6 + (way.atomics == "fixed" ? k * (1 + std::abs(u0)) / (2 * 65536 * w) : 0);
            EXPECT_NEAR(g.u(j, i), u0, allowed) << what << ": cell (" << i << ", " << j << "), weight " << w;
            EXPECT_NEAR(g.v(j, i), v0, allowed) << what << ": cell (" << i << ", " << j << "), weight " << w;
          } else {
            ++below;
            EXPECT_EQ(g.u(j, i), 0.0f) << what << ": cell (" << i << ", " << j << ") has weight " << w << " below the guard";
            EXPECT_EQ(g.v(j, i), 0.0f) << what << ": cell (" << i << ", " << j << ") has weight " << w << " below the guard";
          }
        }
      EXPECT_GT(above, 300) << what;  // the patch and the rim its disks reach
      EXPECT_GT(below, 2000) << what; // the empty cells around it
    }
  }
}

// The guard decides which cells have a velocity: one particle at r = l (1 - delta) from a cell
// centre gives it W = (e^delta - 1)/(e - 1) ~ delta/(e - 1) > 0. At delta = 1.7e-4, W ~ 1e-4 is
// below the guard (1e-3): no velocity, though the weight is not zero; at delta = 3.4e-3, W ~ 2e-3
// passes it and the cell moves with the particle (exactly for the float methods, which add one
// term, 0.5 W being exact; fixed point within 1.5 / (2 S W) = 5.8e-3 at W = 2e-3).
TEST(SplatPhysics, TheGuardDecidesWhichCellsHaveAVelocity) {
  const double l = 2;
  for (const double r : {l * (1 - 1.7e-4), l * (1 - 3.4e-3)}) {
    const double w = paperW(r, l);
    const Points x = inCells({{32.5 + r, 32.5}});
    const Points u = constantVelocity(1, 0.5f, 0.5f);
    Fixture f({"kernel=exponential", "radius=2"});
    auto sim = f.make();
    for (const Way& way : kWays) {
      std::string why;
      if (!available(*sim, way, &why)) continue;
      const GridState g = splatBy(f, *sim, way, x, u);
      EXPECT_NEAR(g.weight(32, 32), w, 2e-5) << way.label;
      EXPECT_GT(g.weight(32, 32), 0.0f) << way.label << ": the particle reaches the cell";
      if (w < kWeightGuard)
        EXPECT_EQ(g.u(32, 32), 0.0f) << way.label << ": W = " << w << " is below the guard " << kWeightGuard;
      else
        EXPECT_NEAR(g.u(32, 32), 0.5, way.atomics == "fixed" ? 1.5 / (2 * 65536 * w) : 1.2e-7)
            << way.label << ": W = " << w << " passes the guard " << kWeightGuard;
    }
  }
}

// ---- hard places: outside the grid, on its edges, all in one cell ------------------------------

// Particles outside the grid reach only the cells within l of them, or none; particles on the
// edges and corners splat the part of their disk that lies inside; 500 particles in one cell
// (the same point) splat 500 times one particle. Compared cell by cell, in every channel
// (velocities differ by particle, so the momentum sums are checked too), with what the formula
// gives for the cells of the grid alone: a splat that wraps a row into the next (index
// j n + i with i = -1), clamps a position into the grid or drops the particles near a wall
// misplaces weight that the comparison finds. 2e-5 per contribution (the first test's), and
// fixed point's half unit per contribution: 500 x 7.6e-6 = 4e-3 at the crowded cell.
TEST(SplatPhysics, ParticlesOutsideOnTheEdgesAndInOneCellSplatOnlyInside) {
  const double l = 3;
  std::vector<std::pair<double, double>> cells = {
      {-0.5 * l, 20.5}, {kN + 1.0, 40.2}, {30.3, -2.0}, {47.1, kN + 2.9},  // outside, within l of the edge
      {-10.0, 10.0}, {kN + 50.0, kN + 50.0}, {-1e6, 5.0}, {5.0, 1e7},       // outside, far from it
      {0.0, 33.3}, {kN + 0.0, 12.7}, {44.4, 0.0}, {9.9, kN + 0.0},          // on the edges
      {0.0, 0.0}, {kN + 0.0, kN + 0.0}, {0.0, kN + 0.0}, {kN + 0.0, 0.0}};  // the corners
  for (int k = 0; k < 500; ++k) cells.push_back({40.6, 25.4});  // one crowded cell
  const Points x = inCells(cells);
  Points u(x.rows(), 2);
  for (Eigen::Index p = 0; p < x.rows(); ++p) u(p, 0) = float(p % 7) * 0.125f - 0.5f, u(p, 1) = float(p % 5) * 0.25f - 0.5f;
  const Expected e = expectedSums(x, u, "exponential", l);

  Fixture f({"kernel=exponential", "radius=3"});
  auto sim = f.make();
  for (const Way& way : kWays) {
    std::string why;
    if (!available(*sim, way, &why)) continue;
    Splat s;
    const GridState g = splatBy(f, *sim, way, x, u, &s);
    ASSERT_TRUE(finite(s.weight) && finite(s.momentumU) && finite(s.momentumV) && finite(s.density)) << way.label;
    ASSERT_TRUE(finite(g.u) && finite(g.v)) << way.label;
    int bad = 0;
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const double k = std::max(1.0, e.at(e.reach, i, j));
        const double allowed = 2e-5 * k + (way.atomics == "fixed" ? k * 0.5 / 65536 * 1.01 : 0);
        const bool ok = std::abs(s.weight(j, i) - e.at(e.weight, i, j)) <= allowed &&
                        std::abs(s.momentumU(j, i) - e.at(e.momentumU, i, j)) <= allowed &&
                        std::abs(s.momentumV(j, i) - e.at(e.momentumV, i, j)) <= allowed;
        if (!ok && bad++ < 5)
          ADD_FAILURE() << way.label << ": cell (" << i << ", " << j << "): weight " << s.weight(j, i) << " (formula "
                        << e.at(e.weight, i, j) << "), momentum (" << s.momentumU(j, i) << ", " << s.momentumV(j, i)
                        << ") (formula (" << e.at(e.momentumU, i, j) << ", " << e.at(e.momentumV, i, j) << "))";
      }
    EXPECT_EQ(bad, 0) << way.label;
  }
}

// ---- fixed point: the stated error ----------------------------------------------------------------

// Fixed point rounds each contribution to the nearest multiple of 1/S (S = 65536, the header's
// kFixedScale): one particle's splat is then within half a unit, 1/(2S) = 7.6e-6, of W, at every
// cell. The particle sits at (20.25, 30.75) cells, exact in fp32 in domain units and in cells, so
// the shader's own W is good to ~1e-7 (exp of an argument below 1, distances below 4): 1e-6 is
// allowed on top. Truncating instead of rounding errs by up to a whole unit, 1.5e-5, and a
// coarser scale by more: both break the bound that the first test's 2e-5 would let through.
TEST(SplatPhysics, FixedPointIsWithinHalfAUnitOfTheKernel) {
  const Points x = inCells({{20.25, 30.75}});
  const Points u = constantVelocity(1, 0.25f, -0.5f);
  Fixture f({"kernel=exponential", "radius=3", "mass=0.75"});
  auto sim = f.make();
  const Way fixed = kWays[2];
  std::string why;
  if (!available(*sim, fixed, &why)) GTEST_SKIP() << why;
  Splat s;
  splatBy(f, *sim, fixed, x, u, &s);
  const double unit = 1.0 / 65536, allowed = unit / 2 + 1e-6;
  double worst = 0;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const double w = paperW(std::hypot(i + 0.5 - 20.25, j + 0.5 - 30.75), 3);
      worst = std::max({worst, std::abs(s.weight(j, i) - w), std::abs(s.momentumU(j, i) - 0.25 * w),
                        std::abs(s.momentumV(j, i) + 0.5 * w), std::abs(s.density(j, i) - 0.75 * w)});
    }
  EXPECT_LE(worst, allowed) << "fixed point is off by more than half of its unit 1/65536";
  // ...and it is fixed point: values are multiples of the unit (a float method would not be).
  const double scaled = s.weight(30, 21) * 65536.0;
  EXPECT_EQ(scaled, std::round(scaled)) << "the weight " << s.weight(30, 21) << " is not a multiple of 1/65536";
}

// ---- seeding: particles per cell, inside the shapes, jittered ---------------------------------

// The dam scene's box ([0, 0.4] x [0, 0.6]) at 64^2, three particles a cell: every particle lies
// inside the box; each cell wholly inside it (25 x 38 of them) holds exactly three, no cell more;
// and inside its cell a particle is uniform and independent in x and y (mean 1/2, variance
// 1/12, no correlation: over 2850 particles the standard errors are 0.005, 0.002 and 0.02, so
// 0.03, 0.01 and 0.1 are allowed). Particles at the cell centres, the same random number for x
// and y, or one particle a cell all fail.
TEST(SeedingPhysics, ParticlesPerCellJitteredInsideTheShapes) {
  Fixture f({"particles_per_cell=3"});
  f.scene = sf::app::Scene::load(sf::sourceRoot() / "chapters/04_splatting/scenes/dam.toml");
  auto sim = f.make(3);
  const Points x = sim->particles().positions();
  std::vector<int> count(size_t(kN) * kN, 0);
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int interior = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const double px = x(p, 0), py = x(p, 1);
    ASSERT_TRUE(px >= 0 && px <= 0.4 && py >= 0 && py <= 0.6) << "particle " << p << " at (" << px << ", " << py << ") is outside the box";
    const int i = int(px * kN), j = int(py * kN);
    ++count[size_t(j) * kN + i];
    if (i >= 25 || j >= 38) continue;
    const double fx = px * kN - i - 0.5, fy = py * kN - j - 0.5;  // the offset from the cell centre
    ++interior, sx += fx, sy += fy, sxx += fx * fx, syy += fy * fy, sxy += fx * fy;
  }
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      if (i < 25 && j < 38) {
        EXPECT_EQ(count[size_t(j) * kN + i], 3) << "cell (" << i << ", " << j << ") is inside the box";
      } else {
        EXPECT_LE(count[size_t(j) * kN + i], 3) << "cell (" << i << ", " << j << ")";
      }
    }
  ASSERT_EQ(interior, 25 * 38 * 3);
  const double n = interior;
  EXPECT_NEAR(sx / n, 0.0, 0.03) << "mean x offset from the cell centre";
  EXPECT_NEAR(sy / n, 0.0, 0.03) << "mean y offset from the cell centre";
  EXPECT_NEAR(sxx / n, 1.0 / 12, 0.01) << "variance of x in its cell (uniform: 1/12)";
  EXPECT_NEAR(syy / n, 1.0 / 12, 0.01) << "variance of y in its cell (uniform: 1/12)";
  EXPECT_NEAR(sxy / n / (1.0 / 12), 0.0, 0.1) << "correlation of x and y in their cell";
}

// ---- determinism ----------------------------------------------------------------------------------

// A fixed seed gives the same particles and the same splat: two solvers built with seed 7 from
// the dam scene's shapes agree bit for bit (the rasterizer blends in primitive order, fixed
// point adds integers, whose sum does not depend on the order, and the gather adds each cell's
// particles in a fixed order); seed 8 gives other particles. Float atomics add in the order threads arrive, so there two runs may differ in
// the last bits: within 1e-5 of the largest weight.
TEST(SplatDeterminism, AFixedSeedGivesTheSameSplat) {
  Fixture f({"kernel=exponential", "radius=3", "particles_per_cell=2"});
  f.scene = sf::app::Scene::load(sf::sourceRoot() / "chapters/04_splatting/scenes/dam.toml");  // its shapes; the fixture's params
  auto first = f.make(7), second = f.make(7), other = f.make(8);
  const Points x1 = first->particles().positions(), x2 = second->particles().positions(), x3 = other->particles().positions();
  ASSERT_GT(x1.rows(), 1000) << "the dam's box seeds 0.24 x 64^2 x 2 particles";
  ASSERT_EQ(x1.rows(), x2.rows());
  EXPECT_TRUE((x1 == x2).all()) << "seed 7 twice: the same positions";
  EXPECT_FALSE(x1.rows() == x3.rows() && (x1 == x3).all()) << "seed 8: other positions";
  for (const Way& way : kWays) {
    std::string why;
    if (!available(*first, way, &why)) continue;
    if (!way.atomics.empty()) f.params.assign("atomics=" + way.atomics);
    first->splat(way.method);
    second->splat(way.method);
    const Splat a = first->readSplat(), b = second->readSplat();
    if (way.atomics == "float") {
      EXPECT_LE((a.weight - b.weight).abs().maxCoeff(), 1e-5f * a.weight.maxCoeff()) << way.label;
    } else {
      EXPECT_TRUE((a.weight == b.weight).all() && (a.density == b.density).all() && (a.momentumU == b.momentumU).all())
          << way.label << ": seed 7 twice, another splat";
    }
  }
}

// The order of the particles: fixed-point sums are the same integers in any order (integer
// addition is associative), so shuffling the particles changes nothing, to the bit. The float
// sums of the other methods change by rounding only (relative 1e-6); the rasterizer's must
// change somewhere, which shows the shuffle did reorder the additions it made.
TEST(SplatDeterminism, FixedPointDoesNotDependOnTheParticleOrder) {
  Points x, u;
  randomParticles(3000, 0.25, 0.75, 21, &x, &u);
  std::vector<int> order(size_t(x.rows()));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(2));
  Points xs(x.rows(), 2), us(x.rows(), 2);
  for (size_t k = 0; k < order.size(); ++k) xs.row(Eigen::Index(k)) = x.row(order[k]), us.row(Eigen::Index(k)) = u.row(order[k]);

  Fixture f({"kernel=exponential", "radius=3"});
  auto sim = f.make();
  for (const Way& way : kWays) {
    std::string why;
    if (!available(*sim, way, &why)) continue;
    Splat a, b;
    splatBy(f, *sim, way, x, u, &a);
    splatBy(f, *sim, way, xs, us, &b);
    const float scale = a.weight.maxCoeff();
    if (way.atomics == "fixed") {
      EXPECT_TRUE((a.weight == b.weight).all() && (a.momentumU == b.momentumU).all() && (a.momentumV == b.momentumV).all())
          << way.label << ": integer sums in another order";
    } else {
      EXPECT_LE((a.weight - b.weight).abs().maxCoeff(), 1e-5f * scale) << way.label;
    }
    // The rasterizer adds in the order it is given: reordered, some float sum must change in its
    // last bits, or this test could not tell integer sums from float ones.
    if (way.method == Method::Rasterizer) {
      EXPECT_FALSE((a.weight == b.weight).all()) << "the shuffle reordered no float addition";
    }
  }
}
