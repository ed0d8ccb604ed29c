// Chapter 05's GPU solver against its CPU twins (pic_flip_cpu.h): each pass of one step fed the
// GPU's own input (so that one pass's rounding does not hide in the next), whole steps of a small
// dam break against pic_flip::step, the particles at the walls, the emitter at a full buffer,
// and the pass list, fields and stats columns the parameters and effects call for.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

#include "app/errors.h"
#include "gl/field.h"
#include "pic_flip.h"
#include "pic_flip_cpu.h"
#include "shapes.h"
#include "support/error_message.h"
#include "support/gl_environment.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using namespace pic_flip;

namespace {

struct Fixture : sf::test::SceneFixture<PicFlip, chapter> {
  explicit Fixture(std::vector<std::string> sets = {}, const std::string& sceneFile = "")
      : SceneFixture("chapters/05_pic_flip_liquid/scenes/", sets, sceneFile) {}
};

// A liquid with every case a pass meets, on an n x n grid: a block of particles in the lower
// left resting on two walls, a looser cloud above it (a surface, and cells with a weight just
// over the guard), particles on and within a gap of every wall and corner, all with velocities
// in [-2, 2] domain/s, and the ones at the walls heading out through them.
void testParticles(int n, Points* x, Points* u) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f), speed(-2.0f, 2.0f);
  std::vector<std::array<float, 4>> p;
  for (int k = 0; k < 900; ++k) p.push_back({0.02f + 0.4f * unit(rng), 0.02f + 0.35f * unit(rng), speed(rng), speed(rng)});
  for (int k = 0; k < 150; ++k) p.push_back({0.3f + 0.5f * unit(rng), 0.5f + 0.4f * unit(rng), speed(rng), speed(rng)});
  const float g = kWallGap / float(n);
  const float walls[][4] = {{0, 0, -1, -1},        {1, 1, 1, 1},       {0, 1, -1, 1},        {1, 0, 1, -1},
                            {0.5f * g, 0.4f, -2, 0}, {1 - 0.5f * g, 0.6f, 2, 0}, {0.3f, 0.5f * g, 0, -2}, {0.7f, 1, 0, 2},
                            {g, g, -0.5f, -0.5f},  {0.999f, 0.5f, 3, 0}};
  for (const auto& w : walls) p.push_back({w[0], w[1], w[2], w[3]});
  x->resize(Eigen::Index(p.size()), 2);
  u->resize(Eigen::Index(p.size()), 2);
  for (size_t k = 0; k < p.size(); ++k) (*x)(k, 0) = p[k][0], (*x)(k, 1) = p[k][1], (*u)(k, 0) = p[k][2], (*u)(k, 1) = p[k][3];
}

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

}  // namespace

// ---- one step, pass by pass -----------------------------------------------------------------

struct Case {
  std::string pressure = "paper";
  bool wallDensity = true;
  std::string r = "0.05";
  std::string integrator = "rk2";
  bool projection = false;
};
std::ostream& operator<<(std::ostream& o, const Case& c) {
  return o << "pressure=" << c.pressure << " wall_density=" << c.wallDensity << " r=" << c.r << " integrator=" << c.integrator
           << " projection=" << c.projection;
}

class PassTest : public ::testing::TestWithParam<Case> {};

TEST_P(PassTest, EachPassMatchesItsTwin) {
  const Case c = GetParam();
  Fixture f({"resolution=32", "timestep=manual", "dt=4e-4", "pressure=" + c.pressure, "gamma=3", "rest_density=manual",
             "rho0=0.9", std::string("wall_density=") + (c.wallDensity ? "true" : "false"), "r=" + c.r, "integrator=" + c.integrator,
             std::string("projection=") + (c.projection ? "true" : "false"), "jacobi=12"});
  auto sim = f.make();
  const int n = sim->width();
  const float dx = 1.0f / float(n), dt = 4e-4f;
  Points x, u;
  testParticles(n, &x, &u);
  sim->setParticles(x, u);
  sim->step();
  ASSERT_FLOAT_EQ(float(sim->dt()), dt);

  // The wall density: what the twin makes, or nothing.
  const Grid walls = sim->wallDensity();
  if (c.wallDensity) {
    // As uploaded: the twin's own floats, exactly.
    EXPECT_EQ(maxAbsDiff(walls, wallDensity(n, Kernel::Exponential, 3.0f, sim->restDensity())), 0.0f);
    EXPECT_GT(walls.maxCoeff(), 0.1f);
  } else {
    EXPECT_EQ(walls.abs().maxCoeff(), 0.0f);
  }

  // Forces and walls (and the projection), on the GPU's own splat. Per cell the GPU does the
  // twin's float operations on the same inputs; the GLSL compiler may fuse a multiply-add or
  // reorder one, a few ulps of the largest term: |dt a| reaches ~1 domain/s here (k = 200 over a
  // density step of ~1 in 2 dx), so 2e-5 abs is ~100 ulps of it. A wrong sign of gravity is off
  // by 2 g dt = 8e-3, a force without rho_walls by ~0.3 at the walls.
  const GridState grid = sim->readGrid();
  Velocity expected = applyForces(grid, walls, sim->forces(), dt, dx);
  // Twelve Jacobi iterations add twelve roundings of terms of the same size: 1e-4.
  const float tolerance = c.projection ? 1e-4f : 2e-5f;
  if (c.projection) expected = density_pressure::projectJacobi(expected, dx, 12);
  const Velocity after = sim->readNewVelocity();
  EXPECT_LT(maxAbsDiff(after.u, expected.u), tolerance);
  EXPECT_LT(maxAbsDiff(after.v, expected.v), tolerance);
  // The walls pass's independent answer: nothing flows into a wall from its edge cells (the
  // projection, after the walls as in chapter 02, puts some back: not checked there).
  if (!c.projection) {
    EXPECT_EQ(after.u.col(0).abs().maxCoeff() + after.u.col(n - 1).abs().maxCoeff(), 0.0f);
    EXPECT_EQ(after.v.row(0).abs().maxCoeff() + after.v.row(n - 1).abs().maxCoeff(), 0.0f);
  }
  // And the forces' own: in a cell no particle reaches, more than a radius (3 cells) from the
  // liquid and from every wall, the grid had no velocity and no density gradient, so gravity
  // alone acts: (0, -g dt). Cell (5, 20) of testParticles' layout is such a cell.
  const float g = sim->forces().gravity;
  ASSERT_EQ(grid.weight(20, 5), 0.0f);
  if (!c.projection) {
    EXPECT_EQ(after.u(20, 5), 0.0f);
    EXPECT_NEAR(after.v(20, 5), -g * dt, 1e-7f);
  }

  // Blend and move, on the GPU's grids: the same bilinear reads and float operations (2e-5 for
  // velocities of a few domain/s, as above; positions, within [0, 1], move by dt |u| < 2e-3 and
  // are off by the rounding of that and of the sample, 1e-6 is ~15 ulps of 1).
  Points xe = x, ue = u;
  blend(xe, ue, {grid.u, grid.v}, after, std::stof(c.r), n);
  move(xe, after, dt, n, c.integrator == "rk2" ? Integrator::RK2 : Integrator::Euler);
  const Points xg = sim->particles().positions(), ug = sim->particles().velocities();
  EXPECT_LT(maxAbsDiff(ug, ue), 2e-5f);
  EXPECT_LT(maxAbsDiff(xg, xe), 1e-6f);
  // The independent answer of the move: every particle inside [gap, 1 - gap] cells' worth of
  // the walls, also those that were heading out through them at 2-3 domain/s.
  const float gap = kWallGap / float(n);
  EXPECT_GE(xg.minCoeff(), gap * (1 - 1e-4f));
  EXPECT_LE(xg.maxCoeff(), 1 - gap * (1 - 1e-4f));
  // And of the blend's ends: r = 1 takes the grid's new velocity at the particle (PIC), r = 0
  // keeps the particle's own plus the grid's change (FLIP): written out here, not by the twin.
  if (c.r == "1" || c.r == "0") {
    float worst = 0;
    for (Eigen::Index p = 0; p < x.rows(); ++p) {
      const advection::Vec2 q = {x(p, 0) * n, x(p, 1) * n};
      const float nu = advection::sampleBilinear(after.u, q), nv = advection::sampleBilinear(after.v, q);
      const float ou = advection::sampleBilinear(grid.u, q), ov = advection::sampleBilinear(grid.v, q);
      const float wu = c.r == "1" ? nu : u(p, 0) + (nu - ou), wv = c.r == "1" ? nv : u(p, 1) + (nv - ov);
      worst = std::max({worst, std::abs(ug(p, 0) - wu), std::abs(ug(p, 1) - wv)});
    }
    EXPECT_LT(worst, 2e-5f) << "r = " << c.r;
  }
}

INSTANTIATE_TEST_SUITE_P(Passes, PassTest,
                         ::testing::Values(Case{"paper", true, "0.05", "rk2", false}, Case{"paper", false, "0.05", "rk2", false},
                                           Case{"eos", true, "0.05", "rk2", false}, Case{"eos", false, "0.05", "euler", false},
                                           Case{"paper", true, "0", "euler", false}, Case{"paper", true, "1", "rk2", false},
                                           Case{"paper", true, "0.05", "rk2", true}));

// ---- whole steps against pic_flip::step -------------------------------------------------------

TEST(PicFlip, StepsOfTheSmallDamBreakMatchTheTwin) {
  // The GPU's auto dt each step (read after it) given to the twin, which splats by its direct
  // sum. 20 steps of the dam break at 32^2 (1024 particles; the twin's direct sum costs cells x particles): the rasterizer's splat sums a cell's
  // ~80 terms in another order (~1e-6 of the density, chapter 04's test), which the forces turn
  // into ~k dt 1e-6 / dx ~ 1e-6 domain/s a step; FLIP carries each step's difference on, so after
  // 20 steps the velocities may be ~20 times a step's and the positions that times dt. Bounds: 2e-4
  // domain/s and 2e-6 domain units, ~10x what a correct run shows and far below a wrong pass
  // (a swapped blend, a dropped gravity: ~1e-2 after one step).
  Fixture f({"resolution=32"}, "dam_break_small.toml");
  auto sim = f.make(7);
  const int n = sim->width();
  ASSERT_EQ(n, 32);
  Points x = sim->particles().positions(), u = sim->particles().velocities();
  ASSERT_EQ(x.rows(), 1024);
  const Grid walls = sim->wallDensity();
  StepOptions o;
  o.kernel = Kernel::Exponential;
  o.radius = 3;
  o.mass = sim->mass();
  o.forces = sim->forces();
  o.r = 0.05f;
  float worstU = 0, worstX = 0;
  for (int s = 0; s < 20; ++s) {
    sim->step();
    o.dt = float(sim->dt());
    const StepResult cpu = step(x, u, walls, o, n);
    if (s == 0) {
      const GridState g = sim->readGrid();
      EXPECT_LT(maxAbsDiff(g.density, cpu.before.density), 1e-5f) << "the first splat";
      const Velocity after = sim->readNewVelocity();
      EXPECT_LT(maxAbsDiff(after.v, cpu.after.v), 1e-4f) << "the first forces";
    }
    worstU = std::max(worstU, maxAbsDiff(sim->particles().velocities(), u));
    worstX = std::max(worstX, maxAbsDiff(sim->particles().positions(), x));
  }
  EXPECT_LT(worstU, 2e-4f);
  EXPECT_LT(worstX, 2e-6f);
  EXPECT_GT(u.abs().maxCoeff(), 0.05f) << "the column started to fall and spread";
}

TEST(PicFlip, SetParticlesIsTheStateAStepStartsFrom) {
  // One step from particles given by a test equals pic_flip::step from them (the same start
  // as above but from a CPU-made state): the splat reads what setParticles wrote.
  Fixture f({"resolution=32", "timestep=manual", "dt=5e-4"});
  auto sim = f.make();
  Points x, u;
  testParticles(32, &x, &u);
  sim->setParticles(x, u);
  sim->step();
  StepOptions o;
  o.mass = sim->mass();
  o.forces = sim->forces();
  o.dt = 5e-4f;
  step(x, u, sim->wallDensity(), o, 32);
  // As the pass-by-pass test, plus the splat's order (1e-6 of the density) through one step.
  EXPECT_LT(maxAbsDiff(sim->particles().velocities(), u), 1e-4f);
  EXPECT_LT(maxAbsDiff(sim->particles().positions(), x), 1e-6f);
}

TEST(PicFlip, ShapesGiveTheirParticlesTheirVelocity) {
  // A pool at rest and a disk thrown down and to the right, reaching into the pool's top: u, v of
  // a [[shape]] are its particles' velocity (chapter 01's reader knows neither key; the solver
  // reads them alongside), the last shape's where two overlap.
  const std::string file = sf::test::scratchFile("moving.toml",
                                                 "[params]\nresolution = 32\nparticles_per_cell = 2\n\n"
                                                 "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.1\nwidth = 1.0\nheight = 0.2\n\n"
                                                 "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.25\nradius = 0.1\nu = 0.5\nv = -3\n");
  Fixture f({}, file);
  auto sim = f.make();
  const Points x = sim->particles().positions(), u = sim->particles().velocities();
  long inDisk = 0, inPool = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const bool disk = std::hypot(x(p, 0) - 0.5f, x(p, 1) - 0.25f) <= 0.1f;
    EXPECT_EQ(u(p, 0), disk ? 0.5f : 0.0f) << p;
    EXPECT_EQ(u(p, 1), disk ? -3.0f : 0.0f) << p;
    (disk ? inDisk : inPool) += 1;
  }
  EXPECT_GT(inDisk, 40);   // pi 0.1^2 x 32^2 x 2 ~ 64
  EXPECT_GT(inPool, 300);  // 0.2 x 32^2 x 2 ~ 410, less the disk's part
  long overlap = 0;        // the disk's particles inside the pool too: the disk's velocity
  for (Eigen::Index p = 0; p < x.rows(); ++p) overlap += x(p, 1) <= 0.2f && std::hypot(x(p, 0) - 0.5f, x(p, 1) - 0.25f) <= 0.1f;
  EXPECT_GT(overlap, 5);
  // A misspelt key on a moving shape is still refused at its line.
  const std::string typo = sf::test::scratchFile("typo.toml", "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.5\nradius = 0.1\nu = 1\nvv = 2\n");
  Fixture g({"resolution=32"}, typo);
  EXPECT_THROW(g.make(), sf::app::UsageError);
}

TEST(PicFlip, ChapterOnesShapeReaderLetsThroughOnlyTheKeysItIsTold) {
  // Chapter 01's reader refuses u on a shape, with its own message; told that u and v are the
  // caller's, it reads the shape and still refuses a typo, its message listing them as valid.
  const std::string file = sf::test::scratchFile("keys.toml", "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.5\nradius = 0.1\nu = 1\n");
  const sf::app::Scene scene = sf::app::Scene::load(file);
  const std::string refused = sf::test::messageOf<sf::app::UsageError>([&] { advection::readShapes(scene); }, "chapter 01's reader took u");
  EXPECT_NE(refused.find(":6:5: unknown key 'u' (did you mean"), std::string::npos) << refused;
  EXPECT_NE(refused.find("here the keys are: kind, x, y, radius, value"), std::string::npos) << refused;
  const std::vector<advection::Shape> shapes = advection::readShapes(scene, {"u", "v"});
  ASSERT_EQ(shapes.size(), 1u);
  EXPECT_EQ(shapes[0].kind, advection::Shape::Disk);
  EXPECT_EQ(shapes[0].radius, 0.1);
  const std::string typo = sf::test::scratchFile("keys_typo.toml", "[[shape]]\nkind = \"disk\"\nvv = 2\n");
  const std::string typoRefused =
      sf::test::messageOf<sf::app::UsageError>([&] { advection::readShapes(sf::app::Scene::load(typo), {"u", "v"}); }, "a typo passed");
  EXPECT_NE(typoRefused.find("unknown key 'vv' (did you mean 'v'?); here the keys are: kind, x, y, radius, value, u, v"), std::string::npos)
      << typoRefused;
}

// ---- the emitter ------------------------------------------------------------------------------

TEST(PicFlip, EmitterFillsTheBufferAndStops) {
  // pour_small: max_particles 2000 at 30,000 a second. The buffer fills, never overflows, the
  // solver says when, and the emitted particles are where the emitter is or were moved from there.
  Fixture f({}, "pour_small.toml");
  auto sim = f.make();
  ASSERT_EQ(sim->particles().size(), 0u) << "an empty box: no [[shape]]";
  ASSERT_EQ(sim->particles().capacity(), 2000u);
  size_t last = 0;
  bool grew = false;
  for (int s = 0; s < 400 && !sim->emitterFull(); ++s) {
    sim->step();
    const size_t now = sim->particles().size();
    EXPECT_LE(now, 2000u);
    EXPECT_GE(now, last);
    grew = grew || now > last;
    last = now;
  }
  EXPECT_TRUE(grew);
  ASSERT_TRUE(sim->emitterFull()) << "30,000 a second fills 2000 in ~0.07 s";
  EXPECT_EQ(sim->particles().size(), 2000u) << "emit fills the last room before it says full";
  EXPECT_NE(sim->status().find("the emitter stopped at step"), std::string::npos) << sim->status();
  for (int s = 0; s < 10; ++s) sim->step();
  EXPECT_EQ(sim->particles().size(), 2000u);
  const Points x = sim->particles().positions();
  EXPECT_EQ(splatting::particlesInDomain(x), 2000);
}

// ---- what is built ---------------------------------------------------------------------------

namespace {
std::set<std::string> liveFieldNames() {
  std::set<std::string> names;
  for (const auto& f : sf::gl::liveFields()) names.insert(f.name);
  return names;
}
}  // namespace

TEST(PicFlip, PassListFollowsTheParametersAndEffects) {
  {
    Fixture f({"resolution=32"}, "dam_break_small.toml");
    auto sim = f.make();
    EXPECT_EQ(sim->passes().names(),
              (std::vector<std::string>{"dt limits", "splat gather", "normalise", "forces", "walls", "blend", "move"}));
    const auto fields = liveFieldNames();
    EXPECT_TRUE(fields.count("wall density"));
    EXPECT_FALSE(fields.count("divergence"));
    EXPECT_FALSE(fields.count("phi"));
  }
  {
    Fixture f({"resolution=32", "projection=true", "wall_density=false"}, "dam_break_small.toml");
    auto sim = f.make();
    EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"dt limits", "splat gather", "normalise", "forces", "walls",
                                                               "divergence", "jacobi", "project", "blend", "move"}));
    const auto fields = liveFieldNames();
    EXPECT_FALSE(fields.count("wall density"));
    EXPECT_TRUE(fields.count("divergence"));
    EXPECT_TRUE(fields.count("phi"));
    EXPECT_EQ(sim->wallDensity().abs().maxCoeff(), 0.0f);
  }
  {
    Fixture f({}, "pour_small.toml");
    auto sim = f.make();
    EXPECT_EQ(sim->passes().names().back(), "emit");
  }
  {
    Fixture f({"emitter=false"}, "pour_small.toml");
    auto sim = f.make();
    EXPECT_EQ(sim->passes().names().back(), "move") << "emitter off: no emit pass";
  }
}

TEST(PicFlip, FieldsAndStatsColumns) {
  Fixture f({"resolution=32"}, "dam_break_small.toml");
  auto sim = f.make();
  sim->step();
  std::vector<std::string> names;
  for (const auto& a : sim->fields()) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"density", "u", "v", "weight", "u_new", "v_new", "particles_x", "particles_u"}));
  const sf::cpu::Diagnostics d = sim->diagnose();
  std::vector<std::string> columns;
  for (const auto& [name, value] : d.extra) columns.push_back(name);
  EXPECT_EQ(columns, (std::vector<std::string>{"particles", "particles_in_domain", "particles_per_cell_max", "rho0", "sound_speed",
                                               "dt_acoustic", "dt_advective", "particle_kinetic_energy", "potential_energy",
                                               "front_x", "density_error", "mach"}));
  const Points x = sim->particles().positions();
  EXPECT_EQ(d.extra[0].second, double(x.rows()));
  EXPECT_EQ(d.extra[1].second, double(x.rows()));
  // The column's own answer: mass = sum rho dx^2 is what the particles splat, N m l^2 K dx^2
  // (each particle's kernel sums to l^2 K in cells^2, chapter 04), less what the walls cut off
  // (the column rests on two walls): within 15 % of it, and below it.
  const double dx = sim->dx();
  const double total = double(x.rows()) * sim->mass() * 9.0 * splatting::kernelIntegral(Kernel::Exponential) * dx * dx;
  EXPECT_LT(d.mass, total);
  EXPECT_GT(d.mass, 0.85 * total);
  EXPECT_NEAR(d.extra[4].second, std::sqrt(200.0 / sim->restDensity()), 1e-3) << "the default eos, gamma 1: c = sqrt(k gamma / rho0)";
  EXPECT_NEAR(d.extra[9].second, surgeFront(x, kFrontBand), 1e-12);
}

TEST(PicFlip, BadInputIsRefused) {
  {
    Fixture f({"timestep=manual", "dt=0"});
    EXPECT_THROW(f.make(), sf::app::UsageError);
  }
  {
    Fixture f({"max_particles=1000"}, "dam_break_small.toml");
    EXPECT_THROW(f.make(), sf::app::UsageError) << "4096 particles in a buffer of 1000";
  }
  Fixture f;
  EXPECT_THROW(f.params.assign("r=1.5"), sf::app::UsageError);
  EXPECT_THROW(f.params.assign("radius=0"), sf::app::UsageError);
}
