// Chapter 03's effects, each on a small host of its own (no solver): every pass against its CPU
// twin (smoke_effects_cpu.h) from the same rough input, and an independent answer for each: a
// blob carried by a uniform flow and by a rotation, the mass an emitter adds, cooling's decay,
// buoyancy's closed form, the curl of known flows, what confinement does to a vortex, the
// combustion's budget and decay, and the black-body map's brightness. Also which fields each
// effect makes (its own and no others).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "app/simulation.h"
#include "gl/pass.h"
#include "smoke_effects.h"
#include "smoke_effects_cpu.h"
#include "support/gl_environment.h"

using namespace one_pass_smoke;
using sf::gl::Field;
using sf::gl::PingPong;

namespace {

constexpr double kPi = 3.14159265358979323846;

// What the solver lends its effects, made by the test: the parameters every effect declares
// and those the solver declares for them, a velocity the test fills, the scalars the effects
// registered.
class TestHost : public Host {
 public:
  TestHost(int cells, int scalarCells, int velocityChannels = 4, sf::gl::Precision precision = sf::gl::Precision::F32)
      : n_(cells), m_(scalarCells), precision_(precision),
        velocity_(sf::gl::FieldSpec{cells, cells, 1, velocityChannels, precision, sf::gl::Filter::Nearest, "velocity"}) {
    // The solver's parameters that effects read (one_pass_smoke.h declares them in the program).
    params_.addChoice("scalar_scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack", "bfecc"}, "").rebuilds();
    params_.addBool("scalar_limiter", true, "");
    params_.addFloat("brush_radius", 0.05, 0.001, 1, "domain", "");
    params_.addFloat("brush_amount", 0.5, 0, 100, "1", "");
    for (const auto& spec : effectSpecs())
      if (spec.declareParameters) spec.declareParameters(params_);
    velocity_.read().fill(0, 0, 0, 0);
  }

  const sf::app::Registry& params() const override { return params_; }
  const sf::gl::ShaderLibrary& shaders() const override { return shaders_; }
  const std::vector<Emitter>& emitters() const override { return emitters_; }
  PingPong& velocity() override { return velocity_; }
  int cells() const override { return n_; }
  int scalarCells() const override { return m_; }
  sf::gl::Precision precision() const override { return precision_; }
  double dt() const override { return dt_; }
  double time() const override { return 0; }  // the effects of chapter 03 do not read it
  PingPong* scalar(const std::string& name) override {
    auto it = scalars_.find(name);
    return it == scalars_.end() ? nullptr : it->second;
  }
  void addScalar(const std::string& name, PingPong& field) override { scalars_[name] = &field; }

  sf::app::Registry params_;
  sf::gl::ShaderLibrary shaders_ = sf::gl::ShaderLibrary::reference();
  std::vector<Emitter> emitters_;
  double dt_ = 0.01;

  // The velocity as the twins take it, and the state's other two channels.
  Velocity velocityGrids() {
    const auto c = sf::cpu::splitChannels(velocity_.read().download(), n_, n_, velocity_.read().channels());
    return {c[0], c[1]};
  }
  std::vector<Grid> channels() {
    return sf::cpu::splitChannels(velocity_.read().download(), n_, n_, velocity_.read().channels());
  }
  void setVelocity(const Velocity& v, const Grid* rho = nullptr) {
    Grid zero = Grid::Zero(n_, n_);
    if (velocity_.read().channels() == 2) {
      velocity_.read().upload(std::vector<const Grid*>{&v.u, &v.v});
    } else {
      velocity_.read().upload(std::vector<const Grid*>{&v.u, &v.v, rho ? rho : &zero, &zero});
    }
  }

 private:
  int n_, m_;
  sf::gl::Precision precision_;
  PingPong velocity_;
  std::map<std::string, PingPong*> scalars_;
};

// The effects of `names`, built in order into `host` (as the solver does).
struct Built {
  std::vector<std::unique_ptr<GasEffect>> effects;
  GasEffect& operator[](size_t k) { return *effects[k]; }
};
Built build(TestHost& host, const std::vector<std::string>& names) {
  Built b;
  for (const auto& name : names) b.effects.push_back(makeEffect(name, host));
  return b;
}

// The passes that `effect` adds at `stage`.
sf::gl::PassList passesAt(GasEffect& effect, Stage stage) {
  sf::gl::PassList list;
  effect.addPasses(stage, list);
  return list;
}
void runStage(GasEffect& effect, Stage stage) { passesAt(effect, stage).run(); }

// A deterministic cell-to-cell roughness in [-0.5, 0.5): a stencil that reads the wrong
// neighbour or the wrong grid shows.
float noise(int i, int j, unsigned salt) {
  const unsigned h = (unsigned(i) * 73856093u) ^ (unsigned(j) * 19349663u) ^ (salt * 83492791u);
  return float(h % 1000) / 1000.0f - 0.5f;
}
Grid rough(int m, float base, float amplitude, unsigned salt) {
  Grid g(m, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double x = (i + 0.5) / m, y = (j + 0.5) / m;
      g(j, i) = float(base * (1 + 0.5 * std::sin(2 * kPi * x + salt) * std::cos(3 * kPi * y)) + amplitude * noise(i, j, salt));
    }
  return g;
}
Velocity roughVelocity(int n, float speed) {
  Velocity v{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      v.u(j, i) = float(speed * (std::sin(kPi * x) * std::cos(2 * kPi * y) + 0.3 * noise(i, j, 7)));
      v.v(j, i) = float(speed * (std::cos(3 * kPi * x) * std::sin(kPi * y) - 0.2 * noise(i, j, 9)));
    }
  return v;
}
// u = Omega (-(y - 1/2), x - 1/2): a solid rotation about the centre, curl 2 Omega.
Velocity rotation(int n, float omega) {
  Velocity v{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      v.u(j, i) = float(-omega * ((j + 0.5) / n - 0.5));
      v.v(j, i) = float(omega * ((i + 0.5) / n - 0.5));
    }
  return v;
}
Grid blob(int m, double x0, double y0, double sigma) {
  Grid g(m, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const double dx = (i + 0.5) / m - x0, dy = (j + 0.5) / m - y0;
      g(j, i) = float(std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)));
    }
  return g;
}
double total(const Grid& g) { return g.cast<double>().sum() / double(g.size()); }  // sum g dA on the unit square
struct Centroid {
  double x, y;
};
Centroid centroid(const Grid& g) {
  double s = 0, sx = 0, sy = 0;
  for (int j = 0; j < g.rows(); ++j)
    for (int i = 0; i < g.cols(); ++i) {
      s += g(j, i), sx += g(j, i) * (i + 0.5) / g.cols(), sy += g(j, i) * (j + 0.5) / g.rows();
    }
  return {sx / s, sy / s};
}

float maxAbs(const Grid& g) { return g.abs().maxCoeff(); }
float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// Twin tolerance: both sides do the same fp32 operations in the same order; the GPU may fuse
// a multiply-add or divide through a reciprocal, a few ulps (~1e-7 relative) of the largest
// value involved. 1e-5 of the field's scale (at least 1e-5) leaves margin; a wrong neighbour,
// sign, grid scale or coefficient is off by 1e-3 of the scale or more here (the inputs carry
// 10-50 % roughness). SF_PRINT_TWIN=1 prints how much of it each comparison used.
void expectTwin(const Grid& gpu, const Grid& cpu, const std::string& what) {
  const float tolerance = 1e-5f * std::max(1.0f, maxAbs(cpu));
  if (std::getenv("SF_PRINT_TWIN")) std::printf("%-44s %.3g of the tolerance\n", what.c_str(), maxAbsDiff(gpu, cpu) / tolerance);
  EXPECT_LT(maxAbsDiff(gpu, cpu), tolerance) << what << " (largest |value| " << maxAbs(cpu) << ")";
}

Grid read(PingPong& p) { return p.read().downloadChannel(0); }

// ---- the passes against their twins ------------------------------------------------------------

TEST(EffectsTwin, EmissionAndCoolingMatchTheirTwins) {
  TestHost host(32, 64);
  host.emitters_ = {{0.3, 0.2, 0.07, 1.5, 2.0, 0.7}, {0.8, 0.85, 0.031, 0.4, 0.0, 3.0}};
  host.params_.assign("cooling=1.7");
  host.dt_ = 0.023;
  auto fx = build(host, {"smoke", "temperature", "fire"});
  const Grid s0 = rough(64, 0.4f, 0.2f, 1), t0 = rough(64, 1.0f, 0.3f, 2), f0 = rough(64, 0.3f, 0.1f, 3);
  host.scalar("smoke")->read().upload(s0), host.scalar("temperature")->read().upload(t0), host.scalar("fuel")->read().upload(f0);
  for (size_t k = 0; k < 3; ++k) runStage(fx[k], Sources);
  const float dt = float(host.dt_);
  expectTwin(read(*host.scalar("smoke")), emit(s0, host.emitters_, &Emitter::smoke, dt, 1.0f), "smoke: emit");
  expectTwin(read(*host.scalar("temperature")),
             emit(t0, host.emitters_, &Emitter::temperature, dt, float(std::exp(-1.7 * host.dt_))), "temperature: emit + cool");
  expectTwin(read(*host.scalar("fuel")), emit(f0, host.emitters_, &Emitter::fuel, dt, 1.0f), "fuel: emit");
}

// Each scheme, limited or not, on a smoke grid twice as fine and one 1.5x as fine as the flow.
TEST(EffectsTwin, ScalarTransportMatchesItsTwinForEverySchemeAndGridRatio) {
  for (int m : {64, 48})
    for (const char* scheme : {"semi-lagrangian", "maccormack", "bfecc"})
      for (bool limiter : {false, true}) {
        TestHost host(32, m);
        host.params_.set("scalar_scheme", scheme);
        host.params_.set("scalar_limiter", limiter ? "true" : "false");
        host.dt_ = 0.05;  // up to ~2 smoke cells a step
        const Velocity vel = roughVelocity(32, 0.6f);
        host.setVelocity(vel);
        auto fx = build(host, {"smoke"});
        const Grid s0 = rough(m, 0.5f, 0.5f, 4);
        host.scalar("smoke")->read().upload(s0);
        runStage(fx[0], Transport);
        const Grid cpu = transport(s0, vel, float(host.dt_ * m), 32.0f / float(m), parseScalarScheme(scheme), limiter);
        expectTwin(read(*host.scalar("smoke")), cpu,
                   std::string("smoke: ") + scheme + (limiter ? " limited" : "") + " m=" + std::to_string(m));
      }
}

// On the one-pass state (u, v, rho, 0) and on chapter 02's two-channel velocity.
TEST(EffectsTwin, BuoyancyMatchesItsTwinAndKeepsTheStateChannels) {
  for (int channels : {4, 2}) {
    TestHost host(32, 64, channels);
    host.params_.assign("buoyancy_alpha=0.7"), host.params_.assign("buoyancy_beta=2.5");
    host.dt_ = 0.03;
    const Velocity vel = roughVelocity(32, 0.5f);
    const Grid rho = rough(32, 1.0f, 0.1f, 5);
    host.setVelocity(vel, &rho);
    auto fx = build(host, {"smoke", "temperature", "buoyancy"});
    const Grid s = rough(64, 0.5f, 0.5f, 6), t = rough(64, 1.0f, 0.8f, 7);
    host.scalar("smoke")->read().upload(s), host.scalar("temperature")->read().upload(t);
    runStage(fx[2], Forces);
    const Velocity cpu = buoyancy(vel, s, t, 2.0f, 0.03f, 0.7f, 2.5f);
    const auto out = host.channels();
    expectTwin(out[0], cpu.u, "buoyancy u, channels " + std::to_string(channels));
    expectTwin(out[1], cpu.v, "buoyancy v, channels " + std::to_string(channels));
    if (channels == 4) {
      EXPECT_EQ(maxAbsDiff(out[2], rho), 0.0f) << "buoyancy changed the state's rho";
      EXPECT_EQ(maxAbs(out[3]), 0.0f) << "buoyancy changed the state's 4th channel";
    }
  }
}

TEST(EffectsTwin, CurlAndConfinementMatchTheirTwins) {
  TestHost host(48, 48);
  host.params_.assign("confinement=3");
  host.dt_ = 0.02;
  const Velocity vel = roughVelocity(48, 0.5f);
  const Grid rho = rough(48, 1.0f, 0.1f, 8);
  host.setVelocity(vel, &rho);
  auto fx = build(host, {"vorticity"});
  sf::gl::PassList passes = passesAt(fx[0], Forces);
  ASSERT_EQ(passes.names(), (std::vector<std::string>{"vorticity: curl", "vorticity: confinement"}));
  passes.passes()[0].run();
  std::vector<sf::cpu::NamedArray> dumped;
  fx[0].fields(dumped);
  ASSERT_EQ(dumped.size(), 1u);
  Grid w = Eigen::Map<const Grid>(dumped[0].data.data(), 48, 48);
  const Grid cpuCurl = curl(vel, 48.0f);
  expectTwin(w, cpuCurl, "vorticity: curl");
  passes.passes()[1].run();
  const Velocity cpu = confine(vel, cpuCurl, 3.0f, 1.0f / 48.0f, 0.02f);
  const auto out = host.channels();
  expectTwin(out[0], cpu.u, "vorticity: confinement u");
  expectTwin(out[1], cpu.v, "vorticity: confinement v");
  EXPECT_EQ(maxAbsDiff(out[2], rho), 0.0f) << "confinement changed the state's rho";
}

TEST(EffectsTwin, CombustionMatchesItsTwin) {
  TestHost host(32, 64);
  host.params_.assign("burn_rate=6"), host.params_.assign("ignition=0.9");
  host.params_.assign("heat_per_fuel=1.5"), host.params_.assign("soot_per_fuel=0.25");
  host.dt_ = 0.04;
  auto fx = build(host, {"smoke", "temperature", "fire"});
  const Grid s = rough(64, 0.3f, 0.2f, 10), t = rough(64, 1.0f, 0.8f, 11), f = rough(64, 0.6f, 0.4f, 12);
  host.scalar("smoke")->read().upload(s), host.scalar("temperature")->read().upload(t), host.scalar("fuel")->read().upload(f);
  sf::gl::PassList passes = passesAt(fx[2], Reactions);
  ASSERT_EQ(passes.names(), std::vector<std::string>{"fire: burn"});
  passes.run();
  const Burnt cpu = combust(f, t, s, float(1 - std::exp(-6.0 * 0.04)), 0.9f, 1.5f, 0.25f);
  expectTwin(read(*host.scalar("fuel")), cpu.fuel, "fire: burn, fuel");
  expectTwin(read(*host.scalar("temperature")), cpu.temperature, "fire: burn, temperature");
  expectTwin(read(*host.scalar("smoke")), cpu.smoke, "fire: burn, smoke");
}

// ---- independent answers -------------------------------------------------------------------------

// A Gaussian blob in a uniform flow moves by u t; away from the walls the schemes keep its mass
// (bilinear weights sum to 1; a uniform shift is a convolution). Measured on llvmpipe, printed.
TEST(EffectsPhysics, UniformFlowCarriesABlobByUTAndKeepsItsMass) {
  const double u = 0.3, v = 0.2, t = 0.5;
  struct Case {
    const char* scheme;
    bool limiter;
    double massTolerance;  // relative
  };
  for (const Case& c : {Case{"semi-lagrangian", false, 1e-4}, Case{"maccormack", false, 1e-4}, Case{"maccormack", true, 5e-3},
                        Case{"bfecc", false, 1e-4}, Case{"bfecc", true, 5e-3}}) {
    TestHost host(32, 64);
    host.params_.set("scalar_scheme", c.scheme);
    host.params_.set("scalar_limiter", c.limiter ? "true" : "false");
    const int steps = 40;
    host.dt_ = t / steps;  // 0.24 smoke cells a step along x
    host.setVelocity({Grid::Constant(32, 32, float(u)), Grid::Constant(32, 32, float(v))});
    auto fx = build(host, {"smoke"});
    const Grid s0 = blob(64, 0.3, 0.3, 0.05);
    host.scalar("smoke")->read().upload(s0);
    sf::gl::PassList passes = passesAt(fx[0], Transport);
    for (int k = 0; k < steps; ++k) passes.run();
    const Grid s = read(*host.scalar("smoke"));
    const Centroid a = centroid(s0), b = centroid(s);
    const double drift = std::abs(total(s) / total(s0) - 1);
    std::printf("uniform flow, %-15s limiter %d: centroid moved (%.5f, %.5f) for (%.5f, %.5f), mass drift %.2e\n",
                c.scheme, c.limiter, b.x - a.x, b.y - a.y, u * t, v * t, drift);
    const std::string what = std::string(c.scheme) + (c.limiter ? " limited" : "");
    EXPECT_NEAR(b.x - a.x, u * t, 0.1 / 64) << what;  // a tenth of a smoke cell
    EXPECT_NEAR(b.y - a.y, v * t, 0.1 / 64) << what;
    EXPECT_LT(drift, c.massTolerance) << what;
  }
}

// The flow lives on the coarse grid and the blob on the fine one: a rotation about the centre
// turns the blob's centroid by Omega t about the centre, which it only does if the velocity is
// read at the blob's own point of the domain (a wrong grid ratio turns it about another point).
TEST(EffectsPhysics, RotationTurnsAFinerBlobAboutTheCentre) {
  for (int m : {64, 48}) {
    TestHost host(32, m);
    const double omega = kPi, t = 0.5;  // a quarter turn
    const int steps = 50;
    host.dt_ = t / steps;
    host.setVelocity(rotation(32, float(omega)));
    auto fx = build(host, {"smoke"});
    host.scalar("smoke")->read().upload(blob(m, 0.7, 0.5, 0.06));
    sf::gl::PassList passes = passesAt(fx[0], Transport);
    for (int k = 0; k < steps; ++k) passes.run();
    const Centroid c = centroid(read(*host.scalar("smoke")));
    std::printf("rotation, smoke %d^2 over velocity 32^2: centroid (%.4f, %.4f), expected (0.5, 0.7)\n", m, c.x, c.y);
    EXPECT_NEAR(c.x, 0.5, 0.01) << "m = " << m;
    EXPECT_NEAR(c.y, 0.7, 0.01) << "m = " << m;
  }
}

// A step adds rate dt pi R^2 on each emitter's disk; on the fine grid and the coarse alike.
TEST(EffectsPhysics, EmissionAddsRateTimesDtTimesDiskArea) {
  for (int m : {64, 128}) {
    TestHost host(32, m);
    host.emitters_ = {{0.3, 0.3, 0.1, 2.0, 0, 0}, {0.7, 0.6, 0.05, 0.5, 0, 0}};
    host.dt_ = 0.02;
    auto fx = build(host, {"smoke"});
    runStage(fx[0], Sources);
    const double expected = host.dt_ * kPi * (2.0 * 0.1 * 0.1 + 0.5 * 0.05 * 0.05);
    const double got = total(read(*host.scalar("smoke")));
    std::printf("emission, smoke %d^2: %.6g added, rate dt pi R^2 = %.6g (%.2e relative)\n", m, got, expected,
                got / expected - 1);
    EXPECT_NEAR(got, expected, 3e-3 * expected) << "m = " << m;  // the disk's rim on a grid of R = 3-13 cells
  }
}

TEST(EffectsPhysics, EmissionStaysInsideTheDiskAndNegativeNowhere) {
  TestHost host(32, 64);
  host.emitters_ = {{0.5, 0.25, 0.1, 1.0, 1.0, 0}};
  auto fx = build(host, {"smoke"});
  runStage(fx[0], Sources);
  const Grid s = read(*host.scalar("smoke"));
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const double r = std::hypot((i + 0.5) / 64 - 0.5, (j + 0.5) / 64 - 0.25);
      if (r > 0.1 + 1.0 / 64) {
        ASSERT_EQ(s(j, i), 0.0f) << "cell " << i << "," << j;
      } else if (r < 0.1 - 1.0 / 64) {
        ASSERT_FLOAT_EQ(s(j, i), float(host.dt_)) << "cell " << i << "," << j;
      }
    }
}

// Cooling alone: T(t) = T0 exp(-c t), step after step.
TEST(EffectsPhysics, CoolingDecaysAtItsRate) {
  TestHost host(32, 64);
  host.params_.assign("cooling=2");
  host.dt_ = 0.01;
  auto fx = build(host, {"temperature"});
  host.scalar("temperature")->read().fill(3.0f);
  sf::gl::PassList passes = passesAt(fx[0], Sources);
  ASSERT_EQ(passes.names(), std::vector<std::string>{"temperature: cool"});
  const int steps = 50;
  for (int k = 0; k < steps; ++k) passes.run();
  const Grid t = read(*host.scalar("temperature"));
  const double expected = 3.0 * std::exp(-2.0 * steps * host.dt_);
  EXPECT_NEAR(t.maxCoeff(), expected, 1e-5 * expected);
  EXPECT_NEAR(t.minCoeff(), expected, 1e-5 * expected);
}

// On uniform smoke and temperature the lift is dt (beta T - alpha s) everywhere, up; on a smoke
// ramp s = y it is -dt alpha y_j at each velocity cell's height (the bilinear read is exact for
// a linear field), which it is only if the smoke is read at the velocity cell's place.
TEST(EffectsPhysics, BuoyancyIsItsClosedForm) {
  TestHost host(32, 64);
  host.params_.assign("buoyancy_alpha=0.4"), host.params_.assign("buoyancy_beta=1.5");
  host.dt_ = 0.1;
  auto fx = build(host, {"smoke", "temperature", "buoyancy"});
  host.scalar("smoke")->read().fill(0.5f), host.scalar("temperature")->read().fill(2.0f);
  runStage(fx[2], Forces);
  auto out = host.channels();
  const float expected = float(0.1 * (1.5 * 2.0 - 0.4 * 0.5));
  EXPECT_NEAR(out[1].minCoeff(), expected, 1e-6);
  EXPECT_NEAR(out[1].maxCoeff(), expected, 1e-6);
  EXPECT_EQ(maxAbs(out[0]), 0.0f);

  host.setVelocity({Grid::Zero(32, 32), Grid::Zero(32, 32)});
  Grid ramp(64, 64);
  for (int j = 0; j < 64; ++j) ramp.row(j).setConstant(float((j + 0.5) / 64));
  host.scalar("smoke")->read().upload(ramp), host.scalar("temperature")->read().fill(0);
  runStage(fx[2], Forces);
  out = host.channels();
  for (int j = 1; j < 31; ++j)  // the edge rows read the clamped edge cell
    EXPECT_NEAR(out[1](j, 5), -0.1 * 0.4 * (j + 0.5) / 32, 1e-6) << "row " << j;
}

// The curl of a solid rotation is 2 Omega (away from the walls, where the stencil reads the
// edge cell) and that of a uniform flow is 0.
TEST(EffectsPhysics, CurlOfARotationIsTwiceOmegaAndOfAUniformFlowZero) {
  TestHost host(32, 32);
  auto fx = build(host, {"vorticity"});
  host.setVelocity(rotation(32, 1.7f));
  sf::gl::PassList passes = passesAt(fx[0], Forces);
  passes.passes()[0].run();
  std::vector<sf::cpu::NamedArray> d;
  fx[0].fields(d);
  Grid w = Eigen::Map<const Grid>(d[0].data.data(), 32, 32);
  EXPECT_NEAR(w.block(1, 1, 30, 30).minCoeff(), 3.4, 1e-4);
  EXPECT_NEAR(w.block(1, 1, 30, 30).maxCoeff(), 3.4, 1e-4);
  sf::cpu::Diagnostics diag;
  fx[0].diagnose(diag);
  ASSERT_EQ(diag.extra.size(), 1u);
  EXPECT_EQ(diag.extra[0].first, "curl_max");

  host.setVelocity({Grid::Constant(32, 32, 0.4f), Grid::Constant(32, 32, -0.3f)});
  passes.passes()[0].run();
  d.clear();
  fx[0].fields(d);
  w = Eigen::Map<const Grid>(d[0].data.data(), 32, 32);
  EXPECT_EQ(maxAbs(w), 0.0f);
}

// A Gaussian vortex u = Gamma/(2 pi r) (1 - exp(-r^2/a^2)) tangential: w > 0, peaked at the core.
Velocity lambOseen(int n, double gamma, double a) {
  Velocity v{Grid(n, n), Grid(n, n)};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, r2 = x * x + y * y;
      const double k = r2 > 0 ? gamma / (2 * kPi * r2) * (1 - std::exp(-r2 / (a * a))) : 0;
      v.u(j, i) = float(-k * y), v.v(j, i) = float(k * x);
    }
  return v;
}

TEST(EffectsPhysics, ConfinementIsZeroForUniformVorticity) {
  TestHost host(32, 32);
  host.params_.assign("confinement=5");
  const Velocity start = rotation(32, 2.0f);
  host.setVelocity(start);
  auto fx = build(host, {"vorticity"});
  runStage(fx[0], Forces);
  const Velocity out = host.velocityGrids();
  // Two cells in from the walls (the edge cells' curl reads a clamped neighbour).
  EXPECT_LT(maxAbsDiff(out.u.block(2, 2, 28, 28), start.u.block(2, 2, 28, 28)), 1e-7f);
  EXPECT_LT(maxAbsDiff(out.v.block(2, 2, 28, 28), start.v.block(2, 2, 28, 28)), 1e-7f);
}

// Around a vortex core the force is across the gradient of |w| (tangential), turns the way
// the vortex turns (anticlockwise for w > 0, clockwise for w < 0: it is |w| that peaks at the
// core), has the size epsilon dx |w| (N is a unit vector), and raises the enstrophy.
TEST(EffectsPhysics, ConfinementTurnsWithTheVortexAcrossTheGradientAndRaisesEnstrophy) {
  const int n = 64;
  for (double gamma : {0.2, -0.2}) {
    TestHost host(n, n);
    host.params_.assign("confinement=2");
    host.dt_ = 0.01;
    const Velocity start = lambOseen(n, gamma, 0.08);
    host.setVelocity(start);
    auto fx = build(host, {"vorticity"});
    runStage(fx[0], Forces);
    const Velocity out = host.velocityGrids();
    const Grid w = curl(start, float(n));
    const float dx = 1.0f / n;
    const double sense = gamma > 0 ? 1 : -1;
    int checked = 0;
    for (int j = 4; j < n - 4; ++j)
      for (int i = 4; i < n - 4; ++i) {
        const double x = (i + 0.5) / n - 0.5, y = (j + 0.5) / n - 0.5, r = std::hypot(x, y);
        if (r < 2.0 / n || r > 0.15) continue;  // the core's flat top; the far field, where dt f is near u's rounding
        const double fx_ = (out.u(j, i) - start.u(j, i)) / host.dt_, fy = (out.v(j, i) - start.v(j, i)) / host.dt_;
        const double f = std::hypot(fx_, fy), radial = (fx_ * x + fy * y) / r, turning = sense * (-fx_ * y + fy * x) / r;
        const double size = 2.0 * dx * std::abs(w(j, i));
        ASSERT_GT(turning, 0.98 * f) << "cell " << i << "," << j << ", gamma " << gamma << ": not along the vortex's turn";
        ASSERT_LT(std::abs(radial), 0.1 * f) << "cell " << i << "," << j << ", gamma " << gamma << ": not across the gradient";
        ASSERT_NEAR(f, size, 0.02 * size) << "cell " << i << "," << j << ", gamma " << gamma << ": not epsilon dx |w|";
        ++checked;
      }
    EXPECT_GT(checked, 250);  // the ring 2 dx < r < 0.15: about 280 cells
    const double before = enstrophy(w), after = enstrophy(curl(out, float(n)));
    std::printf("confinement, gamma %+.1f: enstrophy %.6g -> %.6g after one step\n", gamma, before, after);
    EXPECT_GT(after, before * (1 + 1e-3));
  }
}

// Above ignition the fuel decays as exp(-rate t); every unit burned is heat_per_fuel of heat and
// soot_per_fuel of smoke; below ignition nothing burns.
TEST(EffectsPhysics, CombustionKeepsItsBudgetAndDecaysAtItsRate) {
  TestHost host(16, 32);
  host.params_.assign("burn_rate=3"), host.params_.assign("ignition=0.5");
  host.params_.assign("heat_per_fuel=2"), host.params_.assign("soot_per_fuel=0.3");
  host.dt_ = 0.02;
  auto fx = build(host, {"smoke", "temperature", "fire"});
  Grid fuel = rough(32, 1.0f, 0.5f, 13), heat = Grid::Constant(32, 32, 1.0f);
  heat.block(0, 0, 32, 8).setConstant(0.2f);  // the left quarter below ignition
  host.scalar("fuel")->read().upload(fuel), host.scalar("temperature")->read().upload(heat);
  host.scalar("smoke")->read().fill(0);
  sf::gl::PassList passes = passesAt(fx[2], Reactions);
  const int steps = 25;
  for (int k = 0; k < steps; ++k) passes.run();
  const Grid f = read(*host.scalar("fuel")), t = read(*host.scalar("temperature")), s = read(*host.scalar("smoke"));
  const double burnt = total(fuel) - total(f);
  EXPECT_NEAR((total(t) - total(heat)) / 2.0, burnt, 1e-5 * burnt) << "heat = heat_per_fuel x fuel burned";
  EXPECT_NEAR(total(s) / 0.3, burnt, 1e-5 * burnt) << "soot = soot_per_fuel x fuel burned";
  const double decay = std::exp(-3.0 * steps * host.dt_);
  EXPECT_NEAR(f(10, 20), fuel(10, 20) * decay, 1e-5) << "burning fuel decays as exp(-rate t)";
  EXPECT_EQ(maxAbsDiff(f.block(0, 0, 32, 8), fuel.block(0, 0, 32, 8)), 0.0f) << "fuel burned below ignition";
  sf::cpu::Diagnostics d;
  fx[2].diagnose(d);
  ASSERT_EQ(d.extra.size(), 2u);
  EXPECT_NEAR(d.extra[0].second, total(f), 1e-6);
  double burning = 0;  // the fuel where it is hot enough, times the fraction a step burns
  for (int j = 0; j < 32; ++j)
    for (int i = 8; i < 32; ++i) burning += f(j, i);
  EXPECT_NEAR(d.extra[1].second, burning / (32 * 32) * (1 - std::exp(-3.0 * host.dt_)), 1e-6) << "burned";
}

// The black-body map through lib/display.frag: black at 0, white at 1, brightness that never
// falls along the way.
TEST(EffectsPicture, BlackBodyMapIsBlackAtZeroAndMonotoneInLuminance) {
  const int w = 256;
  Field ramp(sf::gl::FieldSpec{w, 1, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "ramp"});
  std::vector<float> values(w);
  for (int i = 0; i < w; ++i) values[size_t(i)] = float(i) / (w - 1);
  ramp.upload(values);
  Field out(sf::gl::FieldSpec{w, 1, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "picture"});
  out.bindAsTarget();
  const sf::gl::Program display = sf::gl::Program::fullscreen(sf::gl::ShaderLibrary::reference(), "lib/display.frag");
  sf::gl::drawColormap(display, ramp, 0, 0.0f, 1.0f, 3);
  const std::vector<float> rgba = out.download();
  auto luminance = [&](int i) { return 0.2126 * rgba[4 * i] + 0.7152 * rgba[4 * i + 1] + 0.0722 * rgba[4 * i + 2]; };
  EXPECT_EQ(luminance(0), 0.0) << "not black at 0";
  EXPECT_NEAR(luminance(w - 1), 1.0, 1e-6) << "not white at 1";
  for (int i = 1; i < w; ++i) ASSERT_GT(luminance(i), luminance(i - 1)) << "luminance falls at t = " << values[size_t(i)];
}

// ---- what each effect makes ------------------------------------------------------------------------

// The fields an effect's construction made, by name (what --describe and the tests see).
std::vector<std::string> fieldsMadeBy(TestHost& host, const std::string& name, Built& keep) {
  const auto before = sf::gl::fieldsMadeSoFar();
  keep.effects.push_back(makeEffect(name, host));
  std::vector<std::string> names;
  for (const auto& f : sf::gl::liveFields())
    if (f.serial > before) names.push_back(f.name);
  return names;
}

TEST(EffectsBuild, EachEffectMakesItsOwnFieldsAndNoOthers) {
  using V = std::vector<std::string>;
  {
    TestHost host(16, 32);
    Built keep;
    EXPECT_EQ(fieldsMadeBy(host, "smoke", keep), (V{"smoke", "smoke"}));
    EXPECT_EQ(fieldsMadeBy(host, "temperature", keep), (V{"temperature", "temperature"}));
    EXPECT_EQ(fieldsMadeBy(host, "buoyancy", keep), V{});
    EXPECT_EQ(fieldsMadeBy(host, "vorticity", keep), V{"curl"});
    EXPECT_EQ(fieldsMadeBy(host, "fire", keep), (V{"fuel", "fuel"}));
    // No emitters: no emission passes; the temperature still cools.
    V names;
    for (int stage = 0; stage < kStages; ++stage)
      for (auto& e : keep.effects) {
        sf::gl::PassList l;
        e->addPasses(stage, l);
        for (const auto& n : l.names()) names.push_back(n);
      }
    EXPECT_EQ(names, (V{"temperature: cool", "fire: burn", "buoyancy", "vorticity: curl", "vorticity: confinement",
                        "smoke: advect", "temperature: advect", "fuel: advect"}));
  }
  {
    TestHost host(16, 32);
    host.params_.set("scalar_scheme", "maccormack");
    host.emitters_ = {{0.5, 0.1, 0.05, 1, 0, 0}};  // smoke only
    Built keep;
    EXPECT_EQ(fieldsMadeBy(host, "smoke", keep), (V{"smoke", "smoke", "smoke forward", "smoke backward"}));
    EXPECT_EQ(passesAt(keep[0], Sources).names(), V{"smoke: emit"});
    EXPECT_EQ(passesAt(keep[0], Transport).names(), (V{"smoke: forward", "smoke: backward", "smoke: correct"}));
    EXPECT_EQ(fieldsMadeBy(host, "temperature", keep),
              (V{"temperature", "temperature", "temperature forward", "temperature backward"}));
    EXPECT_EQ(passesAt(keep[1], Sources).names(), V{"temperature: cool"});  // the emitter gives no heat
  }
  {
    TestHost host(16, 32);
    host.params_.set("scalar_scheme", "bfecc");
    Built keep;
    EXPECT_EQ(fieldsMadeBy(host, "smoke", keep),
              (V{"smoke", "smoke", "smoke forward", "smoke backward", "smoke compensated"}));
    EXPECT_EQ(passesAt(keep[0], Transport).names(),
              (V{"smoke: forward", "smoke: backward", "smoke: compensate", "smoke: advect compensated"}));
  }
  {
    TestHost host(16, 32);
    EXPECT_THROW(makeEffect("fire", host), std::logic_error) << "fire built without smoke and temperature";
    EXPECT_THROW(makeEffect("sparks", host), std::logic_error);
  }
}

// Left-drag adds to each scalar effect's own field (chapter 00's brush: brush_amount at the
// centre, brush_radius in domain units, on the smoke grid); right-drag erases, never below 0.
TEST(EffectsBuild, TheBrushPaintsAndErasesEachScalar) {
  TestHost host(16, 64);
  host.params_.assign("brush_radius=0.1"), host.params_.assign("brush_amount=0.5");
  auto fx = build(host, {"smoke", "temperature", "buoyancy", "vorticity", "fire"});
  sf::app::Brush brush;
  brush.x = 0.25f, brush.y = 0.75f;
  for (auto& e : fx.effects) e->paint(brush);
  for (const char* name : {"smoke", "temperature", "fuel"}) {
    const Grid g = read(*host.scalar(name));
    EXPECT_NEAR(g(47, 15), 0.5f * std::pow(1 - 2 * std::pow(0.5 / 6.4, 2), 2), 1e-5) << name << " at the brush";
    EXPECT_EQ(g(10, 50), 0.0f) << name << " far from the brush";
    EXPECT_NEAR(total(g), 0.5 * kPi * 0.1 * 0.1 / 3, 0.02 * 0.5 * kPi * 0.01 / 3) << name << ": the bump's integral";
  }
  brush.erase = true;
  for (int k = 0; k < 2; ++k)
    for (auto& e : fx.effects) e->paint(brush);
  for (const char* name : {"smoke", "temperature", "fuel"}) EXPECT_EQ(maxAbs(read(*host.scalar(name))), 0.0f) << name;
}

TEST(EffectsBuild, EffectsDrawTheirOwnPictures) {
  TestHost host(16, 32);
  auto fx = build(host, {"smoke", "temperature", "buoyancy", "vorticity", "fire"});
  Field target(sf::gl::FieldSpec{32, 32, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "picture"});
  const std::map<std::string, size_t> owner = {{"smoke", 0}, {"temperature", 1}, {"curl", 3}, {"fuel", 4}, {"fire", 4}};
  for (const auto& [show, k] : owner)
    for (size_t e = 0; e < fx.effects.size(); ++e) {
      target.bindAsTarget();
      EXPECT_EQ(fx[e].draw(show).has_value(), e == k) << "effect " << e << " drawing " << show;
    }
  // The fire picture of hot gas without soot is the black-body colour of T / temperature_display.
  host.scalar("temperature")->read().fill(1.0f);
  host.scalar("smoke")->read().fill(0.0f);
  target.bindAsTarget();
  fx[4].draw("fire");
  const auto rgba = target.download();
  EXPECT_NEAR(rgba[0], 1.0, 1e-6);
  EXPECT_NEAR(rgba[1], 1.0, 1e-6);
  EXPECT_NEAR(rgba[2], 1.0, 1e-6);
}

}  // namespace
