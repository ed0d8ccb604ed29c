// Chapter 00 against answers that do not come from its code: the decay factor of a cosine mode,
// the 2Dt growth of a Gaussian's variance, the value the Neumann wall implies beside a gradient,
// the brush's documented bump. The CPU twin (hello_grid_test.cpp) checks that the GPU does what
// the CPU does; these check that both do the physics the parameters ask for.
#include <gtest/gtest.h>

#include <cmath>

#include "hello_grid.h"
#include "support/gl_environment.h"
#include "support/moments.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace hello;
using sf::cpu::Grid;

namespace {

constexpr double kPi = 3.141592653589793;
constexpr int kN = 64;  // the fixture's resolution

struct Fixture : sf::test::SolverFixture<HelloGrid> {
  explicit Fixture(std::vector<std::string> sets = {}) : SolverFixture(declareParameters, sets) {}
  // alpha = D dt / dx^2 for the whole step, from the parameters as the user sets them.
  double alpha() const { return params.number("diffusivity") * params.number("dt") * kN * kN; }
};

// f(x, y) on the cell centres, x and y in domain units.
template <class F>
Grid sampled(F f) {
  Grid g(kN, kN);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) g(j, i) = float(f((i + 0.5) / kN, (j + 0.5) / kN));
  return g;
}

}  // namespace

// cos(k pi (i + 1/2) / n) is an eigenvector of the 1D second difference with mirrored (Neumann)
// ends, eigenvalue -4 sin^2(k pi / 2n); in 2D a product of two such modes is an eigenvector of
// the 5-point Laplacian with the sum of the two. One substep of alpha multiplies it by
// 1 - 4 alpha (sin^2(kx pi/2n) + sin^2(ky pi/2n)), and a step is the fewest substeps m that keep
// alpha/m <= 1/4 (the documented rule). Catches: the wrong alpha (half the diffusivity), the
// wrong number of substeps, a wall that is not Neumann (the mode stops being an eigenvector at
// the edge cells: kx is odd, so a periodic wall sees a jump).
TEST(DiffusionPhysics, CosineModeDecaysByItsEigenvalue) {
  const int kx = 3, ky = 8;
  const double sx = std::sin(kx * kPi / (2 * kN)), sy = std::sin(ky * kPi / (2 * kN));
  struct Case {
    std::vector<std::string> sets;
    int steps;
  };
  const std::vector<Case> cases = {
      {{"diffusivity=0.004", "dt=0.01"}, 100},  // alpha = 0.164: one substep
      {{"diffusivity=0.01", "dt=0.05"}, 5},     // alpha = 2.05: nine substeps of 0.228
  };
  for (const Case& c : cases) {
    Fixture f(c.sets);
    const double alpha = f.alpha();
    const int m = int(std::ceil(alpha / 0.25));
    const double perStep = std::pow(1 - 4 * (alpha / m) * (sx * sx + sy * sy), m);
    auto sim = f.make();
    const Grid mode = sampled([&](double x, double y) { return std::cos(kx * kPi * x) * std::cos(ky * kPi * y); });
    sim->field().upload(mode);
    for (int s = 0; s < c.steps; ++s) sim->step();
    const Grid expected = mode * float(std::pow(perStep, c.steps));
    // Each substep rounds every value (|u| <= 1) by an fp32 ulp or so and the stencil never
    // amplifies an error (|factor| <= 1 for alpha <= 1/4); the errors mostly decay with the
    // modes they fall in (measured 3e-8 after 100 steps), so 1e-6 is a safe bound. Half the
    // diffusivity is off by ~0.1 here, one substep too many or too few by ~5e-4.
    const float err = (sim->field().downloadChannel(0) - expected).abs().maxCoeff();
    EXPECT_LT(err, 1e-6f) << c.sets[0] << " " << c.sets[1] << ": alpha " << alpha << " in " << m
                          << " substeps, expected factor " << std::pow(perStep, c.steps);
  }
}

// The 5-point stencil adds exactly 2 alpha cells^2 to the second moment per substep along each
// axis, wherever the field is zero at the walls, and keeps the centre of mass; in domain units a
// step of dt adds 2 D dt, however it is cut into substeps. The Gaussian starts 2.6 cells wide and
// ends ~5 cells wide, with its centre ~6 widths from every wall (tails below 1e-7).
TEST(DiffusionPhysics, GaussianVarianceGrowsAsTwoDt) {
  struct Case {
    std::vector<std::string> sets;
    int steps;
  };
  const std::vector<Case> cases = {
      {{"diffusivity=0.004", "dt=0.01"}, 60},  // one substep
      {{"diffusivity=0.01", "dt=0.05"}, 5},    // nine substeps
  };
  const double x0 = 0.48, y0 = 0.53, sigma = 0.04;
  for (const Case& c : cases) {
    Fixture f(c.sets);
    auto sim = f.make();
    sim->field().upload(sampled([&](double x, double y) {
      return std::exp(-((x - x0) * (x - x0) + (y - y0) * (y - y0)) / (2 * sigma * sigma));
    }));
    const sf::test::Moments before = sf::test::moments(sim->field().downloadChannel(0));
    for (int s = 0; s < c.steps; ++s) sim->step();
    const sf::test::Moments after = sf::test::moments(sim->field().downloadChannel(0));
    const double growth = 2 * f.params.number("diffusivity") * f.params.number("dt") * c.steps;  // 2 D t
    // The identity is exact; what is left is fp32 rounding of the values (~1e-7 relative per
    // substep, averaging out over 4096 cells; measured 6e-8 of the growth): 1e-4 of the growth
    // bounds it. Half the diffusivity misses by 50 %, one substep too many by 1e-3 or more.
    EXPECT_NEAR(after.varX - before.varX, growth, 1e-4 * growth) << c.sets[0];
    EXPECT_NEAR(after.varY - before.varY, growth, 1e-4 * growth) << c.sets[0];
    // The stencil is symmetric: the centre stays (measured 1e-7 cell, bound 1e-4 cell; a
    // lopsided stencil moves it by alpha cells a substep).
    EXPECT_NEAR(after.x, before.x, 1e-4 / kN) << c.sets[0];
    EXPECT_NEAR(after.y, before.y, 1e-4 / kN) << c.sets[0];
  }
}

// A linear gradient touching every wall: the Laplacian is zero inside, so only the edge cells
// change. With the Neumann wall (the neighbour beyond the wall is the edge cell itself) the edge
// cell of a gradient g per cell gains alpha g from its inner neighbour: the closed form below.
// A zero value beyond the wall changes it by alpha (g - u_edge), a periodic wall by alpha times
// the jump to the far side. And whatever enters one edge leaves the other: the mass stays.
TEST(DiffusionPhysics, GradientAtTheWallsChangesAsTheNeumannConditionSays) {
  Fixture f({"diffusivity=0.004", "dt=0.01"});  // alpha = 0.164: one substep
  const double alpha = f.alpha(), a = 0.6, b = 0.3;  // u = a x + b y
  auto sim = f.make();
  const Grid start = sampled([&](double x, double y) { return a * x + b * y; });
  sim->field().upload(start);
  sim->step();
  const Grid u = sim->field().downloadChannel(0);
  Grid expected(kN, kN);
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      double change = 0;
      if (i == 0) change += alpha * a / kN;       // west wall: east neighbour is g higher
      if (i == kN - 1) change -= alpha * a / kN;  // east wall
      if (j == 0) change += alpha * b / kN;       // south wall
      if (j == kN - 1) change -= alpha * b / kN;  // north wall
      expected(j, i) = float(a * (i + 0.5) / kN + b * (j + 0.5) / kN + change);
    }
  // Values below 1 through a 5-term sum in fp32: a few ulps (measured 6e-8), 1e-6. The wall's change is 1.5e-3
  // (x) and 7.7e-4 (y); half of it (half the diffusivity) or a zero or periodic wall is far off.
  EXPECT_LT((u - expected).abs().maxCoeff(), 1e-6f);
  EXPECT_GT((u - start).abs().maxCoeff(), 7e-4f) << "the edge cells did change";

  const double mass0 = sf::test::moments(start).mass;
  for (int s = 0; s < 99; ++s) sim->step();
  // 100 steps of fp32 rounding on a total of 0.45 (measured 4e-8 relative): 1e-6. A zero
  // wall drains ~1 %.
  EXPECT_NEAR(sf::test::moments(sim->field().downloadChannel(0)).mass / mass0, 1.0, 1e-6);
}

// The brush paints brush_amount * (1 - (r/R)^2)^2 around the point it is given in domain
// coordinates (x right, y up), R = brush_radius; erasing subtracts the same, never below zero.
// Its total is the integral amount * pi R^2 / 3.
TEST(BrushPhysics, PaintsTheDocumentedBumpWhereItIsPointed) {
  Fixture f({"brush_radius=0.1", "brush_amount=0.5"});  // R = 6.4 cells
  const double bx = 0.3, by = 0.7, R = 0.1, amount = 0.5;
  auto sim = f.make();
  sim->field().fill(0.0f);
  sf::app::Brush brush;
  brush.x = float(bx), brush.y = float(by);
  sim->paint(brush);
  const Grid u = sim->field().downloadChannel(0);
  const Grid expected = sampled([&](double x, double y) { return sf::test::brushBump(std::hypot(x - bx, y - by), R, amount); });
  // fp32 arithmetic on values <= 0.5: a few ulps (measured 1.5e-7). Mirrored in y, the bump
  // sits at y = 0.3, 25 cells away.
  EXPECT_LT((u - expected).abs().maxCoeff(), 2e-6f);
  const sf::test::Moments m = sf::test::moments(u);
  // The midpoint sum of a bump 6.4 cells wide whose slope vanishes at its rim: within 0.1 %
  // of the integral (measured 0.008 %). An amount or radius 5 % off is 5 to 10 % off here.
  EXPECT_NEAR(m.mass, amount * kPi * R * R / 3, 1e-3 * amount * kPi * R * R / 3);
  // The sampled bump is centred where it was pointed, to a small fraction of a cell
  // (measured 5e-4 cell; bound 0.01 cell).
  EXPECT_NEAR(m.x, bx, 0.01 / kN);
  EXPECT_NEAR(m.y, by, 0.01 / kN);

  // Erasing on a field of 0.1: what the bump removes, clipped at zero.
  sim->field().fill(0.1f);
  brush.erase = true;
  sim->paint(brush);
  const Grid erased = sim->field().downloadChannel(0);
  const Grid expectedErased = sampled([&](double x, double y) {
    return std::max(0.0, 0.1 - sf::test::brushBump(std::hypot(x - bx, y - by), R, amount));
  });
  EXPECT_LT((erased - expectedErased).abs().maxCoeff(), 2e-6f);  // as above (measured 1e-7)
  EXPECT_EQ(erased.minCoeff(), 0.0f) << "the centre is cleared, not negative";
}

// A scene's shapes land where and as large as the scene says, on the GPU's starting field: a
// disk of radius r covers about pi r^2 of the unit square, centred where it was put, and a box
// whose edges fall between cell centres covers exactly its width x height in cells. The counts
// are the geometry of the shapes, not the solver's: a disk tested against r instead of r^2, a
// box of half its width or a shape mirrored in y fail them.
TEST(ScenePhysics, ShapesHaveTheSizeAndPlaceTheSceneGives) {
  Fixture f;
  f.scene = sf::app::Scene::load(sf::test::scratchFile("shapes.toml", R"(
[[shape]]
kind = "disk"
x = 0.3
y = 0.65
radius = 0.2
value = 2.0

[[shape]]
kind = "box"
x = 0.75
y = 0.25
width = 0.25
height = 0.125
value = 0.5
)"));
  auto sim = f.make();
  const Grid u = sim->field().downloadChannel(0);
  int disk = 0, box = 0;
  double dx = 0, dy = 0;  // the disk's centre, summed over its cells
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      if (u(j, i) == 2.0f) {
        ++disk;
        dx += (i + 0.5) / kN;
        dy += (j + 0.5) / kN;
      } else if (u(j, i) == 0.5f) {
        ++box;
        EXPECT_NEAR((i + 0.5) / kN, 0.75, 0.125) << "a box cell outside the box's columns";
        EXPECT_NEAR((j + 0.5) / kN, 0.25, 0.0625) << "a box cell outside the box's rows (mirrored in y?)";
      } else {
        EXPECT_EQ(u(j, i), 0.0f) << "cell (" << i << ", " << j << ") is neither disk, box nor empty";
      }
    }
  // pi r^2 n^2 = 514.7 cells; counting centres misses or adds at most the cells the circle cuts,
  // and on average they cancel: Gauss's circle problem keeps the error near the perimeter's
  // square root (here ~ 10 cells, 2 %). 4 % catches a radius off by 2 % or more.
  const double area = kPi * 0.2 * 0.2 * kN * kN;
  EXPECT_NEAR(disk, area, 0.04 * area) << "the disk's cells against pi r^2";
  ASSERT_GT(disk, 0);
  EXPECT_NEAR(dx / disk, 0.3, 0.5 / kN) << "the disk's centre, x";
  EXPECT_NEAR(dy / disk, 0.65, 0.5 / kN) << "the disk's centre, y (y up)";
  // [0.625, 0.875] x [0.1875, 0.3125]: 16 x 8 cell centres, none on an edge.
  EXPECT_EQ(box, 16 * 8) << "the box's cells";
}
