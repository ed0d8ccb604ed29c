// Chapter 08's 3D smoke against answers its twin cannot share: a gas at rest stays exactly at
// rest; the conservative continuity keeps the mass to rounding, in fp16 within the rounding of the
// stored differences from rho0 (and beyond it when rho is stored whole); a spherical sound pulse's front
// travels at c = sqrt(k gamma / rho0); a 3D Taylor-Green vortex decays at its viscous rate
// exp(-6 pi^2 nu t) in energy, the error shrinking with the cell as the walls' first-order
// error says; the particles' RK2 move in a solid-body rotation lands where the midpoint rule's
// closed form says; and a run at its limits (safety 1) stays finite and bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "smoke_3d_cpu.h"
#include "smoke_fixture.h"

using namespace going3d;
using sf::test::ch08::SmokeFixture;

namespace {

const double kPi = 3.14159265358979323846;

bool printing() { return std::getenv("SF_PRINT_PHYSICS") != nullptr; }

TEST(SmokePhysics, AGasAtRestStaysExactlyAtRest) {
  for (const char* continuity : {"continuity=advective", "continuity=conservative"}) {
    SmokeFixture f({continuity});
    auto sim = f.make();
    for (int s = 0; s < 40; ++s) sim->step();
    const Gas3 g = sim->gas();
    EXPECT_EQ((g.rho.values - 1.0f).abs().maxCoeff(), 0.0f) << continuity;
    EXPECT_EQ(g.u.values.abs().maxCoeff() + g.v.values.abs().maxCoeff() + g.w.values.abs().maxCoeff(), 0.0f) << continuity;
  }
}

// A swirling, compressing gas; the density clamp off, so that only the fluxes change the density.
Gas3 stirredGas(int n) {
  Gas3 g = uniformGas(n, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n, z = (k + 0.5) / n;
        g.rho(i, j, k) = float(1 + 0.1 * std::cos(2 * kPi * x) * std::cos(kPi * y) + 0.05 * std::sin(3 * kPi * z));
        g.u(i, j, k) = float(0.3 * std::sin(kPi * x) * std::cos(2 * kPi * y));
        g.v(i, j, k) = float(-0.2 * std::sin(kPi * y) * std::cos(kPi * z + 0.3));
        g.w(i, j, k) = float(0.25 * std::sin(2 * kPi * z) * std::cos(kPi * x));
      }
  return g;
}

TEST(SmokePhysics, TheConservativeContinuityKeepsTheMass) {
  SmokeFixture f({"continuity=conservative", "density_clamp=false", "resolution=20"});
  auto sim = f.make();
  sim->setGas(stirredGas(20));
  const double m0 = sim->diagnose().mass;
  for (int s = 0; s < 100; ++s) sim->step();
  const sf::cpu::Diagnostics d = sim->diagnose();
  ASSERT_GT(d.max_speed, 0.01) << "the gas must still move";
  // Every face's flux leaves one cell and enters the next; the wall faces carry none: what is left
  // is the rounding of 8,000 fp32 updates a step, a few 1e-8 of the mass over 100 steps.
  EXPECT_LE(std::abs(d.mass - m0) / m0, 1e-6) << "mass " << m0 << " -> " << d.mass;
}

// The same stir, a hundredth as strong: a gas near rest, as most of a plume's box is.
Gas3 gentlyStirredGas(int n) {
  Gas3 g = stirredGas(n);
  for (Volume* v : {&g.u, &g.v, &g.w}) v->values *= 0.1f;
  g.rho.values = 1.0f + 0.1f * (g.rho.values - 1.0f);
  return g;
}

// fp16 keeps 11 significant bits: each step rounds every cell's stored value by at most 2^-11 of
// it. Stored as the difference from rho0, a cell's rounding is at most 2^-11 |rho - rho0|, so a
// step moves the mass by at most 2^-11 sum |rho - rho0| dx^3: the bound, summed over the run's
// steps (the fp32 arithmetic before the store adds a few 1e-8). Stored whole, rho near 1 rounds
// to steps of 2^-11 below 1 and 2^-10 above: a gain smaller than half the upper step is lost, a
// loss rounds to the finer lower one, and the mass drains far beyond that bound.
struct HalfPrecisionRun {
  double drift, bound;
};
HalfPrecisionRun runInHalfPrecision(const std::string& storage, const Gas3& start) {
  SmokeFixture f({"continuity=conservative", "density_clamp=false", "resolution=20", "precision=fp16", "density_storage=" + storage});
  auto sim = f.make();
  sim->setGas(start);
  const double m0 = sim->diagnose().mass;
  const double cell = std::pow(1.0 / 20, 3);
  double bound = 0;  // relative to m0
  for (int s = 0; s < 100; ++s) {
    sim->step();
    bound += std::ldexp(1.0, -11) * (sim->gas().rho.values.cast<double>() - 1.0).abs().sum() * cell / m0;  // rho0 = 1
  }
  return {(sim->diagnose().mass - m0) / m0, bound};
}

TEST(SmokePhysics, TheConservativeContinuityKeepsTheMassInHalfPrecision) {
  for (const bool gentle : {false, true}) {
    const Gas3 start = gentle ? gentlyStirredGas(20) : stirredGas(20);
    const HalfPrecisionRun kept = runInHalfPrecision("difference", start);
    const std::string what = gentle ? "the gently stirred gas" : "the stirred gas";
    if (printing()) std::printf("fp16 %s: drift %.3g, bound %.3g\n", what.c_str(), kept.drift, kept.bound);
    EXPECT_LE(std::abs(kept.drift), kept.bound) << what << ": the mass drifts beyond fp16's rounding of the differences";
    const HalfPrecisionRun whole = runInHalfPrecision("whole", start);
    if (printing()) std::printf("fp16 %s stored whole: drift %.3g\n", what.c_str(), whole.drift);
    EXPECT_LT(whole.drift, -kept.bound) << what << ", rho stored whole: the asymmetric rounding at 1 should drain the mass beyond the bound";
  }
}

// The pulse: rho = rho0 (1 + A exp(-r^2/s^2)) at rest at the centre of the cube. Linear acoustics
// gives the spherical wave rho'(r, t) = A/(2r) [(r - ct) g(r - ct) + (r + ct) g(r + ct)],
// g(q) = exp(-q^2/s^2): its outgoing shell's crest leaves at c. The test finds the crest of the
// radial mean of the simulated density at two times and the analytic crest at the same times.
struct Crest {
  double simulated, analytic;  // cells from the centre
};

double analyticCrest(double ct, double s) {
  double best = 0, at = 0;
  for (double r = 0.01; r < ct + 4 * s; r += 0.001) {
    const double q = r - ct, p = r + ct;
    const double v = (q * std::exp(-q * q / (s * s)) + p * std::exp(-p * p / (s * s))) / (2 * r);
    if (v > best) best = v, at = r;
  }
  return at;
}

double simulatedCrest(const Volume& rho, double rho0) {
  const int n = rho.nx;
  const double centre = n / 2.0, bin = 0.5;
  std::vector<double> sum(size_t(n / bin) + 1, 0), count(sum.size(), 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r = std::sqrt(std::pow(i + 0.5 - centre, 2) + std::pow(j + 0.5 - centre, 2) + std::pow(k + 0.5 - centre, 2));
        const size_t b = size_t(r / bin);
        if (b < sum.size()) sum[b] += rho(i, j, k) - rho0, count[b] += 1;
      }
  // The largest radial mean beyond the first few cells (the centre's trough), refined by a parabola.
  size_t best = 4;
  for (size_t b = 4; b + 1 < sum.size() && (b + 1) * bin < centre; ++b)
    if (count[b] > 0 && sum[b] / count[b] > sum[best] / count[best]) best = b;
  const double y0 = sum[best - 1] / count[best - 1], y1 = sum[best] / count[best], y2 = sum[best + 1] / count[best + 1];
  const double shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2);
  return (best + 0.5 + shift) * bin;
}

TEST(SmokePhysics, ASoundPulsesFrontTravelsAtTheSoundSpeed) {
  const int n = 32;
  const double k = 1.0, gamma = 1, rho0 = 1, c = std::sqrt(k * gamma / rho0);  // the equation of state's sound speed
  // dt well inside the limits (c dt/dx = 0.064), the viscosity just above the damping condition
  // nu >= c^2 dt: little enough to leave the crest where the waves put it.
  SmokeFixture f({"resolution=32", "k=1", "timestep=manual", "dt=0.002", "nu=0.0025"});
  auto sim = f.make();
  const double s = 2.5, amplitude = 0.01;  // cells
  Gas3 g = uniformGas(n, float(rho0));
  for (int kk = 0; kk < n; ++kk)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double r2 = std::pow(i + 0.5 - n / 2.0, 2) + std::pow(j + 0.5 - n / 2.0, 2) + std::pow(kk + 0.5 - n / 2.0, 2);
        g.rho(i, j, kk) = float(rho0 * (1 + amplitude * std::exp(-r2 / (s * s))));
      }
  sim->setGas(g);
  std::vector<Crest> crests;
  for (double t : {0.15, 0.3}) {
    while (sim->time() < t - 1e-9) sim->step();
    const double ct = c * sim->time() * n;  // cells
    crests.push_back({simulatedCrest(sim->gas().rho, rho0), analyticCrest(ct, s)});
    if (printing()) std::printf("t %.3f: crest at %.3f cells, analytic %.3f\n", sim->time(), crests.back().simulated, crests.back().analytic);
  }
  // The centred differences make the scheme dispersive: a wave of wavenumber q moves at the group
  // velocity c cos(q dx) (the 1D symbol sin(q dx)/dx), and the pulse's shell is made mostly of
  // q up to sqrt(2)/s. So the crest lags the analytic one a little, its speed between
  // c cos(sqrt(2) dx/s) and c; a wrong pressure coefficient or sound speed is off by far more.
  const double slowest = std::cos(std::sqrt(2.0) / s);
  for (const Crest& cr : crests) EXPECT_NEAR(cr.simulated, cr.analytic, 1.0) << "the crest, in cells from the centre";
  const double speed = (crests[1].simulated - crests[0].simulated) / (0.15 * n);  // domain/s
  EXPECT_GT(speed / c, slowest) << "the front's speed " << speed << " against c = sqrt(k gamma / rho0) = " << c;
  EXPECT_LT(speed / c, 1.02) << "the front's speed " << speed << " against c = sqrt(k gamma / rho0) = " << c;
}

// The 3D Taylor-Green vortex in the box with free-slip walls: u = A sin(pi x) cos(pi y) cos(pi z),
// v = -A cos(pi x) sin(pi y) cos(pi z), w = 0, divergence-free and an eigenmode of the Laplacian
// (|k|^2 = 3 pi^2): at small amplitude its energy decays as exp(-6 pi^2 nu t). Returns the
// viscosity that the energy's decay implies, over the parameter's.
double vortexViscosityRatio(int n, double nu) {
  SmokeFixture f({"resolution=" + std::to_string(n), "k=1", "nu=" + std::to_string(nu)});
  auto sim = f.make();
  const double a = 0.01;
  Gas3 g = uniformGas(n, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n, z = (k + 0.5) / n;
        g.u(i, j, k) = float(a * std::sin(kPi * x) * std::cos(kPi * y) * std::cos(kPi * z));
        g.v(i, j, k) = float(-a * std::cos(kPi * x) * std::sin(kPi * y) * std::cos(kPi * z));
      }
  sim->setGas(g);
  const double e0 = sim->diagnose().kinetic_energy, until = 1 / (6 * kPi * kPi * nu);  // one e-fold
  while (sim->time() < until) sim->step();
  const double e = sim->diagnose().kinetic_energy;
  return -std::log(e / e0) / (6 * kPi * kPi * sim->time()) / nu;
}

TEST(SmokePhysics, ATaylorGreenVortexDecaysAtItsViscousRate) {
  // The scheme's errors in the decay rate: the 7-point Laplacian's symbol on this mode,
  // 1 - (pi dx)^2/12 (second order, the decay slower); the walls, which hold the normal velocity
  // at 0 in the edge cells, half a cell inside the wall the mode has, so that the discrete vortex
  // is not the mode and sheds energy into faster modes and sound at the walls: first order in dx
  // (faster); the fetch's interpolation, a viscosity of about |u| dx / 2 (first order, faster; with
  // |u| = 0.01 and nu = 0.03 a percent of nu at 16^3). So the error is first order, C dx, and at
  // an e-fold of the energy C stays below 3 (the test checks the order itself too: the error
  // about halves as the cell halves).
  const double nu = 0.03;
  const double coarse = vortexViscosityRatio(16, nu), fine = vortexViscosityRatio(32, nu);
  if (printing()) std::printf("nu implied / nu: 16^3 %.4f, 32^3 %.4f\n", coarse, fine);
  for (auto [ratio, n] : {std::pair{coarse, 16}, std::pair{fine, 32}}) {
    const double dx = 1.0 / n;
    EXPECT_GT(ratio, 1 - std::pow(kPi * dx, 2) / 12) << n << "^3: decays slower than the Laplacian's symbol allows";
    EXPECT_LT(ratio, 1 + 3 * dx) << n << "^3: decays faster than the walls' and the fetch's first-order errors allow";
  }
  EXPECT_LT(std::abs(fine - 1), 0.6 * std::abs(coarse - 1)) << "the error falls as the cell halves (first order: about half)";
}

// A solid-body rotation about the z axis through the box's centre, u = omega (-(y - 1/2), x - 1/2, 0):
// trilinear interpolation of a linear field is exact, so each particle follows the midpoint rule
// x' = (I + theta J + theta^2/2 J^2) x, theta = omega dt exactly: per step a rotation by
// atan2(theta, 1 - theta^2/2) and a radius grown by sqrt(1 + theta^4/4), z unchanged.
TEST(SmokePhysics, ParticlesInASolidBodyRotationFollowTheMidpointRule) {
  const int n = 16, count = 500, steps = 40;
  const double omega = 2, dt = 0.05, theta = omega * dt;
  SmokeFixture f({"particles=" + std::to_string(count), "timestep=manual", "dt=0.05"});
  auto sim = f.make();
  Gas3 g = uniformGas(n, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        g.u(i, j, k) = float(-omega * ((j + 0.5) / n - 0.5));
        g.v(i, j, k) = float(omega * ((i + 0.5) / n - 0.5));
      }
  sim->setGas(g);
  sf::cpu::Points x(count, 3);
  for (int p = 0; p < count; ++p) {
    const double r = 0.05 + 0.25 * (p % 17) / 16.0, a = 0.37 * p;
    x(p, 0) = float(0.5 + r * std::cos(a)), x(p, 1) = float(0.5 + r * std::sin(a)), x(p, 2) = float(0.1 + 0.8 * (p % 29) / 28.0);
  }
  sim->setParticles(x);
  for (int s = 0; s < steps; ++s) sim->moveParticles();
  const sf::cpu::Points got = sim->particles()->positions();
  const double turn = steps * std::atan2(theta, 1 - theta * theta / 2), grow = std::pow(1 + std::pow(theta, 4) / 4, steps / 2.0);
  double worst = 0;
  for (int p = 0; p < count; ++p) {
    const double dx0 = x(p, 0) - 0.5, dy0 = x(p, 1) - 0.5;
    const double ex = 0.5 + grow * (dx0 * std::cos(turn) - dy0 * std::sin(turn)), ey = 0.5 + grow * (dx0 * std::sin(turn) + dy0 * std::cos(turn));
    worst = std::max({worst, std::abs(got(p, 0) - ex), std::abs(got(p, 1) - ey), double(std::abs(got(p, 2) - x(p, 2)))});
  }
  // 40 steps of fp32 arithmetic on positions of order 1: a few 1e-6. An Euler move would be off by
  // r (1 + theta^2)^(steps/2) - r, about 0.05 here, and an exact rotation by 1e-4.
  EXPECT_LT(worst, 1e-5) << "largest distance from the midpoint rule's closed form";
}

// dt = auto with safety = 1: the step at its limits exactly, a strong pulse and a swirl driven by
// a hot emitter, once where the acoustic limit binds (k = 1) and once at the small scene's own k and
// nu (smoke_small.toml), where buoyancy drives the gas until the advective limit binds (without
// it that plume sped up without bound). The one pass must stay finite, its density inside the
// clamp, its speed below the sound speed.
class SmokeAtItsLimits : public ::testing::TestWithParam<const char*> {};

TEST_P(SmokeAtItsLimits, StaysFiniteAndBounded) {
  const int n = 24;
  SmokeFixture f({"resolution=24", "safety=1", GetParam()}, R"(
effects = ["smoke", "temperature", "buoyancy"]
[[emitter]]
x = 0.5
y = 0.2
z = 0.5
radius = 0.12
smoke = 2
temperature = 4
v = 0.5
)");
  auto sim = f.make();
  Gas3 g = stirredGas(n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) g.rho(i, j, k) += 0.3f * float(std::exp(-(std::pow(i - 12.0, 2) + std::pow(j - 14.0, 2) + std::pow(k - 9.0, 2)) / 6.0));
  sim->setGas(g);
  for (int s = 0; s < 300; ++s) sim->step();
  const sf::cpu::Diagnostics d = sim->diagnose();
  EXPECT_EQ(d.nan_count, 0);
  const Gas3 end = sim->gas();
  EXPECT_GE(end.rho.values.minCoeff(), 0.5f);
  EXPECT_LE(end.rho.values.maxCoeff(), 3.0f);
  // Where the acoustic limit binds the gas stays subsonic. At the scene's soft k the hot emitter's
  // lift may carry it past its sound, but not without bound: ten times c is a speed no step of
  // the advective limit reaches, and the run without that limit grew past any bound.
  const bool soft = std::string(GetParam()) != "k=1";
  EXPECT_LT(d.max_speed, (soft ? 10.0 : 1.0) * sim->soundSpeed()) << (soft ? "the lift stays bounded" : "the gas stays subsonic");
}
INSTANTIATE_TEST_SUITE_P(Limits, SmokeAtItsLimits, ::testing::Values("k=1", "nu=5.4e-3"));

}  // namespace
