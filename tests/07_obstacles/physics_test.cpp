// Chapter 07 against answers that do not come from its code: no smoke gets into a static
// obstacle, no particle is inside one at the end of any step (static, fast, thin and moving),
// a fluid at rest around an obstacle stays at rest, no mass is lost to one, a moving obstacle
// moves the fluid, and the finite-difference normal agrees with the analytic one and converges.
// The twin and field tests check that the GPU does what obstacles_cpu.cpp does; these check the
// physics of both, so a mistake made alike in a pass and its twin (mutants.toml, section
// "physics") is caught here.
//
// Every obstacle is evaluated here from the scene's own numbers, by this file's own distance
// functions (Obstacle below), never by the program's field: a wrong field would otherwise agree
// with itself. Every measure is computed from what the solvers read back (the smoke's grids, the
// particles), not from the chapter's stats, except where a test checks that a stat agrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/session.h"
#include "obstacles.h"
#include "obstacles_cpu.h"  // kPushMargin, the design's margin
#include "one_pass_smoke.h"
#include "pic_flip.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using sf::cpu::Grid;
using sf::cpu::Points;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- the obstacles, written here from their definitions ---------------------------------------

// One [[obstacle]] as the tests write it: a circle or a box (rotated by `angle` degrees about its
// centre), static or on a linear path (back and forth to (x, y) + travel, a triangle wave of the
// period: there at period / 2).
struct Obstacle {
  enum Kind { Circle, Box } kind = Circle;
  double x = 0.5, y = 0.5, angle = 0;
  double radius = 0.1, halfWidth = 0.05, halfHeight = 0.05;
  double travelX = 0, travelY = 0, period = 0;  // period 0: static

  bool moves() const { return period > 0; }
  // The centre at time t.
  void centreAt(double t, double& cx, double& cy) const {
    cx = x, cy = y;
    if (!moves()) return;
    const double s = t / period - std::floor(t / period);
    const double w = s < 0.5 ? 2 * s : 2 - 2 * s;
    cx += w * travelX, cy += w * travelY;
  }
  // Its velocity at time t (the path's derivative; +-2 travel / period).
  void velocityAt(double t, double& u, double& v) const {
    u = v = 0;
    if (!moves()) return;
    const double s = t / period - std::floor(t / period);
    const double sign = s < 0.5 ? 1 : -1;
    u = sign * 2 * travelX / period, v = sign * 2 * travelY / period;
  }
  double speed() const { return moves() ? 2 * std::hypot(travelX, travelY) / period : 0; }
  // The signed distance at (px, py), time t: < 0 inside. Exact for both kinds.
  double phi(double px, double py, double t) const {
    double cx, cy;
    centreAt(t, cx, cy);
    const double a = angle * kPi / 180;
    const double qx = std::cos(a) * (px - cx) + std::sin(a) * (py - cy);
    const double qy = -std::sin(a) * (px - cx) + std::cos(a) * (py - cy);
    if (kind == Circle) return std::hypot(qx, qy) - radius;
    const double dx = std::abs(qx) - halfWidth, dy = std::abs(qy) - halfHeight;
    return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) + std::min(std::max(dx, dy), 0.0);
  }
  // The scene's table.
  std::string toml() const {
    std::ostringstream s;
    s.precision(17);
    s << "\n[[obstacle]]\nkind = \"" << (kind == Circle ? "circle" : "box") << "\"\nx = " << x << "\ny = " << y << "\n";
    if (kind == Circle) s << "radius = " << radius << "\n";
    else s << "half_width = " << halfWidth << "\nhalf_height = " << halfHeight << "\nangle = " << angle << "\n";
    if (moves()) s << "path = \"linear\"\ntravel = [" << travelX << ", " << travelY << "]\nperiod = " << period << "\n";
    return s.str();
  }
};

Obstacle circle(double x, double y, double r) {
  Obstacle o;
  o.kind = Obstacle::Circle, o.x = x, o.y = y, o.radius = r;
  return o;
}
Obstacle box(double x, double y, double hw, double hh, double angle = 0) {
  Obstacle o;
  o.kind = Obstacle::Box, o.x = x, o.y = y, o.halfWidth = hw, o.halfHeight = hh, o.angle = angle;
  return o;
}
Obstacle onPath(Obstacle o, double travelX, double travelY, double period) {
  o.travelX = travelX, o.travelY = travelY, o.period = period;
  return o;
}

double phiOf(const std::vector<Obstacle>& shapes, double px, double py, double t) {
  double phi = 1e30;
  for (const auto& s : shapes) phi = std::min(phi, s.phi(px, py, t));
  return phi;
}
std::string tablesOf(const std::vector<Obstacle>& shapes) {
  std::string text;
  for (const auto& s : shapes) text += s.toml();
  return text;
}

// ---- the two fluids as chapter 07's program runs them ----------------------------------------

// The chapter for the scene's fluid: parameters and effects declared, the scene (written from
// `text`) with its `effects` and [params], then `sets` as --set would.
struct Flow {
  sf::app::Chapter chapter;
  sf::app::Registry params;
  sf::app::Scene scene;
  std::unique_ptr<sf::app::Session> session;

  Flow(obstacles::Fluid fluid, const std::string& text, const std::vector<std::string>& sets) : chapter(obstacles::chapter(fluid)) {
    chapter.declareAll(params);
    scene = sf::app::Scene::load(sf::test::scratchFile("scene.toml", text));
    sf::app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
    session = std::make_unique<sf::app::Session>(chapter, params, scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  }
  void step() { session->step(); }
  double time() { return session->time(); }
  int n() { return session->sim().width(); }
  double dx() { return session->sim().dx(); }
  one_pass_smoke::OnePassSmoke& smoke() { return static_cast<one_pass_smoke::OnePassSmoke&>(session->sim()); }
  pic_flip::PicFlip& liquid() { return static_cast<pic_flip::PicFlip&>(session->sim()); }
  // A dumped field by name ([y, x]).
  Grid field(const std::string& name) {
    for (const auto& f : session->sim().fields())
      if (f.name == name) return Eigen::Map<const Grid>(f.data.data(), Eigen::Index(f.shape[0]), Eigen::Index(f.shape[1]));
    ADD_FAILURE() << "no field " << name;
    return Grid();
  }
  double stat(const std::string& name) {
    for (const auto& [key, value] : session->sim().diagnose().extra)
      if (key == name) return value;
    ADD_FAILURE() << "no stats column " << name;
    return std::nan("");
  }
  bool hasPass(const std::string& name) {
    for (const auto& p : session->sim().passes().names())
      if (p == name) return true;
    return false;
  }
};

// The smoke's scene: its effects, resolution n for both grids, the tables.
std::string smokeScene(const std::vector<std::string>& effects, int n, const std::string& tables) {
  std::string list = "effects = [";
  for (size_t k = 0; k < effects.size(); ++k) list += (k ? ", \"" : "\"") + effects[k] + "\"";
  return list + "]\n" + tables + "\n[params]\nresolution = " + std::to_string(n) + "\nsmoke_resolution = " + std::to_string(n) + "\n";
}

// The liquid's pressure, as chapter 05's physics tests run it (tests/05_pic_flip_liquid/
// physics_test.cpp, kLiquidPressure: why): the clamped equation of state, rho0 = 1, the density a
// uniform fill splats.
const char* kLiquidParams = "[params]\nresolution = 32\nparticles_per_cell = 8\nradius = 3\npressure = \"eos\"\n"
                            "pressure_clamp = true\nrest_density = \"manual\"\nrho0 = 1\n";
std::string liquidScene(const std::string& shapes, const std::vector<Obstacle>& obstacles) {
  return std::string("fluid = \"liquid\"\n") + shapes + tablesOf(obstacles) + "\n" + kLiquidParams;
}
// A layer of liquid `depth` deep over the whole floor.
std::string pool(double depth) {
  std::ostringstream s;
  s << "[[shape]]\nkind = \"box\"\nx = 0.5\ny = " << depth / 2 << "\nwidth = 1.0\nheight = " << depth << "\n";
  return s.str();
}

// The particles whose centre is inside the obstacles at t (phi < 0 by Obstacle's distance), and
// the deepest of them (cells, <= 0; 0 when none).
struct Inside {
  long count = 0;
  double deepest = 0;
};
Inside particlesInside(const Points& x, const std::vector<Obstacle>& shapes, double t, double dx) {
  Inside in;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const double phi = phiOf(shapes, x(p, 0), x(p, 1), t);
    if (phi < 0) ++in.count, in.deepest = std::min(in.deepest, phi / dx);
  }
  return in;
}

// Every step for `steps` steps: no particle inside the obstacles at the step's end, none lost,
// all finite. Returns the fastest the obstacles moved in one step, in cells (measured here from
// the path, over the step's dt).
double checkNoneInsideEveryStep(Flow& r, const std::vector<Obstacle>& shapes, int steps, const std::string& what) {
  const Eigen::Index n0 = Eigen::Index(r.liquid().particles().size());
  double cellsAStep = 0;
  for (int s = 0; s < steps; ++s) {
    const double t0 = r.time();
    r.step();
    const double t1 = r.time();
    for (const auto& o : shapes) {
      double ax, ay, bx, by;
      o.centreAt(t0, ax, ay), o.centreAt(t1, bx, by);
      cellsAStep = std::max(cellsAStep, std::hypot(bx - ax, by - ay) / r.dx());
    }
    const Points x = r.liquid().particles().positions();
    EXPECT_EQ(x.rows(), n0) << what << ": step " << s;
    if (!x.isFinite().all()) {
      ADD_FAILURE() << what << ": non-finite positions at step " << s;
      return cellsAStep;
    }
    const Inside in = particlesInside(x, shapes, t1, r.dx());
    if (in.count) {
      ADD_FAILURE() << what << ": at step " << s << " (t = " << t1 << " s) " << in.count << " particles inside an obstacle, the deepest "
                    << -in.deepest << " cells in";
      return cellsAStep;
    }
  }
  return cellsAStep;
}

double kineticEnergyPerMass(const Points& u) {
  return 0.5 * (u.col(0).cast<double>().square() + u.col(1).cast<double>().square()).sum();
}

}  // namespace

// ---- smoke: none inside a static obstacle ---------------------------------------------------------

namespace {
// An emitter of smoke and heat below a circle, a box tilted 30 degrees above and to the side,
// 40^2 (both grids): the plume rises onto the circle, parts round it and reaches the box.
const std::vector<Obstacle> kSmokeObstacles = {circle(0.5, 0.42, 0.12), box(0.72, 0.75, 0.1, 0.05, 30)};
const char* kSmokeEmitter = "[[emitter]]\nx = 0.5\ny = 0.12\nradius = 0.07\nsmoke = 1\ntemperature = 1\n";
}  // namespace

// 1000 steps (the count). Inside a static obstacle the velocity is the obstacle's, zero,
// so the transport's fetch at a cell more than one cell inside (phi < -dx) returns that cell's
// own value (its bilinear stencil touches only cells inside, all at rest): smoke that starts at
// zero there stays at zero up to rounding; only cells within a cell of the surface see the flow.
// Bound: 1e-3 of the largest smoke density outside (the peak the emitter builds up, measured at
// the end): a boundary pass that left the flow's velocity inside, or a field a cell off, lets
// the plume in at a good part of that peak.
TEST(SmokePhysics, NoSmokeInsideAStaticObstacleAfterAThousandSteps) {
  Flow r(obstacles::Fluid::Smoke, smokeScene({"smoke", "temperature", "buoyancy", "obstacles"}, 40, kSmokeEmitter + tablesOf(kSmokeObstacles)),
        {});
  for (int s = 0; s < 1000; ++s) r.step();
  const Grid smoke = r.field("smoke");
  ASSERT_EQ(smoke.rows(), 40);
  const double dx = r.dx();
  double inside = 0, outside = 0;
  long deepCells = 0;
  for (Eigen::Index j = 0; j < smoke.rows(); ++j)
    for (Eigen::Index i = 0; i < smoke.cols(); ++i) {
      const double phi = phiOf(kSmokeObstacles, (i + 0.5) * dx, (j + 0.5) * dx, r.time());
      if (phi < -dx) inside = std::max(inside, double(smoke(j, i))), ++deepCells;
      if (phi > 0) outside = std::max(outside, double(smoke(j, i)));
    }
  std::printf("[   INFO   ] smoke after 1000 steps (t = %.3f s): peak outside %.4g, largest more than a cell inside %.3g (%ld cells), "
              "stat smoke_inside %.3g\n",
              r.time(), outside, inside, deepCells, r.stat("smoke_inside"));
  ASSERT_GT(deepCells, 20);
  ASSERT_GT(outside, 0.1) << "the emitter made no plume to keep out";
  EXPECT_LT(inside, 1e-3 * outside) << "smoke got into a static obstacle";
  EXPECT_LT(r.stat("smoke_inside"), 1e-3 * outside) << "the stats column says otherwise";
  // The plume reached the obstacles: the cells just outside the circle's top and bottom hold smoke.
  double near = 0;
  for (Eigen::Index j = 0; j < smoke.rows(); ++j)
    for (Eigen::Index i = 0; i < smoke.cols(); ++i) {
      const double phi = phiOf(kSmokeObstacles, (i + 0.5) * dx, (j + 0.5) * dx, r.time());
      if (phi > 0 && phi < 2 * dx) near = std::max(near, double(smoke(j, i)));
    }
  EXPECT_GT(near, 0.1 * outside) << "the plume never came near the obstacles: the test shows nothing";
  // The cells inside hold what the design says, (u_o, rho0) = (0, rho0) (cells within 1e-3 of a
  // cell of the surface left out: there the field's float phi and this exact one may disagree).
  const Grid rho = r.smoke().density();
  const auto u = r.smoke().flow();
  const double rho0 = r.params.number("rho0");
  double rhoOff = 0, speedInside = 0;
  for (Eigen::Index j = 0; j < rho.rows(); ++j)
    for (Eigen::Index i = 0; i < rho.cols(); ++i)
      if (phiOf(kSmokeObstacles, (i + 0.5) * dx, (j + 0.5) * dx, r.time()) < -1e-3 * dx) {
        rhoOff = std::max(rhoOff, std::abs(double(rho(j, i)) - rho0));
        speedInside = std::max(speedInside, std::hypot(double(u.u(j, i)), double(u.v(j, i))));
      }
  EXPECT_LT(rhoOff, 1e-6 * rho0) << "the obstacle cells do not hold rho0";
  EXPECT_LT(speedInside, 1e-6) << "the gas inside a static obstacle moves";
}

// ---- smoke: rest stays at rest, mass kept ---------------------------------------------------------

// Gas at rest (rho0 everywhere, no sources) round the same two obstacles, 300 steps at 40^2:
// obstacle cells hold (0, rho0), exactly the gas's own state, so no pressure differs anywhere and
// the band's condition on zero velocity gives zero. max|u| must stay below 1e-5 domain/s (c =
// sqrt(k / rho0) = 1: a density error of 1e-5 rho0 drives about that speed); an obstacle held at
// any other density than the gas's rest density sets off sound waves of about c times the
// difference.
TEST(SmokePhysics, GasAtRestRoundAStaticObstacleStaysAtRest) {
  Flow r(obstacles::Fluid::Smoke, smokeScene({"obstacles"}, 40, tablesOf(kSmokeObstacles)), {});
  ASSERT_TRUE(r.hasPass("obstacle boundary"));
  double fastest = 0;
  for (int s = 0; s < 300; ++s) {
    r.step();
    if (s % 50 != 49) continue;
    const auto u = r.smoke().flow();
    fastest = std::max(fastest, double((u.u.square() + u.v.square()).sqrt().maxCoeff()));
  }
  std::printf("[   INFO   ] gas at rest round the obstacles, 300 steps: max|u| %.3g domain/s\n", fastest);
  EXPECT_LT(fastest, 1e-5) << "the gas at rest round a static obstacle started to move";
}

// The plume of the first test, 600 steps: the gas's mass in the fluid cells, sum rho dx^2 over
// the cells outside the obstacles (phi > 0 by the shapes' own distance; the obstacle cells hold
// rho0 by design, the paper's re-injection, so they are not the fluid's and are left out),
// against its start. Chapter 03's weakly compressible one pass is not exactly conservative (its
// semi-Lagrangian continuity), so the same plume without obstacles is the reference: with them
// the drift must stay within 1 % of the mass and within twice the drift without them plus 0.5 %.
// A boundary that loses gas (rho inside not rho0, or a band that lets the flow through the wall)
// changes it by more.
TEST(SmokePhysics, GasMassInTheFluidCellsIsKept) {
  auto drift = [&](bool withObstacles) {
    const std::vector<Obstacle> shapes = withObstacles ? kSmokeObstacles : std::vector<Obstacle>{};
    Flow r(obstacles::Fluid::Smoke, smokeScene({"smoke", "temperature", "buoyancy", "obstacles"}, 40, kSmokeEmitter + tablesOf(shapes)), {});
    auto fluidMass = [&]() {
      const Grid rho = r.smoke().density();
      const double dx = r.dx();
      double m = 0;
      for (Eigen::Index j = 0; j < rho.rows(); ++j)
        for (Eigen::Index i = 0; i < rho.cols(); ++i)
          if (phiOf(shapes, (i + 0.5) * dx, (j + 0.5) * dx, r.time()) > 0) m += double(rho(j, i)) * dx * dx;
      return m;
    };
    r.step();
    const double m0 = fluidMass();
    double worst = 0;
    for (int s = 0; s < 600; ++s) {
      r.step();
      if (s % 100 == 99) worst = std::max(worst, std::abs(fluidMass() / m0 - 1));
    }
    return worst;
  };
  const double without = drift(false), with = drift(true);
  std::printf("[   INFO   ] gas mass drift over 600 steps: without obstacles %.3g, with %.3g\n", without, with);
  EXPECT_LT(with, 0.01) << "the gas lost (or gained) mass round the obstacles";
  EXPECT_LT(with, 2 * without + 0.005) << "the obstacles changed the gas's mass beyond the scheme's own drift";
}

// ---- smoke: a moving obstacle carries gas --------------------------------------------------------

// A circle (radius 0.1) moving right at 0.2 domain/s (travel 0.4 in half a period of 4 s) through
// gas at rest, 40^2, for 1 s (it moves 0.2, 8 cells): the gas inside takes its velocity, the
// band's normal velocity follows it, so the gas gains momentum along +x. Measured here over the
// fluid cells (phi > 0): sum rho u dx^2 must be at least half the momentum of the gas the circle
// displaces moving at its speed, rho0 pi r^2 U (a body pushes about its own displaced mass along:
// the added mass of a cylinder in potential flow is exactly that; its wake adds more: measured
// 2.1 times it); the cross-stream momentum below a fifth of it (measured 1e-10: the flow is
// symmetric about the path). A velocity inside of zero (not the obstacle's), or
// a band condition that ignores u_o, leaves the gas nearly still.
TEST(SmokePhysics, AMovingObstacleCarriesTheGasAlong) {
  const std::vector<Obstacle> shapes = {onPath(circle(0.3, 0.5, 0.1), 0.4, 0, 4)};
  Flow r(obstacles::Fluid::Smoke, smokeScene({"obstacles"}, 40, tablesOf(shapes)), {});
  ASSERT_TRUE(r.hasPass("obstacle field"));
  while (r.time() < 1.0) r.step();
  const Grid rho = r.smoke().density();
  const auto u = r.smoke().flow();
  const double dx = r.dx();
  double px = 0, py = 0, ke = 0;
  for (Eigen::Index j = 0; j < rho.rows(); ++j)
    for (Eigen::Index i = 0; i < rho.cols(); ++i)
      if (phiOf(shapes, (i + 0.5) * dx, (j + 0.5) * dx, r.time()) > 0) {
        px += double(rho(j, i)) * u.u(j, i) * dx * dx, py += double(rho(j, i)) * u.v(j, i) * dx * dx;
        ke += 0.5 * double(rho(j, i)) * (u.u(j, i) * u.u(j, i) + u.v(j, i) * u.v(j, i)) * dx * dx;
      }
  // Inside (more than 1e-3 of a cell in), the gas moves with the circle: u_o from its path.
  double uo, vo, worstInside = 0;
  shapes[0].velocityAt(r.time(), uo, vo);
  long insideCells = 0;
  for (Eigen::Index j = 0; j < rho.rows(); ++j)
    for (Eigen::Index i = 0; i < rho.cols(); ++i)
      if (phiOf(shapes, (i + 0.5) * dx, (j + 0.5) * dx, r.time()) < -1e-3 * dx)
        worstInside = std::max(worstInside, std::hypot(u.u(j, i) - uo, u.v(j, i) - vo)), ++insideCells;
  ASSERT_GT(insideCells, 20);
  EXPECT_LT(worstInside, 1e-3 * shapes[0].speed()) << "the gas inside the moving obstacle does not move with it";
  const double displaced = kPi * 0.1 * 0.1 * shapes[0].speed();
  std::printf("[   INFO   ] moving circle at %.2f domain/s after %.3f s: gas momentum (%.4g, %.4g), rho0 pi r^2 U = %.4g, kinetic energy %.3g\n",
              shapes[0].speed(), r.time(), px, py, displaced, ke);
  EXPECT_GT(px, 0.5 * displaced) << "the moving obstacle did not carry the gas along";
  EXPECT_LT(std::abs(py), 0.2 * px) << "the gas moved across the obstacle's path";
  EXPECT_GT(r.stat("obstacle_speed"), 0.9 * shapes[0].speed());
  EXPECT_LT(r.stat("obstacle_speed"), 1.1 * shapes[0].speed());
}

// ---- the normal: finite differences against the analytic gradient ----------------------------------

namespace {
// The worst angle (radians) between the field's normal (obstacle_grad_x, _y as dumped) and the
// exact one (the circle's radial direction), over the cells near the surface outside it (0 <=
// phi < 2 dx), where the exact distance is smooth; gradient mode `mode`, n x n.
double normalError(int n, const std::string& mode) {
  const Obstacle c = circle(0.5, 0.5, 0.2);
  Flow r(obstacles::Fluid::Smoke, smokeScene({"obstacles"}, n, tablesOf({c})), {"obstacle_gradient=" + mode});
  r.step();
  const Grid gx = r.field("obstacle_grad_x"), gy = r.field("obstacle_grad_y");
  const double dx = r.dx();
  double worst = 0;
  long cells = 0;
  for (Eigen::Index j = 0; j < gx.rows(); ++j)
    for (Eigen::Index i = 0; i < gx.cols(); ++i) {
      const double x = (i + 0.5) * dx - 0.5, y = (j + 0.5) * dx - 0.5;
      const double phi = std::hypot(x, y) - c.radius;
      if (phi < 0 || phi >= 2 * dx) continue;
      const double g = std::hypot(double(gx(j, i)), double(gy(j, i)));
      const double cosAngle = (gx(j, i) * x + gy(j, i) * y) / (g * std::hypot(x, y));
      worst = std::max(worst, std::acos(std::clamp(cosAngle, -1.0, 1.0))), ++cells;
    }
  EXPECT_GT(cells, 4 * n / 2) << "the band holds too few cells";
  return worst;
}
}  // namespace

// The centred difference of an exact distance over two cells errs by O(dx^2 / r^2) in the
// normal's direction (its Taylor term phi''' dx^2 / 6; the circle's distance is smooth outside
// it): refined from 32^2 to 64^2 the error must shrink by at least 3 (second order quarters it:
// measured 2.5e-3 -> 6.9e-4 rad, a ratio of 3.65; a one-sided, first-order difference would only
// halve it, and be some ten times larger), and at 32^2 stay below 1e-2 rad. The analytic
// gradient is the exact normal: below 1e-5 rad (float rounding; measured 3e-8) at both sizes.
TEST(GradientPhysics, FiniteDifferenceNormalConvergesAndAnalyticIsExact) {
  const double fd32 = normalError(32, "fd"), fd64 = normalError(64, "fd");
  const double an32 = normalError(32, "analytic"), an64 = normalError(64, "analytic");
  std::printf("[   INFO   ] normal's worst angle near a circle of radius 0.2: fd %.3g rad (32^2), %.3g (64^2), ratio %.2f; analytic "
              "%.3g, %.3g\n",
              fd32, fd64, fd32 / fd64, an32, an64);
  EXPECT_LT(fd64, fd32 / 3) << "the fd normal's error does not shrink as the second order it is";
  EXPECT_LT(fd32, 1e-2) << "the fd normal is off by more than a coarse grid explains";
  EXPECT_LT(an32, 1e-5);
  EXPECT_LT(an64, 1e-5);
}

// The plume past the circle and the box (40^2, 300 steps) with obstacle_gradient = fd and =
// analytic: the two runs differ only by the normals in the band (the error above: 2.5e-3 rad at
// 32^2, less at 40^2; the box's corners, where the centred difference straddles the medial axis,
// more) and must close: the smoke fields' L1 difference below 2e-3 of the smoke's L1, the size of
// the normals' difference (measured 1.5e-5: the band is a small part of the flow).
TEST(GradientPhysics, FdAndAnalyticRunsClose) {
  Grid smoke[2];
  const char* modes[2] = {"obstacle_gradient=fd", "obstacle_gradient=analytic"};
  for (int k = 0; k < 2; ++k) {
    Flow r(obstacles::Fluid::Smoke, smokeScene({"smoke", "temperature", "buoyancy", "obstacles"}, 40, kSmokeEmitter + tablesOf(kSmokeObstacles)),
          {modes[k]});
    for (int s = 0; s < 300; ++s) r.step();
    smoke[k] = r.field("smoke");
  }
  const double total = smoke[0].cast<double>().abs().sum();
  const double difference = (smoke[0] - smoke[1]).cast<double>().abs().sum();
  std::printf("[   INFO   ] fd against analytic, 300 steps of the plume: L1 difference %.3g of the smoke's L1\n", difference / total);
  ASSERT_GT(total, 0);
  EXPECT_LT(difference / total, 2e-3) << "fd and analytic normals give different runs";
}

// ---- the liquid: no particle inside, every step ---------------------------------------------------

// The dam break (a column 0.25 wide, 0.5 high on the left wall, 32^2, 8 a cell) onto a static box
// on the floor (0.15 wide, 0.2 high, at x = 0.55): 400 steps (0.5 s: the surge hits the box,
// climbs it and spills over). After every step no particle's centre is inside the box by its
// own distance (the push-out leaves them kPushMargin cells out; the pressure of rho_obstacle
// keeps most of them off before that).
TEST(LiquidPhysics, NoParticleInsideAStaticBoxAnyStep) {
  const std::vector<Obstacle> shapes = {box(0.55, 0.1, 0.075, 0.1)};
  Flow r(obstacles::Fluid::Liquid,
        liquidScene("[[shape]]\nkind = \"box\"\nx = 0.125\ny = 0.25\nwidth = 0.25\nheight = 0.5\n", shapes), {});
  ASSERT_TRUE(r.hasPass("push out"));
  checkNoneInsideEveryStep(r, shapes, 400, "static box");
  std::printf("[   INFO   ] static box: t = %.3f s, %zu particles, stat particles_inside %g\n", r.time(), r.liquid().particles().size(),
              r.stat("particles_inside"));
  EXPECT_EQ(r.stat("particles_inside"), 0);
  // The surge did reach it: particles beyond the box (x > 0.65) or on top of it.
  const Points x = r.liquid().particles().positions();
  EXPECT_GT(((x.col(0) > 0.45f) && (x.col(1) > 0.2f)).count() + (x.col(0) > 0.65f).count(), 20) << "the liquid never met the box";
}

// A box (0.1 x 0.2) on a linear path through a pool 0.3 deep, 16 domain/s each way (travel 0.4 in
// 0.025 s), 32^2, 200 steps (about 0.1 s: two round trips). The auto step takes the obstacle's
// speed into the advective limit, dt = safety dx / max(max|u|, obstacle speed, c) with c =
// sqrt(k / rho0) = 14 domain/s, so no obstacle can move several cells a step: the most it can is
// `safety` cells, and with safety = 1 (the limit itself, which chapter 05's hard cases run) and a
// box faster than sound, the box moves a whole cell a step: as fast as the dt limit allows. That
// is measured here from the path over each step's dt (printed) and must be above 0.75 cells (the
// limit binds) and not above 1 (the limit holds). A push-out skipped for moving shapes, or taken
// where the box was at the step's start rather than its end, leaves the particles the box swept
// over inside it.
TEST(LiquidPhysics, NoParticleInsideAFastMovingBoxAnyStep) {
  const std::vector<Obstacle> shapes = {onPath(box(0.3, 0.15, 0.05, 0.1), 0.4, 0, 0.05)};
  Flow r(obstacles::Fluid::Liquid, liquidScene(pool(0.3), shapes), {"safety=1"});
  const double cells = checkNoneInsideEveryStep(r, shapes, 200, "fast box");
  std::printf("[   INFO   ] fast box at %.2f domain/s: t = %.3f s, the box moved up to %.3f cells a step\n", shapes[0].speed(), r.time(), cells);
  EXPECT_GT(cells, 0.75) << "the box is not fast for its steps";
  EXPECT_LE(cells, 1 + 1e-3) << "the dt limit does not take the obstacle's speed";
}

// A wall two cells thick (half width one cell, 1/32) and 0.3 high standing in a pool 0.35 deep,
// swept across the tank and back at 16 domain/s (travel 0.6 in 0.0375 s), 32^2, 160 steps (0.12 s,
// one and a half round trips) at the
// default safety 0.5: half a cell a step, the thinnest obstacle the field resolves at the
// fastest the default step lets it go. A push-out that moves a particle the wrong way through
// a thin wall, or not far enough, leaves it inside.
TEST(LiquidPhysics, NoParticleInsideAThinFastWallAnyStep) {
  const std::vector<Obstacle> shapes = {onPath(box(0.2, 0.2, 1.0 / 32, 0.15), 0.6, 0, 0.075)};
  Flow r(obstacles::Fluid::Liquid, liquidScene(pool(0.35), shapes), {});
  const double cells = checkNoneInsideEveryStep(r, shapes, 160, "thin wall");
  std::printf("[   INFO   ] thin wall at %.2f domain/s: t = %.3f s, up to %.3f cells a step\n", shapes[0].speed(), r.time(), cells);
  EXPECT_GT(cells, 0.4) << "the wall is not fast for its steps";
  EXPECT_LE(cells, 0.5 + 1e-3) << "the dt limit does not take the obstacle's speed";
}

// ---- the liquid: rest stays at rest, mass kept, the paddle pushes ----------------------------------

// A pool 0.3 deep at rest with a box on the floor (0.2 wide, 0.12 high), 32^2, 4 particles a
// cell: the seeded particles inside the box are removed (none is inside before the first step);
// the rest settle round it. k = 50 (c = sqrt(k / rho0) = 7 domain/s: half chapter 05's, so half
// the steps). After 1 s, over the next 0.25 s (every 5th step; measured values printed, this
// code's in brackets):
//  - the grid's velocity where the liquid is (splat weight above half a particle's peak) below
//    0.1 sqrt(g H), chapter 05's bound for its settled pool: a gravity wave a cell high moves the
//    liquid at about (dx / H) sqrt(g H) = 0.1 sqrt(g H) [0.047];
//  - the particles' kinetic energy per unit mass, sum 1/2 |u_p|^2 / N, below 1/2 (0.1 sqrt(g H))^2
//    = 0.0147: a FLIP particle keeps a noise of its own, this bounds its mean [0.0042];
//  - the liquid's mean height within 4 % of the exact one for a level pool of depth H round the
//    box, (H^2 / 2 - A_box y_box) / (H - A_box) = 0.1578 (the hydrostatic squeeze lowers it by
//    about g H / (2 c^2) of H / 2 at most, 3 % here) [-1.7 %];
//  - the particles within a cell of the box's surface (this file's distance) within 25 % of what
//    the rest density puts there: the cell-wide layer round its top and sides, 0.44 + pi dx / 2
//    long (15.6 cells), at particles_per_cell [61.8 against 62.6].
// Without rho_obstacle in the forces the splat next to the box misses the share of each disk
// the box cuts off, the pressure there is low and the liquid is drawn onto the box (measured:
// 145 particles in that layer, the mean height 10 % low), as a pool without rho_walls is drawn
// into the floor (chapter 05).
TEST(LiquidPhysics, LiquidAtRestWithABoxOnTheFloorSettlesAndStays) {
  const double H = 0.3, g = 9.81, scale = std::sqrt(g * H);
  const Obstacle b = box(0.5, 0.06, 0.1, 0.06);
  Flow r(obstacles::Fluid::Liquid, liquidScene(pool(H), {b}), {"particles_per_cell=4", "k=50"});
  const long n = long(r.liquid().particles().size());
  const double dx = r.dx(), ppc = r.params.number("particles_per_cell");
  EXPECT_EQ(particlesInside(r.liquid().particles().positions(), {b}, 0, dx).count, 0) << "seeded particles inside the box";
  while (r.time() < 1.0) r.step();
  double energy = 0, gridSpeed = 0, height = 0, layer = 0;
  long samples = 0;
  while (r.time() < 1.25) {
    r.step();
    if (r.liquid().steps() % 5) continue;
    ++samples;
    energy = std::max(energy, kineticEnergyPerMass(r.liquid().particles().velocities()) / double(n));
    const auto grid = r.liquid().readGrid();
    for (Eigen::Index j = 0; j < grid.weight.rows(); ++j)
      for (Eigen::Index i = 0; i < grid.weight.cols(); ++i)
        if (grid.weight(j, i) > 0.5f) gridSpeed = std::max(gridSpeed, std::hypot(double(grid.u(j, i)), double(grid.v(j, i))));
    const Points x = r.liquid().particles().positions();
    height += x.col(1).cast<double>().mean();
    for (Eigen::Index p = 0; p < x.rows(); ++p) layer += b.phi(x(p, 0), x(p, 1), r.time()) < dx;
  }
  ASSERT_GT(samples, 10);
  height /= double(samples), layer /= double(samples);
  const double boxArea = 4 * b.halfWidth * b.halfHeight;
  const double exactHeight = (H * H / 2 - boxArea * b.y) / (H - boxArea);
  const double layerCells = (2 * b.halfWidth + 4 * b.halfHeight) / dx + kPi / 2;
  std::printf("[   INFO   ] pool at rest with a box on the floor (%ld particles), over [1, 1.25] s: grid speed up to %.3g sqrt(gH), kinetic "
              "energy per particle up to %.3g, mean height %.5f (level pool %.5f, %+.2f %%), within a cell of the box %.1f particles "
              "(rest density %.1f)\n",
              n, gridSpeed / scale, energy, height, exactHeight, 100 * (height / exactHeight - 1), layer, layerCells * ppc);
  EXPECT_LT(gridSpeed, 0.1 * scale) << "the liquid round the box does not settle";
  EXPECT_LT(energy, 0.5 * std::pow(0.1 * scale, 2)) << "the liquid's particles round the box do not settle";
  EXPECT_NEAR(height, exactHeight, 0.04 * exactHeight) << "the settled liquid is not level round the box";
  EXPECT_NEAR(layer, layerCells * ppc, 0.25 * layerCells * ppc) << "the liquid next to the box is not at its rest density";
}

// A drop (disk of radius 0.12 at (0.5, 0.72), 32^2) falling onto a static circle (radius 0.1 at
// (0.5, 0.4)), 0.3 s: it lands, splits round the circle and runs down its sides. The particle count
// is kept exactly (the seeding removed those inside; none is removed after); the splatted mass
// is the particles' mass, N dx^2 / particles_per_cell, within 1 % while no particle is within the
// kernel's 3 cells of a box wall (chapter 05's test: the lattice's quadrature error, measured
// 1e-4 there), since the splat does not know the obstacle, and the mass splatted more than the
// kernel's radius inside the circle (phi < -3 dx, where no particle's kernel reaches from
// outside) stays zero: no liquid is lost into the obstacle.
TEST(LiquidPhysics, LiquidMassIsNotLostToAnObstacle) {
  const std::vector<Obstacle> shapes = {circle(0.5, 0.4, 0.1)};
  Flow r(obstacles::Fluid::Liquid, liquidScene("[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.72\nradius = 0.12\n", shapes), {});
  const size_t n0 = r.liquid().particles().size();
  const double dx = r.dx();
  const double expected = double(n0) * dx * dx / r.params.number("particles_per_cell");
  double worst = 0, deepMass = 0;
  int checked = 0;
  while (r.time() < 0.3) {
    r.step();
    ASSERT_EQ(r.liquid().particles().size(), n0);
    const Points x = r.liquid().particles().positions();
    if ((x.col(1) < float(4 * dx)).any() || (x.col(0) < float(4 * dx)).any() || (x.col(0) > float(1 - 4 * dx)).any()) break;
    const Grid rho = r.liquid().readGrid().density;
    worst = std::max(worst, std::abs(rho.cast<double>().sum() * dx * dx / expected - 1));
    for (Eigen::Index j = 0; j < rho.rows(); ++j)
      for (Eigen::Index i = 0; i < rho.cols(); ++i)
        if (phiOf(shapes, (i + 0.5) * dx, (j + 0.5) * dx, r.time()) < -3 * dx) deepMass = std::max(deepMass, double(rho(j, i)));
    ++checked;
  }
  std::printf("[   INFO   ] drop onto a circle: %zu particles, %d steps checked to t = %.3f s, grid mass within %.3g of N dx^2 / ppc, "
              "largest density deep inside %.3g\n",
              n0, checked, r.time(), worst, deepMass);
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst, 0.01) << "the grid's mass is not the particles' mass";
  EXPECT_LT(deepMass, 1e-6) << "liquid splatted deep inside the obstacle";
}

// A paddle (a box 0.06 x 0.3) on a linear path through a pool 0.3 deep at rest, 0.8 domain/s
// (travel 0.4 in half a period of 1 s), 32^2, 0.3 s: the liquid's kinetic energy rises from zero
// (at least that of a tenth of the particles moving at the paddle's speed), and the particles
// within two cells ahead of its front face (those it pushes) move with it: their mean u at least
// half the paddle's speed, the liquid behind it slower.
TEST(LiquidPhysics, AMovingPaddlePushesTheLiquid) {
  const Obstacle paddle = onPath(box(0.25, 0.15, 0.03, 0.15), 0.4, 0, 1.0);
  Flow r(obstacles::Fluid::Liquid, liquidScene(pool(0.3), {paddle}), {});
  const double e0 = kineticEnergyPerMass(r.liquid().particles().velocities());
  while (r.time() < 0.3) r.step();
  const Points x = r.liquid().particles().positions(), u = r.liquid().particles().velocities();
  double cx, cy, pu, pv;
  paddle.centreAt(r.time(), cx, cy), paddle.velocityAt(r.time(), pu, pv);
  const double dx = r.dx(), front = cx + paddle.halfWidth;
  double ahead = 0;
  long count = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p)
    if (x(p, 0) > front && x(p, 0) < front + 2 * dx && x(p, 1) < 0.25) ahead += u(p, 0), ++count;
  ASSERT_GT(count, 10) << "no liquid ahead of the paddle";
  ahead /= double(count);
  const double e = kineticEnergyPerMass(u);
  std::printf("[   INFO   ] paddle at %.2f domain/s, t = %.3f s: kinetic energy per mass %.3g -> %.3g; %ld particles ahead of it at mean u %.3g\n",
              pu, r.time(), e0, e, count, ahead);
  EXPECT_LT(e0, 1e-12);
  EXPECT_GT(e, 0.1 * double(x.rows()) * 0.5 * pu * pu) << "the paddle did not set the liquid moving";
  EXPECT_GT(ahead, 0.5 * pu) << "the liquid ahead of the paddle does not move with it";
}
