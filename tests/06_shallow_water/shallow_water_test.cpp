// Chapter 06's GPU solver against its CPU twins (shallow_water_cpu.h): each pass of one step fed
// the GPU's own input (so that one pass's rounding does not hide in the next), for both
// variants; whole steps against stepParticles and stepEulerian; what the effects and variants
// allocate; and the mesh display, whose shading is checked against Lambert's law worked out here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>

#include "gl/canvas.h"
#include "gl/field.h"
#include "shallow_water.h"
#include "shallow_water_cpu.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace shallow_water;

namespace {

struct Fixture : sf::test::SceneFixture<ShallowWater, chapter> {
  explicit Fixture(std::vector<std::string> sets = {}, const std::string& sceneFile = "")
      : SceneFixture("chapters/06_shallow_water/scenes/", sets, sceneFile) {}
};

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// Water with every case a pass meets on an n x n grid: a deep block in the lower left against two
// walls, a shallower cloud beside it, particles on every wall, heights 0.02-0.2, velocities in
// [-0.5, 0.5] domain/s (the ones at the walls heading out through them).
ParticleState testWater(int n) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), speed(-0.5f, 0.5f);
  std::vector<std::array<float, 5>> p;
  for (int k = 0; k < 1500; ++k) p.push_back({0.01f + 0.45f * unit(rng), 0.01f + 0.5f * unit(rng), speed(rng), speed(rng), 0.1f + 0.1f * unit(rng)});
  for (int k = 0; k < 300; ++k) p.push_back({0.5f + 0.45f * unit(rng), 0.3f + 0.6f * unit(rng), speed(rng), speed(rng), 0.02f + 0.03f * unit(rng)});
  const float g = pic_flip::kWallGap / float(n);
  const float walls[][4] = {{g, g, -0.5f, -0.5f}, {1 - g, 0.5f, 0.5f, 0}, {0.3f, 1 - g, 0, 0.5f}, {g, 0.7f, -0.5f, 0}};
  for (const auto& w : walls) p.push_back({w[0], w[1], w[2], w[3], 0.05f});
  ParticleState s;
  s.positions.resize(Eigen::Index(p.size()), 2);
  s.velocities.resize(Eigen::Index(p.size()), 2);
  s.heights.resize(Eigen::Index(p.size()), 1);
  for (size_t k = 0; k < p.size(); ++k) {
    s.positions(k, 0) = p[k][0], s.positions(k, 1) = p[k][1];
    s.velocities(k, 0) = p[k][2], s.velocities(k, 1) = p[k][3];
    s.heights(k, 0) = p[k][4];
  }
  return s;
}

}  // namespace

// ---- one step, pass by pass -----------------------------------------------------------------

struct Case {
  bool wallCorrection = true;
  std::string r = "0.05";
  std::string integrator = "rk2";
  std::string forceX = "0.7";
};
std::ostream& operator<<(std::ostream& o, const Case& c) {
  return o << "wall_correction=" << c.wallCorrection << " r=" << c.r << " integrator=" << c.integrator << " force_x=" << c.forceX;
}

class ParticlePassTest : public ::testing::TestWithParam<Case> {};

TEST_P(ParticlePassTest, EachPassMatchesItsTwin) {
  const Case c = GetParam();
  Fixture f({"timestep=manual", "dt=2e-3", std::string("wall_correction=") + (c.wallCorrection ? "true" : "false"), "r=" + c.r,
             "integrator=" + c.integrator, "force_x=" + c.forceX, "force_y=-0.3"},
            "lake_at_rest_small.toml");
  auto sim = f.make();
  const int n = sim->width();
  ASSERT_EQ(n, 64);
  const float dx = 1.0f / float(n), dt = 2e-3f;
  const ParticleState start = testWater(n);
  sim->setParticles(start);
  sim->step();
  ASSERT_FLOAT_EQ(float(sim->dt()), dt);
  const StepOptions o = sim->options();
  EXPECT_FLOAT_EQ(o.force.x, std::stof(c.forceX));
  EXPECT_FLOAT_EQ(o.force.y, -0.3f);
  EXPECT_EQ(o.wallCorrection, c.wallCorrection);

  // The correction: the twin's floats as uploaded, or ones.
  if (c.wallCorrection) {
    EXPECT_EQ(maxAbsDiff(sim->correction(), wallCorrection(n, Kernel::Exponential, 3.0f)), 0.0f);
    EXPECT_GT(sim->correction().maxCoeff(), 1.5f);
  } else {
    EXPECT_EQ(maxAbsDiff(sim->correction(), Grid::Ones(n, n)), 0.0f);
  }

  // The splat with heights: chapter 04's direct sum with m h_p per particle. The rasterizer adds
  // a cell's ~100 terms in another order (chapter 04's bound, 1e-5 of h ~ 0.2: 2e-6 abs).
  const GridState grid = sim->readGrid();
  const GridState cpuGrid = splatting::normalise(splatting::splatDirect(start.positions, start.velocities, o.mass, o.kernel, o.radius, n,
                                                                        &start.heights));
  EXPECT_LT(maxAbsDiff(grid.density, cpuGrid.density), 2e-6f);
  EXPECT_LT(maxAbsDiff(grid.u, cpuGrid.u), 2e-5f);
  // Independent: the deep block's middle (away from its edges and the walls) splats its mean
  // height 0.15 within the jitter's noise; the corner of the box no particle reaches is dry.
  // (64 across on 64^2: the mass makes one particle a cell of height h_p splat h_p; the block
  // holds 1500 / (0.225 n^2) = 1.6 a cell of mean height 0.15.)
  EXPECT_NEAR(grid.density(16, 14), 0.15f * 1500.0f / (0.45f * 0.5f * float(n * n)), 0.06f);
  EXPECT_EQ(grid.density(60, 3), 0.0f);

  // The surface pass on the GPU's grid: h = h_raw x the correction, exactly the same product.
  const Grid h = sim->readHeight();
  const Grid expectedH = c.wallCorrection ? Grid(grid.density * sim->correction()) : grid.density;
  EXPECT_LT(maxAbsDiff(h, expectedH), 1e-7f);

  // Forces and walls on the GPU's grid and height: the twin's float operations per cell (a
  // fused multiply-add is a few ulps of |dt g grad s| ~ 0.02 domain/s).
  const Velocity after = sim->readNewVelocity();
  const Velocity expected =
      density_pressure::walls(heightForces({grid.u, grid.v}, h, sim->ground(), o.gravity, o.force, dt, dx));
  EXPECT_LT(maxAbsDiff(after.u, expected.u), 1e-6f);
  EXPECT_LT(maxAbsDiff(after.v, expected.v), 1e-6f);
  // Independent: no flow into a wall from its edge cells; and where no particle reaches (dry,
  // flat ground far from the water: cell (60, 3)) only f acts, u = dt f.
  EXPECT_EQ(after.u.col(0).abs().maxCoeff() + after.u.col(n - 1).abs().maxCoeff(), 0.0f);
  EXPECT_EQ(after.v.row(0).abs().maxCoeff() + after.v.row(n - 1).abs().maxCoeff(), 0.0f);
  EXPECT_NEAR(after.u(60, 3), dt * o.force.x, 1e-8f);
  EXPECT_NEAR(after.v(60, 3), dt * o.force.y, 1e-8f);

  // Blend and move on the GPU's grids; the heights ride along unchanged.
  ParticleState cpu = start;
  pic_flip::blend(cpu.positions, cpu.velocities, {grid.u, grid.v}, after, std::stof(c.r), n);
  pic_flip::move(cpu.positions, after, dt, n, c.integrator == "rk2" ? pic_flip::Integrator::RK2 : pic_flip::Integrator::Euler);
  const ParticleState gpu = sim->readParticles();
  EXPECT_LT(maxAbsDiff(gpu.velocities, cpu.velocities), 2e-5f);
  EXPECT_LT(maxAbsDiff(gpu.positions, cpu.positions), 1e-6f);
  EXPECT_EQ(maxAbsDiff(gpu.heights, start.heights), 0.0f) << "a particle's height never changes";
  const float gap = pic_flip::kWallGap / float(n);
  EXPECT_GE(gpu.positions.minCoeff(), gap * (1 - 1e-4f));
  EXPECT_LE(gpu.positions.maxCoeff(), 1 - gap * (1 - 1e-4f));
}

INSTANTIATE_TEST_SUITE_P(Passes, ParticlePassTest,
                         ::testing::Values(Case{true, "0.05", "rk2", "0.7"}, Case{false, "0.05", "rk2", "0.7"},
                                           Case{true, "1", "euler", "0"}, Case{true, "0", "rk2", "-2"}));

// The forces pass alone, against an answer written out here: on water at rest whose surface is a
// plane s = a x + c (flat ground, h = a x + c), -g grad(s) = (-g a, 0) in every cell away from
// the walls, plus f. Eulerian, so h is exactly the plane (no splat).
TEST(ShallowWater, ForcesOnAPlaneSurfaceAreMinusGTimesItsSlopePlusF) {
  Fixture f({"solver=eulerian", "timestep=manual", "dt=1e-3", "force_x=0.5", "force_y=0.25", "resolution=32"}, "dam_break_dry_small.toml");
  auto sim = f.make();
  const int n = sim->width();
  GridWater w{Grid(n, n), {Grid::Zero(n, n), Grid::Zero(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) w.h(j, i) = 0.05f + 0.1f * (i + 0.5f) / n;
  sim->setGridWater(w);
  sim->step();
  const Velocity u = sim->readNewVelocity();
  const float g = 9.81f, dt = 1e-3f;
  // The velocity was zero, so advection keeps it zero and the height moves by nothing.
  for (int j = 1; j < n - 1; ++j)
    for (int i = 1; i < n - 1; ++i) {
      ASSERT_NEAR(u.u(j, i), dt * (-g * 0.1f + 0.5f), 2e-6f) << i << "," << j;
      ASSERT_NEAR(u.v(j, i), dt * 0.25f, 2e-6f) << i << "," << j;
    }
}

// ---- the eulerian variant, pass by pass --------------------------------------------------------

class EulerianPassTest : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(EulerianPassTest, EachPassMatchesItsTwin) {
  const auto [scheme, form] = GetParam();
  Fixture f({"solver=eulerian", "timestep=manual", "dt=2e-3", "velocity_scheme=" + scheme, "continuity=" + form, "force_x=0.4"},
            "lake_at_rest_small.toml");
  auto sim = f.make();
  ASSERT_EQ(sim->variant(), Variant::Eulerian);
  const int n = sim->width();
  const float dx = 1.0f / float(n), dt = 2e-3f;
  // A lake with a dam's step in it and a swirl, and a dry strip on the right (so h >= 0 acts).
  GridWater w{Grid(n, n), {Grid(n, n), Grid(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
      w.h(j, i) = i > 56 ? 0.0f : (x < 0.4f ? 0.15f : 0.05f) + 0.01f * std::sin(7 * y);
      w.u.u(j, i) = 0.8f * std::sin(3.1f * y) * (i > 56 ? 1.0f : 0.5f);
      w.u.v(j, i) = -0.6f * std::sin(2.3f * x);
    }
  // And a column the flow leaves on both sides faster than it holds water (10 domain/s either
  // way: 0.64 of a cell's height through each face in one step, once MacCormack has carried them),
  // where the continuity step goes below zero and the dry pass must set h = 0.
  for (int j = 0; j < n; ++j) w.u.u(j, 39) = -10, w.u.u(j, 40) = 0, w.u.u(j, 41) = 10;
  sim->setGridWater(w);
  sim->step();
  const StepOptions o = sim->options();
  GridWater cpu = w;
  stepEulerian(cpu, sim->ground(), o);
  // Advection and the continuity step: the same bilinear reads and float operations (1e-6 of
  // h ~ 0.15; the backtrace's rounding moves a sample by ~1e-7 of a cell).
  const Grid h = sim->readHeight();
  EXPECT_LT(maxAbsDiff(h, cpu.h), 2e-6f);
  EXPECT_GE(h.minCoeff(), 0.0f) << "a cell may dry, never go below zero";
  if (scheme == "maccormack") {  // (the semi-Lagrangian step smears the column's velocities out)
    const Velocity carried = density_pressure::advectVelocity(w.u, dt / dx, o.velocityScheme, o.limiter);
    ASSERT_LT(density_pressure::continuity(w.h, carried, dt, dx, o.continuity, false, 1.0f).minCoeff(), -0.01f)
        << "the case where the dry pass acts";
    EXPECT_EQ(h.col(40).minCoeff(), 0.0f);
  }
  // Forces and walls on the GPU's own height (and the twin's u*). The velocity reaches 10
  // domain/s, whose bilinear samples the two sides round differently by ~1e-5 of it: 1e-4 abs;
  // a force of the wrong sign is off by 2 dt g |grad s| ~ 0.1.
  const Velocity ustar = density_pressure::advectVelocity(w.u, dt / dx, o.velocityScheme, o.limiter);
  const Velocity expected = density_pressure::walls(heightForces(ustar, h, sim->ground(), o.gravity, o.force, dt, dx));
  const Velocity after = sim->readNewVelocity();
  EXPECT_LT(maxAbsDiff(after.u, expected.u), 1e-4f);
  EXPECT_LT(maxAbsDiff(after.v, expected.v), 1e-4f);
  EXPECT_LT(maxAbsDiff(after.u, cpu.u.u), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(Eulerian, EulerianPassTest,
                         ::testing::Values(std::pair<std::string, std::string>{"semi-lagrangian", "conservative"},
                                           std::pair<std::string, std::string>{"semi-lagrangian", "advective"},
                                           std::pair<std::string, std::string>{"maccormack", "conservative"}));

// ---- whole steps -------------------------------------------------------------------------------

// 20 steps of the small dry dam break against stepParticles, the GPU's auto dt given to the twin
// each step. The splat sums in another order (~1e-6 of h a step); FLIP carries each step's
// difference on, so the bounds are ~20 steps' worth, ~10x what a correct run shows and far below
// a wrong pass (a force of the wrong sign: ~0.1 domain/s after one step).
TEST(ShallowWater, StepsOfTheDryDamBreakMatchTheTwin) {
  Fixture f({"resolution=32", "particles_across=32"}, "dam_break_dry_small.toml");
  auto sim = f.make(7);
  const int n = sim->width();
  ParticleState cpu = sim->readParticles();
  ASSERT_EQ(cpu.positions.rows(), 16 * 32);
  float worstU = 0, worstX = 0, worstH = 0;
  for (int s = 0; s < 20; ++s) {
    sim->step();
    StepOptions o = sim->options();
    o.dt = float(sim->dt());
    const StepResult r = stepParticles(cpu, sim->ground(), sim->correction(), o, n);
    worstH = std::max(worstH, maxAbsDiff(sim->readHeight(), r.height));
    const ParticleState gpu = sim->readParticles();
    worstU = std::max(worstU, maxAbsDiff(gpu.velocities, cpu.velocities));
    worstX = std::max(worstX, maxAbsDiff(gpu.positions, cpu.positions));
  }
  EXPECT_LT(worstH, 1e-4f);
  EXPECT_LT(worstU, 2e-3f);
  EXPECT_LT(worstX, 2e-5f);
  EXPECT_GT(sim->readParticles().velocities.col(0).maxCoeff(), 0.3f) << "the dam broke: the water runs right";
}

TEST(ShallowWater, StepsOfTheEulerianDamBreakMatchTheTwin) {
  Fixture f({"resolution=32", "solver=eulerian"}, "dam_break_wet_small.toml");
  auto sim = f.make();
  const int n = sim->width();
  const GridState g0 = sim->readGrid();
  GridWater cpu{g0.density, {g0.u, g0.v}};
  float worstH = 0, worstU = 0;
  for (int s = 0; s < 20; ++s) {
    sim->step();
    StepOptions o = sim->options();
    o.dt = float(sim->dt());
    stepEulerian(cpu, sim->ground(), o);
    worstH = std::max(worstH, maxAbsDiff(sim->readHeight(), cpu.h));
    worstU = std::max(worstU, maxAbsDiff(sim->readNewVelocity().u, cpu.u.u));
  }
  EXPECT_LT(worstH, 2e-5f);
  EXPECT_LT(worstU, 2e-4f);
  EXPECT_GT(cpu.u.u.maxCoeff(), 0.2f);
  (void)n;
}

// ---- what the effects and the variants allocate ------------------------------------------------

namespace {
bool hasLiveField(const std::string& name) {
  for (const sf::gl::LiveField& f : sf::gl::liveFields())
    if (f.name == name) return true;
  return false;
}
}  // namespace

TEST(ShallowWater, EachVariantAndEffectAllocatesOnlyWhatItNeeds) {
  {
    Fixture f({}, "waves_small.toml");
    auto sim = f.make();
    EXPECT_TRUE(hasLiveField("wall correction"));
    EXPECT_TRUE(hasLiveField("velocity new"));
    EXPECT_FALSE(hasLiveField("height")) << "the particles variant has no height field";
    EXPECT_FALSE(hasLiveField("speed")) << "made only once display = speed draws";
    EXPECT_EQ(sim->particles().size(), 4096u);
  }
  size_t withCorrection = 0;
  {
    Fixture f({}, "waves_small.toml");
    withCorrection = f.make()->textureBytes();
  }
  {
    Fixture f({"wall_correction=false"}, "waves_small.toml");
    auto sim = f.make();
    EXPECT_FALSE(hasLiveField("wall correction"));
    EXPECT_EQ(maxAbsDiff(sim->correction(), Grid::Ones(64, 64)), 0.0f);
    EXPECT_EQ(withCorrection - sim->textureBytes(), size_t(64 * 64 * 4)) << "one fp32 texture";
  }
  {
    Fixture f({"solver=eulerian"}, "waves_small.toml");
    auto sim = f.make();
    EXPECT_EQ(sim->particles().capacity(), 0u) << "the eulerian variant has no particles";
    for (const char* absent : {"splat", "grid", "wall correction", "velocity new", "height transported"})
      EXPECT_FALSE(hasLiveField(absent)) << absent;
    EXPECT_TRUE(hasLiveField("height"));
    EXPECT_TRUE(hasLiveField("velocity"));
  }
}

// ---- the mesh display ------------------------------------------------------------------------

namespace {
std::vector<std::uint8_t> render(ShallowWater& sim, int size) {
  sf::gl::Canvas canvas(size, size);
  canvas.bind();
  sim.draw();
  return canvas.read();
}
float brightness(const std::vector<std::uint8_t>& rgba, int size, int x, int y) {
  const size_t at = 4 * (size_t(y) * size_t(size) + size_t(x));
  return float(rgba[at]) + float(rgba[at + 1]) + float(rgba[at + 2]);
}
}  // namespace

TEST(ShallowWater, TheMeshRendersTheWaves) {
  Fixture f({"display=mesh"}, "waves_small.toml");
  auto sim = f.make();
  for (int s = 0; s < 5; ++s) sim->step();
  const int size = 128;
  const auto rgba = render(*sim, size);
  std::set<std::uint32_t> colours;
  for (size_t k = 0; k < rgba.size(); k += 4) colours.insert(rgba[k] | rgba[k + 1] << 8 | rgba[k + 2] << 16);
  EXPECT_GT(colours.size(), 50u) << "a shaded mesh, not one colour";
  EXPECT_GT(brightness(rgba, size, size / 2, size / 2), brightness(rgba, size, 2, size - 3) + 30) << "the water in the middle, background at the corner";
}

// Water of uniform depth on a tilted ground is a tilted plane: its colour is the same everywhere
// (the depth), lit by Lambert's law 0.25 + 0.75 max(n.L, 0) with the fixed light L = (-0.5, -0.4,
// 0.75)/|.| (from the south-west). Rising along +x at 0.2 per domain unit and drawn twice as tall,
// the plane's normal is (-0.4, 0, 1)/|.|, facing the light: 0.921; falling along x, (0.4, 0, 1):
// 0.638. The middle pixel's ratio must be theirs, 1.443.
TEST(ShallowWater, TheMeshsLitSideIsBrighterThanItsShadowedSideByLambertsLaw) {
  const std::string shape = "\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 1.0\nheight = 1.0\nvalue = 0.05\n";
  const std::string dir = sf::test::scratchDir(), rising = dir + "/rising.toml", falling = dir + "/falling.toml";
  std::ofstream(rising) << "[ground]\nkind = \"slope\"\nheight = 0\nrise = 0.2\n" << shape;
  std::ofstream(falling) << "[ground]\nkind = \"slope\"\nheight = 0.2\nrise = -0.2\n" << shape;
  const int size = 96;
  float lit = 0, shadowed = 0;
  for (const auto& [file, out] : {std::pair{rising, &lit}, std::pair{falling, &shadowed}}) {
    Fixture f({"solver=eulerian", "display=mesh", "height_scale=2", "resolution=32", "camera_yaw=0", "camera_pitch=60"}, file);
    auto sim = f.make();
    *out = brightness(render(*sim, size), size, size / 2, size / 2);
  }
  ASSERT_GT(shadowed, 20.0f);
  EXPECT_NEAR(lit / shadowed, 0.92085f / 0.63839f, 0.03f) << "lit " << lit << ", shadowed " << shadowed;
}

// The splat's mass, against the lake it came from: a lake 0.1 deep over the whole box, seeded
// 48 across on 64^2 (0.56 particles a cell, the paper's ratio is 0.63), splats 0.1 on average and
// a volume of 0.1 (the wall correction gives back what the walls cut off), whatever the ratio
// of particles to cells; a mass made for one particle a cell would splat 0.056.
TEST(ShallowWater, ALakeSplatsItsOwnDepthAtAnyParticleDensity) {
  const std::string dir = sf::test::scratchDir(), lake = dir + "/lake.toml";
  std::ofstream(lake) << "[water]\nlevel = 0.1\n";
  for (const char* across : {"48", "64", "100"}) {
    Fixture f({std::string("particles_across=") + across}, lake);
    auto sim = f.make();
    const Grid h = sim->readHeight();
    EXPECT_NEAR(volume(h, float(sim->dx())), 0.1, 0.002) << across << " across";
    EXPECT_NEAR(h.block(8, 8, 48, 48).mean(), 0.1, 0.002) << across << " across";
  }
}

// ---- the time step and the force ----------------------------------------------------------------

// dt = auto is safety dx / (max|u| + sqrt(g max h)), written out here: at rest (u = 0) the first
// step is 0.5 dx / sqrt(g h_max), h_max the seeded water's (with the walls' share given back).
TEST(ShallowWater, TheAutoStepIsTheGravityWavesLimit) {
  for (const char* solver : {"particles", "eulerian"}) {
    Fixture f({std::string("solver=") + solver, "resolution=32", "particles_across=32"}, "dam_break_dry_small.toml");
    auto sim = f.make();
    const double hMax = sim->readHeight().maxCoeff();
    ASSERT_GT(hMax, 0.09) << solver;
    sim->step();
    EXPECT_NEAR(sim->dt(), 0.5 * (1.0 / 32) / std::sqrt(9.81 * hMax), 1e-6) << solver;
  }
}

// f = (force_x, force_y) sin(2 pi t / period), t at the start of the step; a left-drag adds
// force_max along the drag while it is held (paint() called before the step); a right-drag
// turns the camera and pushes nothing.
TEST(ShallowWater, TheForceFollowsItsScheduleAndTheDrag) {
  Fixture f({"resolution=32", "particles_across=32", "force_x=2", "force_y=-1", "force_period=0.05", "force_max=3"},
            "waves_small.toml");
  auto sim = f.make();
  EXPECT_FLOAT_EQ(sim->force().x, 0.0f) << "sin(0)";
  for (int s = 0; s < 4; ++s) sim->step();
  const double phase = std::sin(2 * M_PI * sim->time() / 0.05);
  EXPECT_NEAR(sim->force().x, 2 * phase, 1e-5);
  EXPECT_NEAR(sim->force().y, -phase, 1e-5);
  sf::app::Brush drag;
  drag.dx = 0.03f, drag.dy = -0.04f;
  sim->paint(drag);
  EXPECT_NEAR(sim->force().x, 2 * phase + 3 * 0.6, 1e-5);
  EXPECT_NEAR(sim->force().y, -phase - 3 * 0.8, 1e-5);
  sim->step();
  const double later = std::sin(2 * M_PI * sim->time() / 0.05);
  EXPECT_NEAR(sim->force().x, 2 * later, 1e-5) << "released: the drag's force is gone";
  drag.erase = true;
  sim->paint(drag);
  EXPECT_NEAR(sim->force().x, 2 * later, 1e-5) << "a right-drag orbits, it does not push";
}

// ---- the user's force as an effect ---------------------------------------------------------------

namespace {

// What a solver built: its passes as --describe names them ("force (force)": the effect that
// added it in brackets) and its fields by name and bytes (gl::liveFields while it lives).
struct Built {
  std::vector<std::string> passes;
  std::multiset<std::string> fields;
};
Built builtWith(const std::vector<std::string>& sets) {
  auto sim = Fixture(sets, "waves_small.toml").make();
  Built b;
  for (const auto& p : sim->passes().passes()) b.passes.push_back(p.by.empty() ? p.name : p.name + " (" + p.by + ")");
  for (const auto& f : sf::gl::liveFields()) b.fields.insert(f.name + " " + std::to_string(f.bytes));
  return b;
}

}  // namespace

// Switching the force off removes its one pass, right after the forces, and no field (it makes a
// program, no texture); every other pass stays, in order, in both variants. Off, nothing pushes:
// f is zero whatever the parameters, and a left-drag adds nothing.
TEST(ShallowWater, TheForceOffRemovesExactlyItsPass) {
  for (const std::string solver : {"particles", "eulerian"}) {
    const Built with = builtWith({"solver=" + solver, "force=true"}), without = builtWith({"solver=" + solver, "force=false"});
    std::vector<std::string> kept = with.passes;
    const auto at = std::find(kept.begin(), kept.end(), "force (force)");
    ASSERT_NE(at, kept.end()) << solver;
    ASSERT_NE(at, kept.begin());
    EXPECT_EQ(*(at - 1), "forces") << solver << ": the force runs after the height's forces";
    kept.erase(at);
    EXPECT_EQ(std::count(kept.begin(), kept.end(), "force (force)"), 0) << solver << ": one force pass";
    EXPECT_EQ(kept, without.passes) << solver;
    EXPECT_EQ(with.fields, without.fields) << solver << ": the force allocates no field";
  }
  // The scene's other effects (its wall correction) run either way; the force alone goes.
  std::vector<std::string> effectsWith =
      Fixture({"resolution=32", "particles_across=32", "force=true"}, "waves_small.toml").make()->effectNames();
  const auto force = std::find(effectsWith.begin(), effectsWith.end(), "force");
  ASSERT_NE(force, effectsWith.end()) << "force = true runs the force";
  effectsWith.erase(force);
  Fixture f({"resolution=32", "particles_across=32", "force=false", "force_x=2", "force_y=-1", "force_max=3"}, "waves_small.toml");
  auto sim = f.make();
  EXPECT_EQ(sim->effectNames(), effectsWith);
  sf::app::Brush drag;
  drag.dx = 0.03f, drag.dy = -0.04f;
  sim->paint(drag);
  EXPECT_EQ(sim->force().x, 0.0f);
  EXPECT_EQ(sim->force().y, 0.0f);
  sim->step();
  EXPECT_EQ(sim->options().force.x, 0.0f) << "the twin is told no force either";
}

// ---- live refusals of a manual dt ------------------------------------------------------------------

namespace {
double statOf(ShallowWater& sim, const std::string& name) {
  for (const auto& [key, value] : sim.diagnose().extra)
    if (key == name) return value;
  ADD_FAILURE() << "no stats column " << name;
  return std::nan("");
}
}  // namespace

// A manual dt the lake at rest runs within its gravity-wave limit dx / (max|u| + sqrt(g h)) (dt
// at 0.6 of it) is refused live a change that puts it beyond: gravity raised (100: the limit
// falls to 0.31 of it), dt itself raised past the limit; the window puts each value back, as
// done here. A change that keeps dt within is let through, under dt = auto nothing is refused,
// and a run started beyond the limit is neither refused at start-up nor live. Both variants.
TEST(ShallowWater, ALiveChangeThatTakesAManualDtBeyondTheWaveLimitIsRefused) {
  for (const std::string solver : {"particles", "eulerian"}) {
    Fixture f({"solver=" + solver, "timestep=manual", "dt=1e-4"}, "lake_at_rest_small.toml");
    auto sim = f.make();
    sim->step();
    const double limit = statOf(*sim, "dt_cfl");
    ASSERT_TRUE(std::isfinite(limit) && limit > 0) << solver;
    f.params.setNumber("dt", 0.6 * limit);
    EXPECT_EQ(sim->refuseLive(f.params), "") << solver;
    f.params.assign("gravity=100");
    const std::string why = sim->refuseLive(f.params);
    EXPECT_NE(why.find("gravity-wave limit"), std::string::npos) << solver << ": " << why;
    f.params.assign("gravity=9.81");
    EXPECT_EQ(sim->refuseLive(f.params), "") << solver << ": back";
    f.params.setNumber("dt", 2 * limit);
    EXPECT_NE(sim->refuseLive(f.params).find("timestep = manual"), std::string::npos) << solver;
    f.params.assign("timestep=auto");
    EXPECT_EQ(sim->refuseLive(f.params), "") << solver << ": dt = auto follows the water";

    Fixture g({"solver=" + solver, "timestep=manual", "dt=0.2"}, "lake_at_rest_small.toml");
    std::unique_ptr<ShallowWater> shown;
    ASSERT_NO_THROW(shown = g.make()) << "a manual dt beyond the limit is the learner's to start with";
    g.params.assign("gravity=100");
    EXPECT_EQ(shown->refuseLive(g.params), "") << solver << ": a run started beyond its limit";
  }
}
