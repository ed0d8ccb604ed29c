// Chapter 04's particle move against answers its CPU twin cannot share: the closed-form paths of
// chapter 01's flows. In the solid rotation a particle goes round a circle and is back where it
// started after one period T; the midpoint rule the move pass takes is second order, so the
// distance it ends from its start falls four times when dt halves (a first-order rule, such as a
// single Euler step, only halves it), and the circle's radius is kept far better than the
// position (the rule's amplification per step is 1 + (w dt)^4 / 8, a first-order rule's
// 1 + (w dt)^2 / 2). In the deformation flow the particles are stretched out and brought back:
// after one period they are home again, within what sampling the velocity from a grid costs.
// Bilinear sampling is exact for the rotation's linear velocity, so there the integrator's error
// is all there is.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "splatting.h"
#include "support/gl_environment.h"
#include "support/solver_fixture.h"

using namespace splatting;

namespace {

constexpr int kN = 64;

struct Journey {
  Points start, end;
  int steps = 0;
  double dt = 0;
};

// The scene's particles (without one, chapter 01's Zalesak disk) carried through one period of
// `flow` at `cfl`.
Journey onePeriod(const std::string& flow, double cfl) {
  sf::test::SolverFixture<Splatting> f(declareParameters, {"resolution=" + std::to_string(kN), "motion=flow", "flow=" + flow,
                                                             "cfl=" + std::to_string(cfl)});
  auto sim = f.make();
  Journey j;
  j.start = sim->particles().positions();
  j.dt = sim->dt();
  const double period = f.params.number("period");
  j.steps = int(std::lround(period / j.dt));
  for (int k = 0; k < j.steps; ++k) sim->step();
  j.end = sim->particles().positions();
  return j;
}

double farthestFromHome(const Journey& j) { return std::sqrt((j.end - j.start).rowwise().squaredNorm().maxCoeff()); }

// The largest change of a particle's distance from the rotation's centre (0.5, 0.5), relative to it.
double radiusDrift(const Journey& j) {
  double worst = 0;
  for (Eigen::Index p = 0; p < j.start.rows(); ++p) {
    const double r0 = std::hypot(j.start(p, 0) - 0.5, j.start(p, 1) - 0.5);
    const double r1 = std::hypot(j.end(p, 0) - 0.5, j.end(p, 1) - 0.5);
    worst = std::max(worst, std::abs(r1 - r0) / r0);
  }
  return worst;
}

TEST(MovePhysics, SolidRotationComesHomeAtSecondOrderAndKeepsItsRadius) {
  // Three time steps, each half the last (cfl 4, 2, 1 on 64^2: w dt = 2 pi / steps).
  std::vector<Journey> runs;
  for (double cfl : {4.0, 2.0, 1.0}) runs.push_back(onePeriod("rotation", cfl));
  ASSERT_GT(runs[0].start.rows(), 100) << "the default scene seeds Zalesak's disk";
  std::vector<double> error;
  for (const Journey& j : runs) {
    error.push_back(farthestFromHome(j));
    const double wdt = 2 * M_PI / j.steps;  // the angle of one step (period 2 pi: w = 1)
    std::printf("rotation, %d steps a turn (w dt %.4f): home within %.3g (domain), radius kept within %.3g (relative)\n", j.steps,
                wdt, error.back(), radiusDrift(j));
    // The midpoint rule changes the radius by (w dt)^4 / 8 a step, 2 pi (w dt)^3 / 8 a turn; a
    // first-order rule by pi w dt a turn. The bound, (w dt)^2, lies between them at every dt here.
    EXPECT_LT(radiusDrift(j), wdt * wdt) << "the circle is not kept: the move is not the midpoint rule";
    EXPECT_GT(error.back(), 1e-5) << "no error at all: did the particles move?";
  }
  for (size_t k = 0; k + 1 < error.size(); ++k) {
    const double order = std::log2(error[k] / error[k + 1]);
    std::printf("order between %d and %d steps a turn: %.3f\n", runs[k].steps, runs[k + 1].steps, order);
    // Second order: 2; a first-order rule gives 1. The bounds leave room for the whole-steps
    // rounding of dt (stepsFor) and fp32 positions.
    EXPECT_GT(order, 1.7) << "the move's error does not fall as dt^2 (a first-order integrator?)";
    EXPECT_LT(order, 2.3);
  }
}

TEST(MovePhysics, DeformationFlowBringsTheParticlesHome) {
  const Journey j = onePeriod("deformation", 1.0);
  const double home = farthestFromHome(j);
  std::printf("deformation, %d steps: home within %.3g cells\n", j.steps, home * kN);
  // At mid-period the particles are stretched along a spiral across the box; a first-order move
  // leaves them many cells from home. The midpoint rule, with the velocity sampled bilinearly
  // from the grid (an error of order dx^2 |D^2 u| that the reversal largely undoes), brings them
  // back to a small fraction of a cell: the bound is a quarter of one.
  EXPECT_LT(home * kN, 0.25) << "the particles did not come back to where they started after one period";
}

}  // namespace
