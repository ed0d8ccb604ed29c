// Chapter 07's obstacle effect in both fluids, as the program builds it (obstacles::chapter):
// what is built and what is not (a scene without obstacles, or with the effect off, has none of
// their passes or fields; with them the passes come in the order obstacles.h lists), whole steps
// against the CPU (chapter 03's onePassStep then smokeBoundary; chapter 05's forces with
// rho_obstacle, liquidBoundary, blend, move, pushOut), and the independent answers: the dumps'
// phi is the circle's exact distance, the seeds inside an obstacle are the ones removed, a fast
// obstacle bounds dt by dx over its own speed, and the mouse drags an obstacle rather than
// painting or pushing under it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/errors.h"
#include "gl/paths.h"
#include "obstacles.h"
#include "obstacles_cpu.h"
#include "one_pass_cpu.h"
#include "one_pass_smoke.h"
#include "pic_flip.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using namespace obstacles;

namespace {

const double kPi = 3.14159265358979323846;

// The chapter for one fluid, built as run() builds it: declared, the scene's effects and
// [params], then the `sets` (as --set comes after the scene).
struct ChapterRun {
  sf::app::Chapter chapter;
  sf::app::Registry params;
  sf::app::Scene scene;
  sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();

  ChapterRun(Fluid fluid, const std::string& sceneFile, const std::vector<std::string>& sets = {}) : chapter(obstacles::chapter(fluid)) {
    sf::test::context();
    chapter.declareAll(params);
    scene = sf::app::Scene::load(sceneFile);
    sf::app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
  }
  std::unique_ptr<sf::app::Simulation> make() {
    return chapter.create(sf::app::Setup{params, shaders, scene, 1, sf::test::context().info()});
  }
};

// A scene file written for this test (several may live side by side, unlike scratchFile's).
std::string sceneFile(const std::string& name, const std::string& text) {
  static const std::string folder = sf::test::scratchDir();
  const std::string path = folder + "/" + name;
  sf::test::writeText(path, text);
  return path;
}

std::string scene(const std::string& name) { return (sf::sourceRoot() / "chapters/07_obstacles/scenes" / name).string(); }

// A still circle of radius 0.15 at the centre, in a scene of `fluid` (liquid: a pool 0.4 deep).
std::string circleScene(const std::string& fluid, const std::string& more = "") {
  std::string text = "fluid = \"" + fluid + "\"\n";
  if (fluid == "liquid") text += "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.2\nwidth = 1.0\nheight = 0.4\n";
  text += "[[obstacle]]\nkind = \"circle\"\nx = 0.5\ny = 0.3\nradius = 0.15\n" + more;
  return sceneFile(fluid + "_circle.toml", text);
}

bool isObstaclePass(const std::string& name) {
  return name == "mask distance" || name == "obstacle field" || name == "obstacle gradient" || name == "obstacle boundary" ||
         name == "push out";
}

std::vector<std::string> obstacleFieldsLive() {
  std::vector<std::string> names;
  for (const auto& f : sf::gl::liveFields())
    if (f.name == "obstacle" || f.name == "obstacle velocity" || f.name == "mask distance") names.push_back(f.name);
  return names;
}

std::vector<std::string> obstaclePasses(sf::app::Simulation& sim) {
  std::vector<std::string> names;
  for (const auto& n : sim.passes().names())
    if (isObstaclePass(n)) names.push_back(n);
  return names;
}

const sf::cpu::NamedArray* named(const std::vector<sf::cpu::NamedArray>& fields, const std::string& name) {
  for (const auto& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

// A dumped [y, x] array as the grid it was made from (NamedArray::fromGrid's layout).
Grid gridOf(const sf::cpu::NamedArray& a) {
  Grid g(Eigen::Index(a.shape.at(0)), Eigen::Index(a.shape.at(1)));
  std::copy(a.data.begin(), a.data.end(), g.data());
  return g;
}

bool hasColumn(const sf::cpu::Diagnostics& d, const std::string& name) {
  return std::any_of(d.extra.begin(), d.extra.end(), [&](const auto& c) { return c.first == name; });
}
double column(const sf::cpu::Diagnostics& d, const std::string& name) {
  for (const auto& c : d.extra)
    if (c.first == name) return c.second;
  ADD_FAILURE() << "no stats column " << name;
  return 0;
}

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// Chapter 03's effects off but "obstacles": a step is the one pass and the obstacle passes.
std::vector<std::string> bareGas(const std::vector<std::string>& more) {
  std::vector<std::string> sets;
  for (const auto& e : one_pass_smoke::effectSpecs()) sets.push_back(e.name + "=false");
  sets.insert(sets.end(), more.begin(), more.end());  // after: they may switch one back on
  return sets;
}

}  // namespace

// ---- what is built ------------------------------------------------------------------------------

TEST(ObstacleEffect, WithoutObstaclesNothingOfThemIsBuilt) {
  const std::string smoke = sceneFile("plain_smoke.toml", "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.05\n");
  const std::string liquid = sceneFile("plain_liquid.toml",
                                                   "fluid = \"liquid\"\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.2\nwidth = 1.0\nheight = 0.4\n");
  struct Case {
    Fluid fluid;
    std::string file;
    std::vector<std::string> sets;
    const char* what;
  };
  const std::vector<Case> cases = {{Fluid::Smoke, smoke, {"resolution=32", "smoke_resolution=32"}, "smoke, no [[obstacle]]"},
                                   {Fluid::Liquid, liquid, {"resolution=32"}, "liquid, no [[obstacle]]"},
                                   {Fluid::Smoke, circleScene("smoke"), {"resolution=32", "smoke_resolution=32", "obstacles=false"},
                                    "smoke, obstacles = false"},
                                   {Fluid::Liquid, circleScene("liquid"), {"resolution=32", "obstacles=false"}, "liquid, obstacles = false"}};
  for (const Case& c : cases) {
    ChapterRun run(c.fluid, c.file, c.sets);
    auto sim = run.make();
    sim->step();
    EXPECT_TRUE(obstaclePasses(*sim).empty()) << c.what;
    EXPECT_TRUE(obstacleFieldsLive().empty()) << c.what << ": an obstacle field is allocated";
    const auto fields = sim->fields();
    EXPECT_EQ(named(fields, "obstacle_sdf"), nullptr) << c.what;
    EXPECT_FALSE(hasColumn(sim->diagnose(), "obstacle_speed")) << c.what;
  }
}

TEST(ObstacleEffect, PassesComeInTheListedOrder) {
  {  // smoke: field (and gradient) at Sources, the boundary right after the one pass
    ChapterRun fd(Fluid::Smoke, scene("carved_small.toml"));
    auto sim = fd.make();
    const auto names = sim->passes().names();
    EXPECT_EQ(obstaclePasses(*sim), (std::vector<std::string>{"obstacle field", "obstacle gradient", "obstacle boundary"}));
    const auto onePass = std::find(names.begin(), names.end(), "one pass");
    ASSERT_NE(onePass, names.end());
    ASSERT_NE(onePass + 1, names.end());
    EXPECT_EQ(*(onePass + 1), "obstacle boundary");
    EXPECT_LT(std::find(names.begin(), names.end(), "obstacle gradient"), onePass);
    EXPECT_LT(std::find(names.begin(), names.end(), "obstacle boundary"), std::find(names.begin(), names.end(), "smoke: advect"));
    EXPECT_EQ(obstacleFieldsLive(), std::vector<std::string>({"obstacle", "obstacle"})) << "fd: the field and phi";
  }
  {
    ChapterRun analytic(Fluid::Smoke, scene("carved_small.toml"), {"obstacle_gradient=analytic"});
    auto sim = analytic.make();
    EXPECT_EQ(obstaclePasses(*sim), (std::vector<std::string>{"obstacle field", "obstacle boundary"}));
    EXPECT_EQ(obstacleFieldsLive(), std::vector<std::string>({"obstacle"}));
  }
  {  // liquid: after dt limits, after the walls, after the move
    ChapterRun liquid(Fluid::Liquid, scene("paddle_small.toml"));
    auto sim = liquid.make();
    EXPECT_EQ(sim->passes().names(),
              (std::vector<std::string>{"dt limits", "obstacle field", "obstacle gradient", "splat gather", "normalise", "forces",
                                        "walls", "obstacle boundary", "blend", "move", "push out"}));
    EXPECT_EQ(obstacleFieldsLive(), std::vector<std::string>({"obstacle", "obstacle", "obstacle velocity"}))
        << "a moving paddle: its velocity field too";
  }
  {
    ChapterRun liquid(Fluid::Liquid, scene("liquid_over_terrain_small.toml"), {"obstacle_gradient=analytic"});
    auto sim = liquid.make();
    EXPECT_EQ(obstaclePasses(*sim), (std::vector<std::string>{"obstacle field", "obstacle boundary", "push out"}));
  }
}

// A liquid pool 0.5 deep round mask.png's letters (the mask scene's picture).
std::string liquidMaskScene() {
  const std::string png = (sf::sourceRoot() / "chapters/07_obstacles/scenes/mask.png").string();
  return sceneFile("liquid_mask.toml", "fluid = \"liquid\"\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.25\nwidth = 1.0\nheight = 0.5\n"
                                       "[[obstacle]]\nkind = \"mask\"\nimage = \"" + png + "\"\n");
}

const sf::gl::Pass* passNamed(sf::app::Simulation& sim, const std::string& name) {
  for (const auto& p : sim.passes().passes())
    if (p.name == name) return &p;
  return nullptr;
}

TEST(ObstacleEffect, TheMasksJumpFloodIsAPassThatWorksOnTheFirstStepOnly) {
  struct Case {
    Fluid fluid;
    std::string file;
    std::vector<std::string> sets;
    const char* before;  // the pass it must come before
  };
  const std::vector<Case> cases = {{Fluid::Smoke, scene("mask.toml"), {"resolution=64", "smoke_resolution=64"}, "obstacle field"},
                                   {Fluid::Liquid, liquidMaskScene(), {"resolution=64"}, "dt limits"}};
  for (const Case& c : cases) {
    ChapterRun run(c.fluid, c.file, c.sets);
    auto sim = run.make();
    const auto names = sim->passes().names();
    const auto flood = std::find(names.begin(), names.end(), "mask distance");
    ASSERT_NE(flood, names.end()) << c.file << ": no pass \"mask distance\" in the list (so not in --describe or the timings)";
    EXPECT_LT(flood, std::find(names.begin(), names.end(), c.before)) << c.file;
    // Its work: the flood's draws (and the liquid's field at t) the first time, none after.
    const sf::gl::Pass& pass = *passNamed(*sim, "mask distance");
    long before = sf::gl::drawCount();
    sim->step();
    long stepDraws = sf::gl::drawCount() - before;
    before = sf::gl::drawCount();
    pass.run();
    EXPECT_EQ(sf::gl::drawCount() - before, 0) << c.file << ": the flood ran again after the first step";
    before = sf::gl::drawCount();
    sim->step();
    EXPECT_GE(stepDraws - (sf::gl::drawCount() - before), 8) << c.file << ": the first step must hold the flood's 8 or more draws (64^2), the second none";
    // The obstacle the flood found: the dumps see the letters (phi < 0 somewhere).
    EXPECT_LT(gridOf(*named(sim->fields(), "obstacle_sdf")).minCoeff(), 0.0f) << c.file;
  }
  // A dump before the first step still has the mask's distance: made for it.
  ChapterRun run(Fluid::Smoke, scene("mask.toml"), {"resolution=64", "smoke_resolution=64"});
  auto sim = run.make();
  EXPECT_LT(gridOf(*named(sim->fields(), "obstacle_sdf")).minCoeff(), 0.0f) << "a dump at step 0";
}

TEST(ObstacleEffect, WithAMaskTheLiquidsFirstDtSeesRhoObstacle) {
  // The pool touches the letters: rho_obstacle in their band makes the liquid there denser than
  // anywhere without them, so the first step's dt (pressure = paper: c = sqrt(k rho)) is shorter
  // than with the effect off, as the later steps' are.
  const std::vector<std::string> sets = {"resolution=64", "pressure=paper"};
  ChapterRun with(Fluid::Liquid, liquidMaskScene(), sets);
  std::vector<std::string> off = sets;
  off.push_back("obstacles=false");
  ChapterRun without(Fluid::Liquid, liquidMaskScene(), off);
  auto a = with.make();
  auto b = without.make();
  a->step();
  b->step();
  EXPECT_LT(a->dt(), 0.97 * b->dt()) << "the first step's dt did not see the mask's rho_obstacle";
  const double first = a->dt();
  a->step();
  EXPECT_NEAR(a->dt(), first, 0.02 * first) << "the second step's dt, which does see it";
}

// ---- whole steps against the CPU ------------------------------------------------------------------

TEST(ObstacleEffect, SmokeStepsAreTheOnePassThenTheBoundary) {
  // A circle going round a small circle (so u_o is not zero and changes) in a rough gas that moves.
  for (const std::string gradient : {"fd", "analytic"}) {
    ChapterRun run(Fluid::Smoke, circleScene("smoke", "path = \"circular\"\npath_radius = 0.05\nperiod = 0.5\n"),
            bareGas({"resolution=32", "smoke_resolution=32", "timestep=manual", "dt=0.003", "k=2", "nu=2e-3",
                     "obstacle_gradient=" + gradient}));
    auto made = run.make();
    auto* sim = dynamic_cast<one_pass_smoke::OnePassSmoke*>(made.get());
    ASSERT_NE(sim, nullptr);
    const int n = sim->width();
    const float rho0 = run.params.f("rho0");
    Grid rho(n, n);
    Velocity u{Grid(n, n), Grid(n, n)};
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) / n, y = (j + 0.5) / n, r = double((unsigned(i) * 2654435761u + unsigned(j) * 40503u) % 997u) / 997.0 - 0.5;
        rho(j, i) = float(rho0 * (1 + 0.04 * std::cos(2 * kPi * x + kPi * y) + 0.03 * r));
        u.u(j, i) = float(0.3 * (std::cos(kPi * y) * std::sin(3 * kPi * x + 0.4) + 0.25 * r));
        u.v(j, i) = float(0.3 * (std::sin(2 * kPi * x) * std::cos(kPi * y + 0.2) - 0.35 * r));
      }
    sim->setState(rho, u);
    const std::vector<Shape> shapes = readObstacles(run.scene, n);
    const GradientMode mode = gradient == "fd" ? GradientMode::FiniteDifference : GradientMode::Analytic;
    const one_pass_smoke::OnePassConstants constants{float(sim->dt()), float(sim->dx()), run.params.f("nu"), sim->equationOfState(),
                                                     run.params.b("density_clamp"), false,
                                                     run.params.choice("state_fetch") == "cubic"};
    for (int step = 0; step < 3; ++step) {
      one_pass_smoke::GasState cpu{sim->density(), sim->flow()};
      const double t = sim->time() + sim->dt();
      sim->step();
      cpu = one_pass_smoke::onePassStep(cpu, constants);
      smokeBoundary(cpu.velocity, cpu.density, obstacleField(shapes, n, t, mode, rho0, 1.0f), rho0);
      // The one pass's floats as chapter 03's twin test allows them (1e-5 of the scale), and the
      // boundary's normal from the GPU's phi and gradient, a few ulps off the CPU's: 1e-4.
      const std::string what = gradient + ", step " + std::to_string(step + 1);
      EXPECT_LT(maxAbsDiff(sim->density(), cpu.density), 1e-4f) << what;
      const Velocity gpu = sim->flow();
      EXPECT_LT(maxAbsDiff(gpu.u, cpu.velocity.u), 1e-4f) << what;
      EXPECT_LT(maxAbsDiff(gpu.v, cpu.velocity.v), 1e-4f) << what;
      // The independent answer: the cells inside hold the obstacle's own velocity and rho0.
      const Vec2 uo = velocityAt(shapes[0], t);
      const Vec2 c = positionAt(shapes[0], t);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          if (std::hypot((i + 0.5f) / n - c.x, (j + 0.5f) / n - c.y) < 0.15f - 0.5f / n) {
            EXPECT_NEAR(gpu.u(j, i), uo.x, 1e-5f) << what << " cell " << i << ", " << j;
            EXPECT_NEAR(gpu.v(j, i), uo.y, 1e-5f) << what << " cell " << i << ", " << j;
            EXPECT_NEAR(sim->density()(j, i), rho0, 1e-6f) << what;
          }
    }
  }
}

TEST(ObstacleEffect, LiquidStepIsTheForcesWithRhoObstacleTheBoundaryAndThePushOut) {
  for (const std::string gradient : {"fd", "analytic"}) {
    ChapterRun run(Fluid::Liquid, circleScene("liquid"),
            {"resolution=32", "timestep=manual", "dt=4e-4", "rest_density=manual", "rho0=0.9", "obstacle_gradient=" + gradient});
    auto made = run.make();
    auto* sim = dynamic_cast<pic_flip::PicFlip*>(made.get());
    ASSERT_NE(sim, nullptr);
    const int n = sim->width();
    const float dx = 1.0f / float(n), dt = 4e-4f;
    // Particles everywhere below 0.6, some inside the circle and heading into it at 2 domain/s.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), speed(-2.0f, 2.0f);
    Points x(1200, 2), u(1200, 2);
    for (int p = 0; p < 1200; ++p) {
      x(p, 0) = 0.02f + 0.96f * unit(rng), x(p, 1) = 0.02f + 0.58f * unit(rng);
      u(p, 0) = speed(rng), u(p, 1) = speed(rng);
    }
    sim->setParticles(x, u);
    sim->step();
    const std::vector<Shape> shapes = readObstacles(run.scene, n);
    const GradientMode mode = gradient == "fd" ? GradientMode::FiniteDifference : GradientMode::Analytic;
    const Field field = obstacleField(shapes, n, dt, mode, sim->restDensity(), run.params.f("radius"));

    const pic_flip::GridState grid = sim->readGrid();
    Velocity expected = pic_flip::applyForces(grid, Grid(sim->wallDensity() + field.density), sim->forces(), dt, dx);
    liquidBoundary(expected, field);
    // The forces' floats as chapter 05's twin test allows them (2e-5), and the boundary's normal
    // from the GPU's field: 1e-4 of velocities of a few domain/s.
    const Velocity after = sim->readNewVelocity();
    EXPECT_LT(maxAbsDiff(after.u, expected.u), 1e-4f) << gradient;
    EXPECT_LT(maxAbsDiff(after.v, expected.v), 1e-4f) << gradient;
    // rho_obstacle does push: without it the forces differ (by far more than the tolerance).
    const Velocity without = pic_flip::applyForces(grid, sim->wallDensity(), sim->forces(), dt, dx);
    EXPECT_GT(maxAbsDiff(without.u, expected.u) + maxAbsDiff(without.v, expected.v), 1e-2f) << gradient;

    Points xe = x, ue = u;
    pic_flip::blend(xe, ue, {grid.u, grid.v}, after, run.params.f("r"), n);
    pic_flip::move(xe, after, dt, n, pic_flip::Integrator::RK2);
    const int pushed = pushOut(xe, ue, shapes, dt, n);
    const Points xg = sim->particles().positions(), ug = sim->particles().velocities();
    EXPECT_LT((xg - xe).abs().maxCoeff(), 1e-5f) << gradient;
    EXPECT_LT((ug - ue).abs().maxCoeff(), 1e-3f) << gradient;
    EXPECT_GT(pushed, 50) << "the test's particles inside the circle are pushed out";
    EXPECT_EQ(column(sim->diagnose(), "particles_pushed"), pushed) << gradient;
    // The independent answer: no particle inside the circle, by its own distance.
    int inside = 0;
    for (Eigen::Index p = 0; p < xg.rows(); ++p) inside += std::hypot(xg(p, 0) - 0.5f, xg(p, 1) - 0.3f) < 0.15f;
    EXPECT_EQ(inside, 0) << gradient;
    EXPECT_EQ(column(sim->diagnose(), "particles_inside"), 0) << gradient;
  }
}

// ---- independent answers ------------------------------------------------------------------------

TEST(ObstacleEffect, DumpsAndStats) {
  {
    ChapterRun run(Fluid::Smoke, circleScene("smoke"), {"resolution=32", "smoke_resolution=64"});
    auto sim = run.make();
    sim->step();
    const auto fields = sim->fields();
    for (const char* name : {"obstacle_sdf", "obstacle_grad_x", "obstacle_grad_y", "density", "smoke"}) {
      const sf::cpu::NamedArray* f = named(fields, name);
      ASSERT_NE(f, nullptr) << name;
      const size_t cells = std::string(name) == "smoke" ? 64 : 32;  // the smoke grid, or the velocity grid
      EXPECT_EQ(f->shape, (std::vector<size_t>{cells, cells})) << name;
    }
    // phi of a circle is its exact distance at every cell centre.
    const Grid phi = gridOf(*named(fields, "obstacle_sdf"));
    float worst = 0;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        worst = std::max(worst, std::abs(phi(j, i) - (std::hypot((i + 0.5f) / 32 - 0.5f, (j + 0.5f) / 32 - 0.3f) - 0.15f)));
    EXPECT_LT(worst, 1e-5f);
    const sf::cpu::Diagnostics d = sim->diagnose();
    EXPECT_EQ(column(d, "obstacle_speed"), 0);
    EXPECT_TRUE(hasColumn(d, "smoke_inside"));
  }
  {
    ChapterRun run(Fluid::Liquid, scene("paddle_small.toml"));
    auto sim = run.make();
    sim->step();
    const auto fields = sim->fields();
    ASSERT_NE(named(fields, "obstacle_sdf"), nullptr);
    EXPECT_EQ(named(fields, "obstacle_sdf")->shape, (std::vector<size_t>{48, 48}));
    ASSERT_NE(named(fields, "particles_x"), nullptr);
    EXPECT_EQ(named(fields, "particles_x")->shape.size(), 2u);
    const sf::cpu::Diagnostics d = sim->diagnose();
    // The paddle goes 0.4 and back each second: 0.8 domain/s.
    EXPECT_NEAR(column(d, "obstacle_speed"), 0.8, 1e-5);
    EXPECT_TRUE(hasColumn(d, "particles_pushed"));
    EXPECT_EQ(column(d, "particles_inside"), 0);
  }
}

TEST(ObstacleEffect, SeedsInsideAnObstacleAreRemoved) {
  const std::string file = circleScene("liquid");
  ChapterRun without(Fluid::Liquid, file, {"resolution=32", "obstacles=false"});
  auto a = without.make();
  const Points seeds = dynamic_cast<pic_flip::PicFlip&>(*a).particles().positions();
  int inside = 0;
  for (Eigen::Index p = 0; p < seeds.rows(); ++p) inside += std::hypot(seeds(p, 0) - 0.5f, seeds(p, 1) - 0.3f) < 0.15f;
  ASSERT_GT(inside, 30);
  ChapterRun with(Fluid::Liquid, file, {"resolution=32"});
  auto b = with.make();
  const Points kept = dynamic_cast<pic_flip::PicFlip&>(*b).particles().positions();
  EXPECT_EQ(seeds.rows() - kept.rows(), inside) << "exactly the seeds inside the circle are removed";
  EXPECT_EQ(column(b->diagnose(), "particles_inside"), 0);

  // A liquid wholly inside an obstacle is refused.
  const std::string buried = sceneFile(
      "buried.toml", "fluid = \"liquid\"\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.3\nwidth = 0.1\nheight = 0.1\n"
                     "[[obstacle]]\nkind = \"circle\"\nx = 0.5\ny = 0.3\nradius = 0.2\n");
  ChapterRun r(Fluid::Liquid, buried, {"resolution=32"});
  EXPECT_THROW(r.make(), sf::app::UsageError);
}

TEST(ObstacleEffect, AFastObstacleBoundsTheTimeStep) {
  // A circle of radius 0.05 going round a circle of radius 0.1 every 0.01 s: 2 pi 0.1 / 0.01 =
  // 62.8 domain/s, faster than the liquid's sound (c ~ 14): dt = safety dx / 62.8.
  ChapterRun run(Fluid::Liquid,
          sceneFile("fast.toml", "fluid = \"liquid\"\n[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.2\nwidth = 1.0\nheight = 0.4\n"
                                             "[[obstacle]]\nkind = \"circle\"\nx = 0.5\ny = 0.6\nradius = 0.05\npath = \"circular\"\n"
                                             "path_radius = 0.1\nperiod = 0.01\n"),
          {"resolution=32"});
  auto sim = run.make();
  const double speed = 2 * kPi * 0.1 / 0.01;
  for (int k = 0; k < 3; ++k) {
    sim->step();
    EXPECT_NEAR(column(sim->diagnose(), "obstacle_speed"), speed, 1e-3 * speed);
    EXPECT_LE(sim->dt(), run.params.number("safety") * sim->dx() / speed * (1 + 1e-6)) << "step " << k + 1;
  }
}

// A pool against a wall of obstacle at x = 0.6 reaching `right` (past the domain's edge), far
// taller than the domain: the deeper wall has the same surface and band, only its inside differs.
std::string wallScene(const std::string& name, double right) {
  const double width = right - 0.6;
  return sceneFile(name, "fluid = \"liquid\"\n[[shape]]\nkind = \"box\"\nx = 0.3\ny = 0.2\nwidth = 0.6\nheight = 0.4\n"
                         "[[obstacle]]\nkind = \"box\"\nx = " + std::to_string(0.6 + width / 2) + "\ny = 0.5\nhalf_width = " +
                             std::to_string(width / 2) + "\nhalf_height = 1.5\n");
}

TEST(ObstacleEffect, TheLiquidsDtDoesNotDependOnHowDeepAStaticObstacleIs) {
  // rho_obstacle grows with the depth: 0.2 deep (the wall to x = 1.0) it is about 1.6 rho0, 0.4 deep
  // (to x = 1.4) about 2.6 rho0. The acoustic limit sees only the cells the liquid reaches, where
  // both walls are alike, so both runs take the same steps. pressure = paper: c = sqrt(k rho)
  // depends on the density (eos with gamma = 1 does not).
  const std::vector<std::string> sets = {"resolution=32", "pressure=paper"};
  ChapterRun shallowRun(Fluid::Liquid, wallScene("wall_shallow.toml", 1.0), sets);
  ChapterRun deepRun(Fluid::Liquid, wallScene("wall_deep.toml", 1.4), sets);
  auto shallow = shallowRun.make();
  auto deep = deepRun.make();
  const float shallowPhi = gridOf(*named(shallow->fields(), "obstacle_sdf")).minCoeff();
  const float deepPhi = gridOf(*named(deep->fields(), "obstacle_sdf")).minCoeff();
  ASSERT_LT(deepPhi, shallowPhi - 0.1f) << "the deep wall must reach deeper than the shallow one, or the test shows nothing";
  for (int k = 0; k < 5; ++k) {
    shallow->step();
    deep->step();
    // Alike to float rounding: the two boxes' faces come from different centres and half-widths
    // (4.5e-8 of dt seen); over the whole grid the deep wall's 2.6 rho0 would make it some 10 % shorter.
    EXPECT_NEAR(deep->dt(), shallow->dt(), 1e-6 * shallow->dt()) << "step " << k + 1 << ": dt follows the obstacle's inside";
  }
}

TEST(ObstacleEffect, TheLiquidReadsRhoObstacleBackOnlyAfterARedraw) {
  // Static: read once, when the solver is built; the field is never drawn again. Moving (a circle
  // on a path): drawn every step, read back by the next step's dt limits.
  ChapterRun still(Fluid::Liquid, wallScene("wall_still.toml", 1.0), {"resolution=32"});
  ChapterRun moving(Fluid::Liquid, circleScene("liquid", "path = \"circular\"\npath_radius = 0.05\nperiod = 0.5\n"), {"resolution=32"});
  auto stillSim = still.make();
  auto movingSim = moving.make();
  auto* a = dynamic_cast<pic_flip::PicFlip*>(stillSim.get());
  auto* b = dynamic_cast<pic_flip::PicFlip*>(movingSim.get());
  ASSERT_TRUE(a && b);
  for (int k = 0; k < 5; ++k) a->step(), b->step();
  EXPECT_EQ(a->extraDensityReads(), 1) << "a static obstacle's density read back on steps where nothing was redrawn";
  EXPECT_EQ(b->extraDensityReads(), 5) << "a moving obstacle's density: once when built, then after each of the first 4 steps' redraws";
}

TEST(ObstacleEffect, TheMouseDragsAnObstacleInsteadOfPaintingUnderIt) {
  {  // smoke: a stroke on the circle moves it and paints no smoke; one away paints smoke
    ChapterRun run(Fluid::Smoke, circleScene("smoke", "drag = true\n"),
            bareGas({"resolution=32", "smoke_resolution=32", "smoke=true", "obstacles=true", "drag_speed_max=100"}));
    auto sim = run.make();
    sf::app::Brush on;
    on.x = 0.5f, on.y = 0.3f, on.dx = 0.05f, on.dy = 0;
    sim->paint(on);
    sim->step();
    const auto fields = sim->fields();
    ASSERT_NE(named(fields, "smoke"), nullptr);
    EXPECT_EQ(gridOf(*named(fields, "smoke")).abs().maxCoeff(), 0.0f) << "the stroke took the obstacle, not the smoke";
    const Grid phi = gridOf(*named(fields, "obstacle_sdf"));
    float worst = 0;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i)
        worst = std::max(worst, std::abs(phi(j, i) - (std::hypot((i + 0.5f) / 32 - 0.55f, (j + 0.5f) / 32 - 0.3f) - 0.15f)));
    EXPECT_LT(worst, 1e-5f) << "the circle moved by the stroke's 0.05";
    sf::app::Brush away;
    away.x = 0.15f, away.y = 0.85f;
    sim->paint(away);
    EXPECT_GT(gridOf(*named(sim->fields(), "smoke")).maxCoeff(), 0.0f) << "away from the obstacle the brush paints smoke";
  }
  {  // liquid: a stroke on the paddle does not push the particles under the brush
    ChapterRun run(Fluid::Liquid, scene("paddle_small.toml"));
    auto made = run.make();
    auto& sim = dynamic_cast<pic_flip::PicFlip&>(*made);
    const Points before = sim.particles().velocities();
    sf::app::Brush on;
    on.x = 0.3f, on.y = 0.3f, on.dx = 0.02f, on.dy = 0;
    sim.paint(on);
    EXPECT_EQ((sim.particles().velocities() - before).abs().maxCoeff(), 0.0f) << "the stroke took the paddle";
    sf::app::Brush away = on;
    away.x = 0.8f, away.y = 0.2f;
    sim.paint(away);
    EXPECT_GT((sim.particles().velocities() - before).abs().maxCoeff(), 0.0f) << "away from the paddle it pushes the liquid";
  }
}
