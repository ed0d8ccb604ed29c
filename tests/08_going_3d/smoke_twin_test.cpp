// Chapter 08's 3D smoke: each GPU pass against its CPU twin (smoke_3d_cpu.h) on a 16^3 cube, from
// states rough enough that a wrong neighbour, axis, wall or coefficient shows: the one pass (both
// continuity forms, fp32 and fp16), the emitters (scalars and velocity), buoyancy, a scalar's
// advection and the particles' move. Also: the effects a scene leaves out are neither built nor
// allocated, and the one pass is one layered draw a step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gl/volume.h"
#include "smoke_3d_cpu.h"
#include "smoke_fixture.h"

using namespace going3d;
using sf::test::ch08::runPass;
using sf::test::ch08::SmokeFixture;

namespace {

const double kPi = 3.14159265358979323846;

// A value in [-0.5, 0.5) from a hash of the cell: roughness no smooth mistake can hide behind.
double roughness(int i, int j, int k, unsigned salt) {
  return double((unsigned(i) * 2654435761u + unsigned(j) * 40503u + unsigned(k) * 9973u + salt * 7919u) % 997u) / 997.0 - 0.5;
}

// A gas with a density wave a few percent deep, a velocity that is smooth, rough and crosses the
// walls on every axis, unequal on the three axes.
Gas3 testGas(int n, float rho0, float speed) {
  Gas3 g = uniformGas(n, rho0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n, z = (k + 0.5) / n;
        g.rho(i, j, k) = float(rho0 * (1 + 0.04 * std::cos(2 * kPi * x + kPi * y - 0.5 * kPi * z) + 0.03 * roughness(i, j, k, 1)));
        g.u(i, j, k) = float(speed * (std::cos(kPi * y) * std::sin(3 * kPi * x + 0.4) + 0.25 * roughness(i, j, k, 2)));
        g.v(i, j, k) = float(speed * (std::sin(2 * kPi * z) * std::cos(kPi * y + 0.2) - 0.35 * roughness(i, j, k, 3)));
        g.w(i, j, k) = float(speed * (0.7 * std::cos(2 * kPi * x) * std::sin(kPi * z + 0.3) + 0.3 * roughness(i, j, k, 4)));
      }
  return g;
}

Volume testScalar(int n, unsigned salt) {
  Volume q(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) q(i, j, k) = float(0.5 + 0.4 * std::sin(0.7 * i + 0.3 * j * j - 0.45 * k) + 0.2 * roughness(i, j, k, salt));
  return q;
}

void upload(sf::gl::PingPong& f, const Volume& v) { f.read().upload(std::vector<float>(v.values.data(), v.values.data() + v.values.size())); }
Volume download(sf::gl::PingPong& f, int n) { return sf::cpu::splitVolumeChannels(f.read().download(), n, n, n, 1)[0]; }

// Both sides do the same fp32 operations in the same order (as chapter 03's twin test says): the
// GPU may fuse a multiply and an add, a few ulps of the largest value a result is made of; 1e-5 of
// the field's scale (at least 1e-5 absolute) allows that, where a wrong stencil, sign, wall or
// coefficient is off by 1e-3 of the scale or more. fp16 adds one ulp of the stored result
// (OpenGL lets the conversion to half round either way): 2^-10 of the field's largest value.
void expectClose(const Volume& gpu, const Volume& cpu, const std::string& what, bool fp16 = false) {
  const float largest = cpu.values.abs().maxCoeff();
  const float tolerance = 1e-5f * std::max(1.0f, largest) + (fp16 ? std::ldexp(1.0f, -10) * largest * 1.01f : 0.0f);
  const float diff = (gpu.values - cpu.values).abs().maxCoeff();
  if (std::getenv("SF_PRINT_TWIN")) std::printf("%-36s %.3g of the tolerance\n", what.c_str(), diff / tolerance);
  EXPECT_LE(diff, tolerance) << what << ": GPU and CPU twin differ (max |gpu - cpu|; tolerance " << tolerance << ")";
}

void expectGasClose(const Gas3& gpu, const Gas3& cpu, const std::string& what, bool fp16 = false) {
  expectClose(gpu.rho, cpu.rho, what + ": rho", fp16);
  expectClose(gpu.u, cpu.u, what + ": u", fp16);
  expectClose(gpu.v, cpu.v, what + ": v", fp16);
  expectClose(gpu.w, cpu.w, what + ": w", fp16);
}

OnePass3Constants constantsOf(Smoke3D& sim, const sf::app::Registry& p) {
  return {float(sim.dt()), float(sim.dx()), p.f("nu"), sim.equationOfState(), p.b("density_clamp"), p.choice("continuity") == "conservative"};
}

// The one pass: one step of the bare gas (no effects: the one pass is the whole step).
void checkOnePass(const std::vector<std::string>& sets, const std::string& what, bool fp16 = false) {
  SmokeFixture f(sets);
  auto sim = f.make();
  const int n = sim->width();
  sim->setGas(testGas(n, f.params.f("rho0"), 0.6f));
  const Gas3 in = sim->gas();  // as stored (fp16 rounds the upload)
  sim->step();
  expectGasClose(sim->gas(), onePassStep3(in, constantsOf(*sim, f.params)), what, fp16);
}

TEST(SmokeTwin, OnePassAdvectiveMatchesItsTwin) { checkOnePass({}, "one pass (advective)"); }
TEST(SmokeTwin, OnePassConservativeMatchesItsTwin) { checkOnePass({"continuity=conservative"}, "one pass (conservative)"); }
TEST(SmokeTwin, OnePassWithTheClampAndAStifferGasMatchesItsTwin) {
  // A state past the clamp's range in places, gamma 3 and the pressure clamp.
  checkOnePass({"gamma=3", "pressure_clamp=true", "k=0.4", "nu=8e-3"}, "one pass (gamma 3, clamps)");
}
TEST(SmokeTwin, OnePassInHalfPrecisionMatchesItsTwin) { checkOnePass({"precision=fp16"}, "one pass (fp16)", true); }
TEST(SmokeTwin, OnePassOnAnUnevenGridMatchesItsTwin) { checkOnePass({"resolution=13"}, "one pass (13^3)"); }

// The density clamp: a gas with cells outside [0.5, 3] rho0 comes back inside, as the twin says.
TEST(SmokeTwin, DensityClampMatchesItsTwin) {
  SmokeFixture f;
  auto sim = f.make();
  Gas3 g = testGas(16, 1, 0.2f);
  g.rho(3, 4, 5) = 0.2f, g.rho(10, 2, 7) = 3.8f, g.rho(0, 15, 0) = 0.05f;
  sim->setGas(g);
  const Gas3 in = sim->gas();
  sim->step();
  const Gas3 gpu = sim->gas();
  expectGasClose(gpu, onePassStep3(in, constantsOf(*sim, f.params)), "one pass (density clamp)");
  EXPECT_GE(gpu.rho.values.minCoeff(), 0.5f);
  EXPECT_LE(gpu.rho.values.maxCoeff(), 3.0f);
}

const char* kEmitterScene = R"(
effects = ["smoke", "temperature", "buoyancy"]
[[emitter]]
x = 0.3
y = 0.25
z = 0.6
radius = 0.17
smoke = 2
temperature = 1.5
[[emitter]]
x = 0.7
y = 0.6
z = 0.35
radius = 0.1
smoke = 0.5
temperature = 3
u = 0.2
v = -0.1
w = 0.3
)";

TEST(SmokeTwin, EmittersMatchTheirTwins) {
  SmokeFixture f({"cooling=0.8"}, kEmitterScene);
  auto sim = f.make();
  const int n = sim->width();
  const float dt = float(sim->dt());
  upload(*sim->scalar("smoke"), testScalar(n, 5));
  upload(*sim->scalar("temperature"), testScalar(n, 6));
  const Volume smoke = download(*sim->scalar("smoke"), n), heat = download(*sim->scalar("temperature"), n);
  runPass(*sim, "smoke: emit");
  runPass(*sim, "temperature: emit");
  expectClose(download(*sim->scalar("smoke"), n), emitScalar(smoke, sim->balls(&Emitter3::smoke), dt), "smoke: emit");
  expectClose(download(*sim->scalar("temperature"), n), emitScalar(heat, sim->balls(&Emitter3::temperature), dt), "temperature: emit");

  // The cooling rides in the temperature's transport.
  sim->setGas(testGas(n, 1, 0.4f));
  const Gas3 moving = sim->gas();
  const Volume warm = download(*sim->scalar("temperature"), n);
  runPass(*sim, "temperature: advect + cool");
  const float keep = float(std::exp(-0.8 * double(dt)));
  expectClose(download(*sim->scalar("temperature"), n), advectScalar(warm, moving, dt * float(n), keep), "temperature: advect + cool");

  sim->setGas(testGas(n, 1, 0.3f));
  const Gas3 in = sim->gas();
  runPass(*sim, "emitters: velocity");
  expectGasClose(sim->gas(), emitVelocity(in, sim->balls(&Emitter3::smoke)), "emitters: velocity");
}

// The emitter's ball adds about rate dt 4/3 pi R^3 a step (its rim a one-cell ramp): the
// independent answer for the twins' coverage. A ball of R = 4 cells: the ramp's volume is the
// shell's, exact to O(1/R^2) of it, within 2 %.
TEST(SmokeTwin, AnEmitterAddsItsRateOverItsBallsVolume) {
  SmokeFixture f({}, R"(
effects = ["smoke"]
[[emitter]]
x = 0.5
y = 0.5
z = 0.5
radius = 0.25
smoke = 3
)");
  auto sim = f.make();
  runPass(*sim, "smoke: emit");
  const double n = sim->width(), added = download(*sim->scalar("smoke"), sim->width()).values.cast<double>().sum() / (n * n * n);
  const double expected = 3 * sim->dt() * 4.0 / 3.0 * kPi * std::pow(0.25, 3);
  EXPECT_NEAR(added / expected, 1, 0.02) << "emitted " << added << ", the ball's rate dt 4/3 pi R^3 is " << expected;
}

TEST(SmokeTwin, BuoyancyAndAdvectionMatchTheirTwins) {
  SmokeFixture f({"buoyancy_alpha=0.3", "buoyancy_beta=1.7"}, kEmitterScene);
  auto sim = f.make();
  const int n = sim->width();
  const float dt = float(sim->dt());
  upload(*sim->scalar("smoke"), testScalar(n, 7));
  upload(*sim->scalar("temperature"), testScalar(n, 8));
  sim->setGas(testGas(n, 1, 0.5f));
  const Volume smoke = download(*sim->scalar("smoke"), n), heat = download(*sim->scalar("temperature"), n);
  const Gas3 in = sim->gas();
  runPass(*sim, "buoyancy");
  const Gas3 lifted = sim->gas();
  expectGasClose(lifted, buoyancy(in, smoke, heat, dt, 0.3f, 1.7f), "buoyancy");
  runPass(*sim, "smoke: advect");
  expectClose(download(*sim->scalar("smoke"), n), advectScalar(smoke, lifted, dt * float(n)), "smoke: advect");
}

TEST(SmokeTwin, ParticleMoveMatchesItsTwin) {
  SmokeFixture f({"particles=2000"});
  auto sim = f.make();
  sim->setGas(testGas(16, 1, 0.8f));
  const Gas3 g = sim->gas();
  const sf::cpu::Points x = sim->particles()->positions();
  sim->moveParticles();
  sf::cpu::Points cpuVelocity;
  const sf::cpu::Points cpu = moveParticles(x, g, float(sim->dt()), kWallGap3, &cpuVelocity);
  const sf::cpu::Points gpu = sim->particles()->positions();
  // Positions of order 1, moved by dt |u| ~ 0.03: the same fp32 operations, a few ulps of 1.
  EXPECT_LE((gpu - cpu).abs().maxCoeff(), 2e-6f) << "positions";
  EXPECT_LE((sim->particles()->velocities() - cpuVelocity).abs().maxCoeff(), 1e-5f) << "velocities";
  EXPECT_GE(gpu.minCoeff(), kWallGap3 / 16 - 1e-7f);
  EXPECT_LE(gpu.maxCoeff(), 1 - kWallGap3 / 16 + 1e-7f);
}

// A scene's effects alone are built: the bare gas holds the state pair and nothing else, and its
// step is one layered draw.
TEST(SmokeTwin, EffectsLeftOutAreNeitherBuiltNorAllocated) {
  const std::uint64_t before = sf::gl::fieldsMadeSoFar();
  SmokeFixture f;
  auto sim = f.make();
  int made = 0;
  for (const sf::gl::LiveField& live : sf::gl::liveFields())
    if (live.serial > before) {
      ++made;
      EXPECT_EQ(live.name, "state");
      EXPECT_EQ(live.depth, 16);
      EXPECT_EQ(live.bytes, size_t(16 * 16 * 16 * 4 * 4)) << "RGBA32F: 16 bytes a cell";
    }
  EXPECT_EQ(made, 2) << "the state's ping-pong pair";
  EXPECT_EQ(sim->depth(), 16) << "a cube: as deep as it is wide";
  EXPECT_EQ(sim->passes().names(), std::vector<std::string>({"one pass"}));
  const long draws = sf::gl::volumeDrawCount();
  sim->step();
  EXPECT_EQ(sf::gl::volumeDrawCount() - draws, 1);
  EXPECT_EQ(sim->scalar("smoke"), nullptr);
}

TEST(SmokeTwin, TheScenesEffectsBuildTheirPassesInTheStepsOrder) {
  SmokeFixture f({"particles=64"}, kEmitterScene);
  auto sim = f.make();
  EXPECT_EQ(sim->passes().names(),
            std::vector<std::string>({"smoke: emit", "temperature: emit", "emitters: velocity", "buoyancy", "one pass",
                                      "smoke: advect", "temperature: advect + cool", "particles: move"}));
}

}  // namespace
