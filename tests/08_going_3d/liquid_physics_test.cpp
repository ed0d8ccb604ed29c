// Chapter 08's 3D liquid against answers the twin cannot share: a pool at rest stays at rest (its
// particles' speed and its surface's height bounded over a stated time), the particles' count is
// kept, a blob in free fall under gravity 4 follows x(t) = x0 - g t^2 / 2 before it touches
// anything, a dam break's front moves out along the floor, no particle ends inside the stone or
// under the terrain, and the hard cases (a fast stone through the liquid, all particles in one
// cell, dt at the acoustic limit) stay finite. Also the jet's emitter: what it pours, where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "liquid_3d_cpu.h"
#include "liquid_fixture.h"

using namespace going3d;
using sf::test::ch08::kObstacleScene;
using sf::test::ch08::LiquidFixture;
using sf::test::ch08::poolScene;

namespace {

double quantile(std::vector<float> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[size_t(q * double(v.size() - 1))];
}
std::vector<float> column(const Points& x, int axis) {
  std::vector<float> out(size_t(x.rows()));
  for (Eigen::Index p = 0; p < x.rows(); ++p) out[size_t(p)] = x(p, axis);
  return out;
}
double maxSpeed(const Points& u) { return u.rows() ? std::sqrt(u.square().rowwise().sum().maxCoeff()) : 0; }
bool finite(Liquid3D& sim) { return sim.particles().positions().isFinite().all() && sim.particles().velocities().isFinite().all(); }

void runUntil(Liquid3D& sim, double t) {
  while (sim.time() < t - 1e-9) sim.step();
}

}  // namespace

TEST(LiquidPhysics08, APoolAtRestStaysAtRest) {
  // A pool 0.3 deep over the whole floor, at rest, the walls' density on: for 0.5 s (about ten
  // sound crossings of the pool's depth, c ~ 7 domain/s) its particles stay slow, far below
  // the 1.5 domain/s a fall from the surface to the floor would give, and its surface (the
  // 99th percentile of the particles' heights) moves by less than a cell.
  LiquidFixture f(poolScene(0.3), {"wall_density=true", "particles=4000"});
  auto sim = f.make();
  const size_t count = sim->particles().size();
  const double surface0 = quantile(column(sim->particles().positions(), 1), 0.99);
  double fastest = 0, lowest = surface0, highest = surface0;
  while (sim->time() < 0.5) {
    sim->step();
    if (sim->steps() % 10 == 0) {
      const Points x = sim->particles().positions();
      fastest = std::max(fastest, maxSpeed(sim->particles().velocities()));
      const double s = quantile(column(x, 1), 0.99);
      lowest = std::min(lowest, s), highest = std::max(highest, s);
    }
  }
  std::printf("pool at rest over 0.5 s: fastest particle %.4g domain/s, surface %.4g .. %.4g (start %.4g)\n", fastest, lowest, highest, surface0);
  EXPECT_LT(fastest, 0.2) << "domain/s: a pool at rest stays slow (an eighth of the fall)";
  EXPECT_LT(highest - lowest, 1.0 / 16) << "its surface moves less than a cell";
  EXPECT_EQ(sim->particles().size(), count) << "no particle is lost or made";
  EXPECT_TRUE(finite(*sim));
}

TEST(LiquidPhysics08, ABlobFallsFreelyUnderGravityFour) {
  // A ball of liquid at rest at y0 = 0.7, nothing under it until it has fallen 0.45: for
  // t = 0.3 s its centre of mass follows y0 - g t^2 / 2 (g = 4: 0.18) and its mean velocity -g t.
  // The pressure inside the blob pushes as much up as down; the particles step the semi-implicit
  // Euler way (the velocity first, then the position), behind the exact fall by g t dt / 2, which
  // the band allows with the splat's lattice: 0.01 domain units, 3 % of the speed.
  LiquidFixture f("[[liquid]]\nkind = \"ball\"\nx = 0.5\ny = 0.7\nz = 0.5\nradius = 0.15\n", {"particles=4000", "wall_density=true"});
  auto sim = f.make();
  const double y0 = sim->particles().positions().col(1).mean();
  runUntil(*sim, 0.3);
  const double t = sim->time(), g = 4;
  const double y = sim->particles().positions().col(1).mean(), v = sim->particles().velocities().col(1).mean();
  std::printf("free fall: t = %.4g s, mean y %.5g (exact %.5g), mean v %.5g (exact %.5g), dt %.3g s\n", t, y, y0 - g * t * t / 2, v, -g * t, sim->dt());
  EXPECT_NEAR(y, y0 - g * t * t / 2, 0.01);
  EXPECT_NEAR(v, -g * t, 0.03 * g * t);
  EXPECT_GT(sim->particles().positions().col(1).minCoeff(), 0.1) << "it touched nothing yet";
}

TEST(LiquidPhysics08, ADamBreaksFrontMovesAlongTheFloorAndTheCountIsKept) {
  // Chapter 05's dam break in 3D, with chapter 05's r = 0.05: a column a = 0.25 wide, 0.5 high
  // against the wall x = 0. After 0.3 s (Martin & Moyce's T = t sqrt(2 g / a) = 1.7) the front
  // (the 99th percentile of x of the particles lower than a / 4) has left the column by more than
  // 0.4 a; the 16^3 grid, a column four cells wide, lags Martin & Moyce's Z = 2 there (chapter
  // 05 compares at 128^2), and the paper's r = 0.5 (PIC's damping) slows it further.
  LiquidFixture f("[[liquid]]\nkind = \"box\"\nx0 = 0.0\ny0 = 0.0\nz0 = 0.0\nx1 = 0.25\ny1 = 0.5\nz1 = 1.0\n",
                  {"particles=4000", "wall_density=true", "r=0.05"});
  auto sim = f.make();
  const size_t count = sim->particles().size();
  const auto front = [&] {
    const Points x = sim->particles().positions();
    std::vector<float> low;
    for (Eigen::Index p = 0; p < x.rows(); ++p)
      if (x(p, 1) < 0.0625) low.push_back(x(p, 0));
    return quantile(low, 0.99);
  };
  const double start = front();
  runUntil(*sim, 0.3);
  const double moved = front();
  std::printf("dam break: front %.4g at t = 0, %.4g at t = %.4g s\n", start, moved, sim->time());
  EXPECT_GT(moved, start + 0.1);
  EXPECT_EQ(sim->particles().size(), count);
  const Points x = sim->particles().positions();
  EXPECT_GT(x.minCoeff(), 0.0f);
  EXPECT_LT(x.maxCoeff(), 1.0f);
}

TEST(LiquidPhysics08, NoParticleEndsInsideTheStoneOrUnderTheTerrain) {
  // The stone sits in the pool, the bump under it; after 0.2 s no particle is inside either, by
  // this test's own distances (kObstacleScene's numbers), not the solver's.
  LiquidFixture f(poolScene(0.45) + kObstacleScene, {"obstacles=true", "wall_density=true", "particles=4000"});
  auto sim = f.make();
  runUntil(*sim, 0.2);
  const Points x = sim->particles().positions();
  int inStone = 0, underTerrain = 0, nearStone = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const double dx = x(p, 0) - 0.6, dy = x(p, 1) - 0.35, dz = x(p, 2) - 0.45;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    inStone += r < 0.15, nearStone += r < 0.2;
    const double bx = x(p, 0) - 0.3, bz = x(p, 2) - 0.6;
    underTerrain += x(p, 1) < 0.1 + 0.15 * std::exp(-(bx * bx + bz * bz) / (0.2 * 0.2));
  }
  EXPECT_EQ(inStone, 0);
  EXPECT_EQ(underTerrain, 0);
  EXPECT_GT(nearStone, 50) << "the liquid is there, around the stone";
  EXPECT_TRUE(finite(*sim));
}

TEST(LiquidPhysics08, AFastStoneThroughTheLiquidStaysFinite) {
  // The stone round a circle of radius 0.25 once every 0.3 s: 5.2 domain/s through the pool,
  // several times the liquid's own speeds; dt = auto takes its speed into the advective limit.
  LiquidFixture f(poolScene(0.4) + "[stone]\nx = 0.5\ny = 0.25\nz = 0.5\nradius = 0.12\npath = \"circular\"\npath_radius = 0.25\nperiod = 0.3\n",
                  {"obstacles=true", "wall_density=true", "particles=4000"});
  auto sim = f.make();
  for (int s = 0; s < 60; ++s) sim->step();
  EXPECT_TRUE(finite(*sim));
  const sf::cpu::Diagnostics d = sim->diagnose();
  EXPECT_EQ(d.nan_count, 0);
  EXPECT_EQ(particlesInside3d(sim->particles().positions(), sim->obstacleField()->obstacles(), sim->time()), 0);
  EXPECT_LT(maxSpeed(sim->particles().velocities()), 50) << "domain/s: bounded";
}

TEST(LiquidPhysics08, AllParticlesInOneCellStayFinite) {
  LiquidFixture f(poolScene(0.3), {"wall_density=true", "particles=2000"});
  auto sim = f.make();
  Points x(2000, 3), u = Points::Zero(2000, 3);
  for (int p = 0; p < 2000; ++p) x(p, 0) = 0.5f + 0.001f * float(p % 7), x(p, 1) = 0.5f + 0.001f * float(p % 5), x(p, 2) = 0.5f + 0.001f * float(p % 3);
  sim->setParticles(x, u);
  for (int s = 0; s < 50; ++s) sim->step();
  EXPECT_TRUE(finite(*sim));
  EXPECT_EQ(sim->diagnose().nan_count, 0);
  EXPECT_LT(maxSpeed(sim->particles().velocities()), 100);
}

TEST(LiquidPhysics08, DtAtTheAcousticLimitStaysFinite) {
  // safety = 1: dt = dx / c, the explicit pressure's limit itself, for a dam break.
  LiquidFixture f("[[liquid]]\nkind = \"box\"\nx0 = 0.0\ny0 = 0.0\nz0 = 0.0\nx1 = 0.4\ny1 = 0.6\nz1 = 1.0\n", {"safety=1", "wall_density=true", "particles=4000"});
  auto sim = f.make();
  for (int s = 0; s < 80; ++s) sim->step();
  EXPECT_TRUE(finite(*sim));
  EXPECT_EQ(sim->diagnose().nan_count, 0);
  EXPECT_LT(maxSpeed(sim->particles().velocities()), 20);
}

TEST(LiquidPhysics08, TheJetPoursThroughItsDiscAtItsRate) {
  // emit3d on its own: rate dt a step (the fraction carried), on the disc across the velocity,
  // spread along it by the step's travel, with the jet's velocity; and the buffer's end.
  JetEmitter3 e;
  e.x = 0.1f, e.y = 0.5f, e.z = 0.5f, e.radius = 0.05f, e.u = 1.0f, e.v = 1.0f, e.w = 0.0f, e.rate = 1000;
  std::vector<double> owed;
  std::uint64_t rng = 9;
  long total = 0;
  const double dt = 0.0037;
  const double s = std::sqrt(0.5);
  for (int step = 0; step < 100; ++step) {
    const Emission3 out = emit3d({e}, owed, dt, 1000000, rng);
    total += out.positions.rows();
    for (Eigen::Index p = 0; p < out.positions.rows(); ++p) {
      const double dx = out.positions(p, 0) - e.x, dy = out.positions(p, 1) - e.y, dz = out.positions(p, 2) - e.z;
      const double along = (dx + dy) * s, across2 = dx * dx + dy * dy + dz * dz - along * along;
      ASSERT_GE(along, -1e-6);
      ASSERT_LE(along, std::sqrt(2.0) * dt + 1e-6);
      ASSERT_LE(across2, e.radius * e.radius * (1 + 1e-4));
      ASSERT_EQ(out.velocities(p, 0), 1.0f);
      ASSERT_EQ(out.velocities(p, 1), 1.0f);
    }
  }
  EXPECT_EQ(total, long(std::floor(1000 * dt * 100 + 1e-9)));
  const Emission3 full = emit3d({e}, owed, 0.1, 10, rng);
  EXPECT_EQ(full.positions.rows(), 10);
  EXPECT_TRUE(full.full);
}

TEST(LiquidPhysics08, TheJetFillsItsBufferAndStops) {
  LiquidFixture f(poolScene(0.05) + "[[emitter]]\nx = 0.1\ny = 0.6\nz = 0.5\nradius = 0.08\nu = 1.5\nv = 0.5\nw = 0.0\nrate = 100000\n",
                  {"emitter=true", "particles=500", "max_particles=3000"});
  auto sim = f.make();
  const size_t seeded = sim->particles().size();
  for (int s = 0; s < 100 && !sim->emitterFull(); ++s) sim->step();
  EXPECT_TRUE(sim->emitterFull());
  EXPECT_EQ(sim->particles().size(), 3000u);
  EXPECT_GT(seeded, 0u);
  for (int s = 0; s < 10; ++s) sim->step();
  EXPECT_TRUE(finite(*sim));
}
