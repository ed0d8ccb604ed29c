// Chapter 08's 3D liquid: each GPU pass of its own against its CPU twin (liquid_3d_cpu.h,
// obstacles_3d_cpu.h) on a 16^3 cube, from states rough enough that a wrong neighbour, axis,
// wall, sign or coefficient shows: the forces (both pressure forms, with the walls' and the
// obstacles' densities), the move (RK2 and Euler), the blend as the step runs it, the mouse's
// push, the obstacle density, boundary and push out, and three whole steps against step3d. Also
// the walls' share of the kernel against the closed form of a ball cut by a plane, and the
// effects left out not built.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gl/volume.h"
#include "liquid_3d_cpu.h"
#include "liquid_fixture.h"
#include "obstacles_3d_cpu.h"

using namespace going3d;
using sf::test::ch08::kObstacleScene;
using sf::test::ch08::LiquidFixture;
using sf::test::ch08::poolScene;
using sf::test::ch08::runLiquidPass;

namespace {

// Particles over the whole cube (a few near every wall and inside the obstacles), velocities
// rough on every axis.
void roughParticles(int count, std::uint32_t seed, Points* x, Points* u, float speed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> at(0.005f, 0.995f), v(-speed, speed);
  *x = Points(count, 3), *u = Points(count, 3);
  for (int p = 0; p < count; ++p)
    for (int a = 0; a < 3; ++a) (*x)(p, a) = at(rng), (*u)(p, a) = v(rng);
}

Velocity3d roughVelocity(int n, std::uint32_t seed, float speed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> v(-speed, speed);
  Velocity3d out{Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)};
  for (Volume* c : {&out.u, &out.v, &out.w})
    for (Eigen::Index k = 0; k < c->values.size(); ++k) c->values[k] = v(rng);
  return out;
}

void uploadNewVelocity(Liquid3D& sim, const Velocity3d& u) {
  const Volume zero(u.u.nx, u.u.ny, u.u.nz);
  sim.velocityNew().read().upload(sf::cpu::interleaveVolumes({&u.u, &u.v, &u.w, &zero}));
}

// Both sides do the same float operations in the same order; the GPU may fuse a multiply and an
// add and llvmpipe's exp differs from the C library's by an ulp or two: 1e-5 of a field's scale
// (at least 1e-6 absolute) allows that, where a wrong neighbour, sign, wall or coefficient is off
// by 1e-3 of the scale or more.
double tolerance(const Eigen::ArrayXf& expected) { return std::max(1e-6, 1e-5 * double(expected.abs().maxCoeff())); }

void expectVolumeNear(const Volume& got, const Volume& want, const char* what) {
  const double tol = tolerance(want.values);
  int bad = 0;
  for (int k = 0; k < want.nz; ++k)
    for (int j = 0; j < want.ny; ++j)
      for (int i = 0; i < want.nx; ++i)
        if (!(std::abs(got(i, j, k) - want(i, j, k)) <= tol) && ++bad <= 3)
          ADD_FAILURE() << what << " at (" << i << ", " << j << ", " << k << "): GPU " << got(i, j, k) << ", CPU " << want(i, j, k) << " (tolerance " << tol << ")";
  EXPECT_EQ(bad, 0) << what << ": cells off";
}

void expectPointsNear(const Points& got, const Points& want, double tol, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  int bad = 0;
  for (Eigen::Index p = 0; p < want.rows(); ++p)
    for (int a = 0; a < 3; ++a)
      if (!(std::abs(got(p, a) - want(p, a)) <= tol) && ++bad <= 3)
        ADD_FAILURE() << what << " of particle " << p << " axis " << a << ": GPU " << got(p, a) << ", CPU " << want(p, a) << " (tolerance " << tol << ")";
  EXPECT_EQ(bad, 0) << what << ": values off";
}

// The solver's grid after a splat of rough particles, its u^{n+1} after the forces, and the twin's.
void checkForces(const std::vector<std::string>& sets, const std::string& scene) {
  LiquidFixture f(poolScene(0.4) + scene, sets);
  auto sim = f.make();
  Points x, u;
  roughParticles(3000, 7, &x, &u);
  sim->setParticles(x, u);
  sim->splatter().splat(sim->particles(), sim->splatOptions());
  if (ObstacleField3d* o = sim->obstacleField()) o->update(0.3);
  sim->applyForces();
  const Grid3d grid = sim->readGrid();
  const Volume obstacle = sim->obstacleField() ? obstacleDensity3d(sim->obstacleField()->obstacles(), 16, 0.3, sim->restDensity(), 3) : Volume();
  const Velocity3d want = applyForces3d(grid, sim->wallDensity(), obstacle, sim->forces(), float(sim->dt()), 1.0f / 16);
  const Velocity3d got = sim->readNewVelocity();
  expectVolumeNear(got.u, want.u, "u^{n+1}");
  expectVolumeNear(got.v, want.v, "v^{n+1}");
  expectVolumeNear(got.w, want.w, "w^{n+1}");
}

}  // namespace

TEST(LiquidTwin08, ForcesMatchTheTwinWithTheEquationOfState) { checkForces({"wall_density=true"}, ""); }
TEST(LiquidTwin08, ForcesMatchTheTwinWithGammaThreeAndNoClamp) { checkForces({"gamma=3", "pressure_clamp=false"}, ""); }
TEST(LiquidTwin08, ForcesMatchTheTwinInThePapersFormWithObstacles) {
  checkForces({"pressure=paper", "k=2", "wall_density=true", "obstacles=true"}, kObstacleScene);
}

TEST(LiquidTwin08, MoveMatchesTheTwinForBothIntegrators) {
  for (const char* integrator : {"rk2", "euler"}) {
    LiquidFixture f(poolScene(0.3), {std::string("integrator=") + integrator, "timestep=manual", "dt=0.02"});
    auto sim = f.make();
    Points x, u;
    roughParticles(4000, 3, &x, &u);
    sim->setParticles(x, u);
    const Velocity3d field = roughVelocity(16, 5, 2.0f);
    uploadNewVelocity(*sim, field);
    sim->moveThroughGrid();
    Points want = x;
    move3d(want, field, 0.02f, 16, integrator == std::string("rk2") ? Integrator::RK2 : Integrator::Euler);
    expectPointsNear(sim->particles().positions(), want, 1e-6, integrator);
    EXPECT_TRUE((sim->particles().velocities() == u).all()) << "the move keeps the blend's velocity";
    const Points got = sim->particles().positions();
    EXPECT_GE(got.minCoeff(), pic_flip::kWallGap / 16 - 1e-7) << "clamped into the box";
    EXPECT_LE(got.maxCoeff(), 1 - pic_flip::kWallGap / 16 + 1e-7);
  }
}

TEST(LiquidTwin08, BlendAsTheStepRunsItMatchesTheTransferTwin) {
  LiquidFixture f(poolScene(0.3), {"r=0.3"});
  auto sim = f.make();
  Points x, u;
  roughParticles(3000, 11, &x, &u);
  sim->setParticles(x, u);
  sim->splatter().splat(sim->particles(), sim->splatOptions());
  const Velocity3d after = roughVelocity(16, 13);
  uploadNewVelocity(*sim, after);
  sim->blendGridIntoParticles();
  const Grid3d g = sim->readGrid();
  Points want = u;
  blend3d(x, want, {g.u, g.v, g.w}, after, 0.3f);
  expectPointsNear(sim->particles().velocities(), want, 1e-5, "blended velocity");
}

TEST(LiquidTwin08, TheMousePushMatchesTheTwin) {
  LiquidFixture f(poolScene(0.3), {"brush_radius=0.2", "timestep=manual", "dt=0.01"});
  auto sim = f.make();
  Points x, u;
  roughParticles(3000, 17, &x, &u);
  sim->setParticles(x, u);
  sim->paint(sf::app::Brush{0.4f, 0.3f, 0.05f, -0.02f, false});
  Points wantX = x, wantU = u;
  brushPush3d(wantX, wantU, 0.4f, 0.3f, 0.05f, -0.02f, 0.2f, 0.01f, 16);
  expectPointsNear(sim->particles().positions(), wantX, 1e-6, "pushed position");
  expectPointsNear(sim->particles().velocities(), wantU, 1e-5, "pushed velocity");
  EXPECT_GT((sim->particles().positions() - x).abs().maxCoeff(), 0.01) << "the brush moved some particles";
}

TEST(LiquidTwin08, ObstaclePassesMatchTheTwin) {
  LiquidFixture f(poolScene(0.3) + kObstacleScene + "path = \"circular\"\npath_radius = 0.1\nperiod = 2\n", {"obstacles=true"});
  auto sim = f.make();
  ObstacleField3d* o = sim->obstacleField();
  ASSERT_NE(o, nullptr);
  const Obstacles3& shapes = o->obstacles();
  // density, at a time the moving stone is elsewhere than at t = 0
  EXPECT_TRUE(o->update(0.7)) << "the moving stone redraws the density";
  EXPECT_FALSE(o->update(0.7)) << "nothing moved since";
  const Volume density = sf::cpu::splitVolumeChannels(o->density().download(), 16, 16, 16, 1)[0];
  expectVolumeNear(density, obstacleDensity3d(shapes, 16, 0.7, sim->restDensity(), 3), "rho_obstacle");
  // boundary
  Velocity3d u = roughVelocity(16, 19);
  uploadNewVelocity(*sim, u);
  o->boundary(sim->velocityNew());
  liquidBoundary3d(u, shapes, 0.7);
  const Velocity3d got = sim->readNewVelocity();
  expectVolumeNear(got.u, u.u, "bounded u");
  expectVolumeNear(got.v, u.v, "bounded v");
  expectVolumeNear(got.w, u.w, "bounded w");
  // push out, particles everywhere (some deep in the stone and under the terrain)
  Points x, pu;
  roughParticles(4000, 23, &x, &pu);
  ASSERT_GT(particlesInside3d(x, shapes, 0.7), 200);
  sim->setParticles(x, pu);
  o->pushOut(sim->particles());
  Points wantX = x, wantU = pu;
  pushOut3d(wantX, wantU, shapes, 0.7, 16);
  expectPointsNear(sim->particles().positions(), wantX, 2e-6, "pushed-out position");
  expectPointsNear(sim->particles().velocities(), wantU, 1e-5, "pushed-out velocity");
  EXPECT_EQ(particlesInside3d(sim->particles().positions(), shapes, 0.7), 0) << "none left inside";
}

TEST(LiquidTwin08, ThreeWholeStepsMatchTheTwin) {
  LiquidFixture f(poolScene(0.35) + kObstacleScene, {"obstacles=true", "wall_density=true", "timestep=manual", "dt=0.004", "particles=4000"});
  auto sim = f.make();
  Points x = sim->particles().positions(), u = sim->particles().velocities();
  StepOptions3 o;
  o.radius = 3, o.mass = sim->mass(), o.forces = sim->forces(), o.r = 0.5f, o.dt = 0.004f, o.rho0 = sim->restDensity();
  o.obstacles = &sim->obstacleField()->obstacles();
  for (int s = 0; s < 3; ++s) {
    o.time = sim->time();
    sim->step();
    step3d(x, u, sim->wallDensity(), o, 16);
  }
  // The splat's sums differ in their order of addition (atomics or blending), a few ulps a cell;
  // three steps of forces amplify that by k dt / dx at most: 1e-5 domain units in position.
  expectPointsNear(sim->particles().positions(), x, 1e-5, "position after three steps");
  expectPointsNear(sim->particles().velocities(), u, 2e-3, "velocity after three steps");
}

TEST(LiquidTwin08, TheWallsShareIsTheBallCutByAPlane) {
  // A cell whose centre lies d cells from one wall and farther than l from the others: the share
  // of W3 beyond that wall is the integral over r > d of W3(r) times the area of the sphere of
  // radius r beyond the plane, 2 pi r (r - d), computed here by Simpson's rule.
  const int n = 16;
  const float l = 3;
  const Volume f = wallFraction3d(n, Kernel::Exponential, l);
  for (int i = 0; i < 3; ++i) {
    const double d = i + 0.5;
    const int steps = 2000;
    double sum = 0;
    for (int s = 0; s <= steps; ++s) {
      const double r = d + (l - d) * s / steps, weight = (s == 0 || s == steps) ? 1 : (s % 2 ? 4 : 2);
      sum += weight * kernelW3d(Kernel::Exponential, float(r), l) * 2 * 3.14159265358979 * r * (r - d);
    }
    const double share = sum * (l - d) / steps / 3;
    // The lattice of 4^3 points a cell is a midpoint rule: its error on the kernel's kink at r = l
    // and the cut is a few 1e-3 of the share.
    EXPECT_NEAR(f(i, 8, 8), share, 0.005) << "cell " << i << " from the wall x = 0";
    EXPECT_NEAR(f(n - 1 - i, 8, 8), share, 0.005) << "the mirror cell at x = 1";
    EXPECT_NEAR(f(8, i, 8), share, 0.005) << "along y";
    EXPECT_NEAR(f(8, 8, i), share, 0.005) << "along z";
  }
  EXPECT_EQ(f(8, 8, 8), 0.0f) << "far from every wall";
  EXPECT_GT(f(0, 0, 0), f(0, 8, 8)) << "a corner loses more";
}

TEST(LiquidTwin08, EffectsLeftOutAreNotBuilt) {
  LiquidFixture f(poolScene(0.3) + kObstacleScene);
  auto sim = f.make();
  for (const sf::gl::Pass& p : sim->passes().passes())
    for (const char* name : {"obstacle density", "obstacle boundary", "push out", "emit"}) EXPECT_NE(p.name, name);
  EXPECT_EQ(sim->obstacleField(), nullptr);
  EXPECT_EQ(sim->wallDensity().size(), 0u);
  LiquidFixture g(poolScene(0.3) + kObstacleScene, {"obstacles=true"});
  auto with = g.make();
  std::vector<std::string> names;
  for (const sf::gl::Pass& p : with->passes().passes()) names.push_back(p.name);
  const std::vector<std::string> expected = {"dt limits", "obstacle density", std::string("splat ") + splatting::name(with->splatOptions().method),
                                             "normalise", "forces", "obstacle boundary", "blend", "move", "push out"};
  EXPECT_EQ(names, expected);
}
