// Chapter 02's balanced Taylor-Green start against the inviscid vortex's own pressure, worked
// out here: for u = U sin(ax) cos(ay), v = -U cos(ax) sin(ay) the incompressible momentum
// equation is steady when P = rho0 U^2 / 4 (cos 2ax + cos 2ay), and the equation of state
// P = k ((rho/rho0)^gamma - 1) gives the density that carries it. The start must be that
// density, and it must emit no sound: over a quarter period of the sound at the balance's
// wavelength, the same vortex started at uniform density changes by about the whole swing of
// the balance, the balanced one by far less. The decay tests use the balanced start and would
// only see a wrong balance through the sound's small share of the energy; this looks at it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "density_pressure.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace density_pressure;

namespace {

constexpr int kN = 64;
constexpr double kU = 0.1;
constexpr int kModes = 2;
constexpr double kPi = 3.14159265358979323846;

// The density of the steady vortex on the cell centres, [y, x].
Grid balancedDensity(double k, int gamma, double rho0) {
  Grid rho(kN, kN);
  const double a = kModes * kPi;
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const double x = (i + 0.5) / kN, y = (j + 0.5) / kN;
      const double p = rho0 * kU * kU / 4 * (std::cos(2 * a * x) + std::cos(2 * a * y));
      rho(j, i) = float(rho0 * std::pow(1 + p / k, 1.0 / gamma));
    }
  return rho;
}

struct Ringing {
  double atStart = 0;  // max |rho - rho_balanced| before the first step
  double change = 0;   // the largest |rho(t) - rho(0)| over the steps, away from the walls
};

// The walls are not part of the balance: the edge cells' normal velocity is set to zero (chapter
// 02's walls pass), where the vortex's is not quite, and they send out sound of their own. Only
// the cells that sound cannot have reached yet are looked at: more than c t + 2 cells from a wall.
Ringing ring(double k, int gamma, bool balanced, double duration) {
  const std::string scene = "[taylor_green]\namplitude = " + std::to_string(kU) + "\nmodes = " + std::to_string(kModes) +
                            "\nbalanced = " + (balanced ? "true" : "false") + "\n";
  sf::test::SolverFixture<DensityPressure> f(declareParameters, {"resolution=" + std::to_string(kN), "k=" + std::to_string(k),
                                                                 "gamma=" + std::to_string(gamma), "rho0=1", "nu=1e-5",
                                                                 "timestep=auto", "safety=0.5"});
  f.scene = sf::app::Scene::load(sf::test::scratchFile("taylor_green.toml", scene));
  auto sim = f.make();
  const double c = std::sqrt(k * gamma);  // rho0 = 1
  const Grid start = sim->density().downloadChannel(0);
  Ringing r;
  r.atStart = (start - balancedDensity(k, gamma, 1.0)).abs().maxCoeff();
  while (sim->time() < duration) {
    sim->step();
    const int band = int(std::ceil(c * sim->time() * kN)) + 2;
    if (2 * band >= kN) break;
    const Grid change = (sim->density().downloadChannel(0) - start).abs();
    r.change = std::max(r.change, double(change.block(band, band, kN - 2 * band, kN - 2 * band).maxCoeff()));
  }
  return r;
}

TEST(TaylorGreenBalance, TheBalancedStartEmitsNoSound) {
  const double a = kModes * kPi;
  for (const auto& [k, gamma] : std::vector<std::pair<double, int>>{{10.0, 1}, {10.0, 7}}) {
    SCOPED_TRACE("k " + std::to_string(k) + ", gamma " + std::to_string(gamma));
    const double c = std::sqrt(k * gamma), mach = kU / c;  // rho0 = 1
    // The balance's half-swing of density, (rho0 U^2 / 4) 2 / (k gamma) to first order, and a
    // quarter period of the sound at its wavenumber 2a, pi / (4 a c), in which a start out of
    // balance by the whole swing changes by about the swing.
    const double swing = kU * kU / 2 / (k * gamma), quarterPeriod = kPi / (4 * a * c);
    const Ringing balanced = ring(k, gamma, true, quarterPeriod), uniform = ring(k, gamma, false, quarterPeriod);
    std::printf("k %g, gamma %d (Mach %.3g): swing %.3g; balanced start %.3g off at t = 0, changes by %.3g; uniform start by %.3g\n",
                k, gamma, mach, swing, balanced.atStart, balanced.change, uniform.change);
    // fp32 density and the double formula here: 1e-6 of rho0.
    EXPECT_LT(balanced.atStart, 1e-6) << "the balanced start is not the steady vortex's density";
    // What the balanced start still changes is the gas's own drift (u.grad(rho) = O(Mach) of
    // the swing over the quarter period) and the numerics' imbalance (the semi-Lagrangian fetch
    // smooths the velocity, the centred differences see cos 2ax a little flattened); the latter
    // does not scale with the swing, so it is a larger share where the swing is small (gamma 7).
    // A start in balance changes by at most half what the same vortex out of balance does.
    EXPECT_LT(balanced.change, 0.5 * uniform.change) << "the balanced start rings like one out of balance";
    EXPECT_GT(uniform.change, 0.5 * swing) << "the unbalanced start should ring by about the whole swing";
  }
}

}  // namespace
