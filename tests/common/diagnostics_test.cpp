// The stats diagnostics on fields whose answers are known in closed form.
#include <cmath>
#include <gtest/gtest.h>

#include "cpu/diagnostics.h"

using namespace sf::cpu;

TEST(Diagnostics, UniformFieldMassIsDensityTimesArea) {
  Grid rho = Grid::Constant(20, 10, 2.0f);
  EXPECT_NEAR(mass(rho, 0.1), 2.0 * 1.0 * 2.0, 1e-9);  // 10 x 20 cells of 0.1: area 2
}

TEST(Diagnostics, RigidRotationHasNoDivergence) {
  const int n = 32;
  const double dx = 1.0 / n;
  Grid u(n, n), v(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      u(j, i) = float(0.5 - y);
      v(j, i) = float(x - 0.5);
    }
  EXPECT_LT(divergenceL2(u, v, dx), 1e-5);
  EXPECT_NEAR(maxSpeed(u, v), std::sqrt(2.0) * (0.5 - 0.5 * dx), 1e-6);
}

TEST(Diagnostics, ExpansionHasDivergenceTwoInTheInterior) {
  const int n = 16;
  const double dx = 1.0 / n;
  Grid u(n, n), v(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) u(j, i) = float((i + 0.5) * dx), v(j, i) = float((j + 0.5) * dx);
  // div u = 2 in the interior; the clamped edge cells see half the difference (div 1 or 1.5).
  const double l2 = divergenceL2(u, v, dx);
  EXPECT_GT(l2, 1.7);
  EXPECT_LT(l2, 2.0);
}

TEST(Diagnostics, CountsNonFiniteValues) {
  Grid g = Grid::Zero(4, 4);
  g(1, 2) = std::nanf("");
  g(3, 3) = INFINITY;
  EXPECT_EQ(nanCount(g), 2);
  EXPECT_EQ(diagnose(g, &g, &g, 1.0).nan_count, 6);
}

TEST(Diagnostics, KineticEnergyOfUniformFlow) {
  Grid u = Grid::Constant(10, 10, 3.0f), v = Grid::Constant(10, 10, 4.0f), rho = Grid::Constant(10, 10, 2.0f);
  EXPECT_NEAR(kineticEnergy(u, v, &rho, 0.1), 0.5 * 2 * 25 * 1.0, 1e-6);
}
