// Chapter 07's GPU obstacle field and boundary passes (obstacle_field.cpp, shaders/07_obstacles/)
// against their CPU twins (obstacles_cpu.h): the field of every kind of shape and of the algebra
// in both gradient modes, moving shapes at two times, the jump flood, the smoke's and the
// liquid's boundary on a random state, the push-out of scattered particles, the drag, and what is
// drawn and allocated. The twins are judged against independent answers in twin_test.cpp; here
// each GPU pass is given the GPU's own input (its downloaded field), so that one pass's rounding
// does not hide in the next. Suites are named Field* (ctest -L ch07 -R Field).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gl/field.h"
#include "gl/particles.h"
#include "gl/pass.h"
#include "obstacle_field.h"
#include "obstacles_cpu.h"
#include "support/gl_environment.h"

using namespace obstacles;

namespace {

// Tolerances (float on both sides, the same operations in the same order): phi and the densities
// to a few float steps of their size; the analytic gradient, a unit vector, likewise; the fd
// gradient divides phi's rounding by 2 dx.
constexpr float kPhiTol = 2e-6f;
constexpr float kGradTol = 2e-5f;
constexpr float kFdGradTol = 2e-4f;

// |a - b| relative to max(1, |b|): metaballs' phi grows large near a ball's centre.
float maxRelDiff(const Grid& a, const Grid& b) { return ((a - b).abs() / b.abs().max(1.0f)).maxCoeff(); }

Shape circle(float x, float y, float r) {
  Shape s;
  s.kind = Kind::Circle, s.x = x, s.y = y, s.radius = r;
  return s;
}
Shape box(float x, float y, float hx, float hy, float angle) {
  Shape s;
  s.kind = Kind::Box, s.x = x, s.y = y, s.halfWidth = hx, s.halfHeight = hy, s.angle = angle;
  return s;
}
Shape capsule(float x, float y, float length, float r, float angle) {
  Shape s;
  s.kind = Kind::Capsule, s.x = x, s.y = y, s.length = length, s.radius = r, s.angle = angle;
  return s;
}
Shape metaballs(float x, float y) {
  Shape s;
  s.kind = Kind::Metaballs, s.x = x, s.y = y, s.angle = 20, s.threshold = 1.2f;
  s.balls = {{-0.1f, 0, 0.08f}, {0.08f, 0.03f, 0.06f}, {0.0f, -0.09f, 0.05f}};
  return s;
}
Shape terrain() {
  Shape s;
  s.kind = Kind::Terrain;
  s.heights = {0.2f, 0.15f, 0.3f, 0.1f, 0.25f, 0.22f, 0.05f};
  return s;
}
// A disc and a bar, solid, at the cell centres of n x n (exactDistance as readObstacles makes it).
Grid maskGrid(int n) {
  Grid m = Grid::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = (i + 0.5f) / n, y = (j + 0.5f) / n;
      const bool disc = std::hypot(x - 0.35f, y - 0.6f) < 0.17f;
      const bool bar = x > 0.55f && x < 0.9f && y > 0.2f && y < 0.3f + 0.3f * (x - 0.55f);
      m(j, i) = disc || bar ? 1.0f : 0.0f;
    }
  return m;
}
Shape mask(int n) {
  Shape s;
  s.kind = Kind::Mask;
  s.mask = maskGrid(n);
  s.maskDistance = exactDistance(s.mask);
  return s;
}
Shape subtract(Shape s) {
  s.operation = Operation::Subtract;
  return s;
}

struct Scene {
  std::string name;
  std::vector<Shape> shapes;
};

std::vector<Scene> scenes(int n) {
  return {{"circle", {circle(0.4f, 0.55f, 0.17f)}},
          {"box_rotated", {box(0.5f, 0.45f, 0.22f, 0.09f, 30)}},
          {"capsule", {capsule(0.55f, 0.5f, 0.3f, 0.08f, -40)}},
          {"metaballs", {metaballs(0.5f, 0.5f)}},
          {"terrain", {terrain()}},
          {"mask", {mask(n)}},
          {"union", {circle(0.3f, 0.3f, 0.12f), box(0.6f, 0.6f, 0.15f, 0.1f, 15), capsule(0.7f, 0.25f, 0.2f, 0.05f, 80)}},
          {"subtraction", {box(0.5f, 0.5f, 0.3f, 0.2f, 0), subtract(circle(0.6f, 0.55f, 0.15f))}}};
}

sf::gl::ShaderLibrary shaders() { return sf::gl::ShaderLibrary::reference(); }

void expectFieldsMatch(const Field& gpu, const Field& cpu, GradientMode mode, const std::string& what) {
  const float gradTol = mode == GradientMode::Analytic ? kGradTol : kFdGradTol;
  EXPECT_LE(maxRelDiff(gpu.phi, cpu.phi), kPhiTol) << what << ": phi";
  EXPECT_LE(maxRelDiff(gpu.gradX, cpu.gradX), gradTol) << what << ": d phi/dx";
  EXPECT_LE(maxRelDiff(gpu.gradY, cpu.gradY), gradTol) << what << ": d phi/dy";
  EXPECT_LE(maxRelDiff(gpu.density, cpu.density), kPhiTol * 100) << what << ": rho_obstacle";  // rho0 / (2 l dx) times phi's error
  EXPECT_LE(maxRelDiff(gpu.velocity.u, cpu.velocity.u), kPhiTol) << what << ": u_o";
  EXPECT_LE(maxRelDiff(gpu.velocity.v, cpu.velocity.v), kPhiTol) << what << ": v_o";
}

constexpr float kRho0 = 1.3f, kRadiusCells = 1.5f;

}  // namespace

sf::gl::Context& gl() { return sf::test::context(); }

// ---- the field --------------------------------------------------------------------------------

TEST(FieldPass, EveryKindAndTheAlgebraMatchTheTwinInBothGradientModes) {
  gl();
  const int n = 48;
  for (const Scene& s : scenes(n))
    for (GradientMode mode : {GradientMode::Analytic, GradientMode::FiniteDifference}) {
      ObstacleField field(shaders(), s.shapes, n, mode, kRho0, kRadiusCells);
      field.update(0);
      const std::string what = s.name + (mode == GradientMode::Analytic ? " analytic" : " fd");
      // the twin sees the shapes as the GPU has them (a mask with the jump flood's distance)
      expectFieldsMatch(field.download(), obstacleField(field.shapes(), n, 0, mode, kRho0, kRadiusCells), mode, what);
      // and the field has obstacle and fluid in it, so the comparison is not of empty grids
      const Field f = field.download();
      EXPECT_LT(f.phi.minCoeff(), 0) << what;
      EXPECT_GT(f.phi.maxCoeff(), 0) << what;
    }
}

TEST(FieldPass, MovingShapesMatchTheTwinAtTwoTimesAndOnlyTheyGetAVelocityField) {
  gl();
  const int n = 32;
  Shape sliding = box(0.3f, 0.4f, 0.08f, 0.12f, 10);
  sliding.path = Path::Linear, sliding.travelX = 0.4f, sliding.travelY = 0.1f, sliding.period = 2;
  Shape circling = circle(0.6f, 0.6f, 0.1f);
  circling.path = Path::Circular, circling.pathRadius = 0.15f, circling.period = 1.5f;
  const std::vector<Shape> shapes = {sliding, circling, terrain()};
  for (GradientMode mode : {GradientMode::Analytic, GradientMode::FiniteDifference}) {
    ObstacleField field(shaders(), shapes, n, mode, kRho0, kRadiusCells);
    ASSERT_TRUE(field.moves());
    ASSERT_NE(field.velocity(), nullptr);
    for (double t : {0.3, 1.35}) {
      field.update(t);
      const Field cpu = obstacleField(shapes, n, t, mode, kRho0, kRadiusCells);
      expectFieldsMatch(field.download(), cpu, mode, "t = " + std::to_string(t));
      EXPECT_GT(cpu.velocity.u.abs().maxCoeff(), 0.1f);  // the shapes do move
    }
    EXPECT_NEAR(field.fastestSpeed(), std::max(std::hypot(0.4f, 0.1f), float(2 * M_PI * 0.15 / 1.5)), 1e-5);
  }
  ObstacleField still(shaders(), {circle(0.5f, 0.5f, 0.2f)}, n, GradientMode::Analytic, kRho0, kRadiusCells);
  EXPECT_FALSE(still.moves());
  EXPECT_EQ(still.velocity(), nullptr);
  still.update(0);
  EXPECT_EQ(still.download().velocity.u.abs().maxCoeff(), 0);
}

TEST(FieldPass, IsDrawnOnlyWhenSomethingMoved) {
  gl();
  const int n = 32;
  ObstacleField still(shaders(), {circle(0.5f, 0.5f, 0.2f)}, n, GradientMode::FiniteDifference, kRho0, kRadiusCells);
  long before = sf::gl::drawCount();
  still.update(0);
  EXPECT_EQ(sf::gl::drawCount() - before, 2);  // "obstacle field" and "obstacle gradient"
  before = sf::gl::drawCount();
  still.update(0.1);
  still.update(0.2);
  EXPECT_EQ(sf::gl::drawCount() - before, 0) << "a still obstacle is drawn once";

  Shape sliding = circle(0.3f, 0.5f, 0.1f);
  sliding.path = Path::Linear, sliding.travelX = 0.3f;
  ObstacleField moving(shaders(), {sliding}, n, GradientMode::Analytic, kRho0, kRadiusCells);
  moving.update(0.1);
  before = sf::gl::drawCount();
  moving.update(0.1);
  EXPECT_EQ(sf::gl::drawCount() - before, 0) << "the same time again: nothing moved";
  moving.update(0.2);
  EXPECT_EQ(sf::gl::drawCount() - before, 1) << "a new time: the field pass";
}

TEST(FieldPass, AllocatesOnlyWhatTheShapesNeed) {
  gl();
  const int n = 32;
  auto named = [](const std::string& name) {
    int count = 0;
    for (const auto& f : sf::gl::liveFields()) count += f.name == name;
    return count;
  };
  const size_t oneField = size_t(n) * n * 4 * sizeof(float);
  {
    ObstacleField analytic(shaders(), {circle(0.5f, 0.5f, 0.2f)}, n, GradientMode::Analytic, kRho0, kRadiusCells);
    EXPECT_EQ(named("obstacle"), 1);
    EXPECT_EQ(named("obstacle velocity") + named("mask distance") + named("jump flood seeds"), 0);
    EXPECT_EQ(analytic.textureBytes(), oneField);
  }
  {
    Shape dragged = circle(0.5f, 0.5f, 0.2f);
    dragged.drag = true;
    ObstacleField fd(shaders(), {dragged, mask(n)}, n, GradientMode::FiniteDifference, kRho0, kRadiusCells);
    EXPECT_EQ(named("obstacle"), 2);  // the field and phi for its differences
    EXPECT_EQ(named("obstacle velocity"), 1);
    EXPECT_EQ(named("mask distance"), 1);
    EXPECT_EQ(named("jump flood seeds"), 0) << "the flood's seeds are freed once it has run";
    EXPECT_EQ(fd.textureBytes(), 2 * oneField + oneField / 2 + oneField / 4);
  }
  EXPECT_EQ(named("obstacle"), 0);
}

// ---- the mask's jump flood ----------------------------------------------------------------------

TEST(FieldJumpFlood, EqualsTheTwinsFlood) {
  gl();
  for (int n : {48, 64}) {  // 48: steps 24, 12, 6, 3, 1
    const Shape m = mask(n);
    ObstacleField field(shaders(), {m}, n, GradientMode::Analytic, kRho0, kRadiusCells);
    EXPECT_EQ(field.maskDistance().size(), 0) << "built, the field has not flooded yet: that is the pass \"mask distance\"";
    const long before = sf::gl::drawCount();
    ASSERT_TRUE(field.updateMaskDistance()) << "the first call floods";
    EXPECT_EQ(sf::gl::drawCount() - before, long(jumpFloodSteps(n).size()) + 2) << "seeds, a draw a round, phi";
    const long after = sf::gl::drawCount();
    EXPECT_FALSE(field.updateMaskDistance()) << "the mask has not changed: nothing owed";
    EXPECT_EQ(sf::gl::drawCount(), after) << "a second call drew";
    const Grid cpu = jumpFloodDistance(m.mask);
    ASSERT_EQ(field.maskDistance().rows(), n);
    EXPECT_LE((field.maskDistance() - cpu).abs().maxCoeff(), 1e-6f) << n;
    // Against the exact transform (brute force): with the twin's two extra rounds (JFA+2) the
    // flood finds the nearest cell everywhere on this mask at 48^2 and 64^2 (without them, a few
    // cells 30 away were 1.5 cells off at 64^2).
    EXPECT_LE((field.maskDistance() - exactDistance(m.mask)).abs().maxCoeff(), 1e-6f) << n;
  }
  // A mask with no solid cell: +2 everywhere (obstacles_cpu.h), on both sides.
  Shape empty = mask(32);
  empty.mask.setZero();
  ObstacleField field(shaders(), {empty, circle(0.5f, 0.5f, 0.1f)}, 32, GradientMode::Analytic, kRho0, kRadiusCells);
  field.update(0);  // the flood, then the field
  EXPECT_EQ((field.maskDistance() - jumpFloodDistance(empty.mask)).abs().maxCoeff(), 0);
}

// ---- the boundary passes ------------------------------------------------------------------------

namespace {

// Shapes for the boundary and push-out tests: still, or moving (a path) so that u_o is not zero.
std::vector<Shape> boundaryShapes(bool moving) {
  Shape a = circle(0.35f, 0.4f, 0.14f);
  Shape b = box(0.7f, 0.6f, 0.12f, 0.07f, 25);
  if (moving) {
    a.path = Path::Circular, a.pathRadius = 0.05f, a.period = 0.7f;
    b.path = Path::Linear, b.travelX = -0.2f, b.travelY = 0.15f, b.period = 1.1f;
  }
  return {a, b, metaballs(0.45f, 0.75f)};
}

Grid randomGrid(int n, std::mt19937& rng, float lo, float hi) {
  std::uniform_real_distribution<float> d(lo, hi);
  Grid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g(j, i) = d(rng);
  return g;
}

}  // namespace

TEST(FieldBoundary, SmokeAndLiquidMatchTheirTwinsOnARandomState) {
  gl();
  const int n = 40;
  std::mt19937 rng(7);
  for (bool moving : {false, true})
    for (GradientMode mode : {GradientMode::Analytic, GradientMode::FiniteDifference}) {
      const std::string what = std::string(moving ? "moving" : "still") + (mode == GradientMode::Analytic ? " analytic" : " fd");
      ObstacleField field(shaders(), boundaryShapes(moving), n, mode, kRho0, kRadiusCells);
      field.update(0.4);
      const Field f = field.download();
      const Grid u = randomGrid(n, rng, -2, 2), v = randomGrid(n, rng, -2, 2), rho = randomGrid(n, rng, 0, 3), w = randomGrid(n, rng, 0, 1);

      // smoke: chapter 03's state (u, v, rho, 0)
      sf::gl::PingPong state({n, n, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "state"});
      state.read().upload(std::vector<const Grid*>{&u, &v, &rho, &w});
      field.smokeBoundary(state, 0.8f);
      Velocity cu{u, v};
      Grid crho = rho;
      smokeBoundary(cu, crho, f, 0.8f);
      EXPECT_LE((state.read().downloadChannel(0) - cu.u).abs().maxCoeff(), 1e-5f) << what;
      EXPECT_LE((state.read().downloadChannel(1) - cu.v).abs().maxCoeff(), 1e-5f) << what;
      EXPECT_EQ((state.read().downloadChannel(2) - crho).abs().maxCoeff(), 0) << what;
      EXPECT_EQ((state.read().downloadChannel(3) - w).abs().maxCoeff(), 0) << what << ": the fourth channel is kept";
      // the pass did something: inside cells and band cells changed
      EXPECT_GT((cu.u - u).abs().maxCoeff(), 0.1f) << what;
      EXPECT_GT((crho - rho).abs().maxCoeff(), 0.1f) << what;

      // liquid: u^{n+1} (RG)
      sf::gl::PingPong velocity({n, n, 1, 2, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "velocity"});
      velocity.read().upload(std::vector<const Grid*>{&u, &v});
      field.liquidBoundary(velocity);
      Velocity lu{u, v};
      liquidBoundary(lu, f);
      EXPECT_LE((velocity.read().downloadChannel(0) - lu.u).abs().maxCoeff(), 1e-5f) << what;
      EXPECT_LE((velocity.read().downloadChannel(1) - lu.v).abs().maxCoeff(), 1e-5f) << what;
    }
}

// ---- the push-out -------------------------------------------------------------------------------

namespace {

// Particles scattered over the box, many of them inside the shapes, with velocities in [-2, 2].
void scatter(int count, unsigned seed, Points* x, Points* u) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> where(0.0f, 1.0f), speed(-2.0f, 2.0f);
  x->resize(count, 2);
  u->resize(count, 2);
  for (int k = 0; k < count; ++k) (*x)(k, 0) = where(rng), (*x)(k, 1) = where(rng), (*u)(k, 0) = speed(rng), (*u)(k, 1) = speed(rng);
}

}  // namespace

TEST(FieldPushOut, MatchesTheTwinForCircleThinBoxAndMetaballs) {
  gl();
  const int n = 32;
  Shape thin = box(0.6f, 0.3f, 0.2f, 1.0f / n, 35);  // a wall 2 cells thick
  Shape moving = circle(0.3f, 0.6f, 0.12f);
  moving.path = Path::Linear, moving.travelX = 0.3f, moving.period = 0.5f;  // 1.2 domain/s
  const std::vector<std::vector<Shape>> cases = {{circle(0.4f, 0.5f, 0.2f)}, {thin}, {metaballs(0.5f, 0.55f)}, {moving, thin}};
  for (size_t c = 0; c < cases.size(); ++c)
    for (bool flagged : {true, false}) {
      const std::string what = "case " + std::to_string(c) + (flagged ? " with pushed" : " without");
      ObstacleField field(shaders(), cases[c], n, GradientMode::FiniteDifference, kRho0, kRadiusCells);
      field.update(0.15);
      Points x, u;
      scatter(3000, 11 + unsigned(c), &x, &u);
      sf::gl::ParticleSpec spec{4096, 2, {}, "particles"};
      if (flagged) spec.attributes = {{"pushed", 1}, {"age", 1}};
      sf::gl::ParticleSet particles(spec);
      Points age = Points::Constant(x.rows(), 1, 3.5f), stale = Points::Constant(x.rows(), 1, 7.0f);
      if (flagged)
        particles.upload(x, u, {&stale, &age});
      else
        particles.upload(x, u);
      field.pushOut(particles);

      Points cx = x, cu = u;
      const int moved = pushOut(cx, cu, field.shapes(), 0.15, n);
      ASSERT_GT(moved, 50) << what << ": enough particles started inside";
      const Points gx = particles.positions(), gu = particles.velocities();
      EXPECT_LE((gx - cx).abs().maxCoeff(), 1e-5f) << what;
      EXPECT_LE((gu - cu).abs().maxCoeff(), 1e-4f) << what;
      // exact distances: one Newton step reaches the margin; near a metaball's centre the
      // estimate takes up to kPushIterations steps (obstacles_cpu.h)
      EXPECT_EQ(particlesInside(gx, field.shapes(), 0.15), 0) << what;
      if (!flagged) continue;
      // pushed: 1 exactly for the particles the twin moved (those that started within the margin)
      const Points pushed = particles.download(2);
      int flags = 0, wrong = 0;
      for (int k = 0; k < x.rows(); ++k) {
        const bool start = sampleObstacles(field.shapes(), {x(k, 0), x(k, 1)}, 0.15).d.phi < kPushMargin / n;
        flags += pushed(k, 0) == 1.0f;
        wrong += pushed(k, 0) != (start ? 1.0f : 0.0f);
      }
      EXPECT_EQ(flags, moved) << what;
      EXPECT_EQ(wrong, 0) << what;
      EXPECT_EQ((particles.download(3) - age).abs().maxCoeff(), 0) << what << ": the other attributes are kept";
    }
}

TEST(FieldPushOut, RefusesAPushedAttributeThatIsNotTheFirst) {
  gl();
  ObstacleField field(shaders(), {circle(0.5f, 0.5f, 0.2f)}, 32, GradientMode::Analytic, kRho0, kRadiusCells);
  sf::gl::ParticleSet particles({16, 2, {{"age", 1}, {"pushed", 1}}, "particles"});
  Points x = Points::Constant(4, 2, 0.5f), u = Points::Zero(4, 2);
  particles.upload(x, u);
  EXPECT_THROW(field.pushOut(particles), std::logic_error);
}

// ---- the drag -----------------------------------------------------------------------------------

TEST(FieldDrag, MovesTheNearestDraggableShapeClampsItsVelocityAndStopsIt) {
  gl();
  const int n = 32;
  Shape left = circle(0.25f, 0.5f, 0.08f), right = circle(0.7f, 0.5f, 0.08f), fixed = circle(0.5f, 0.2f, 0.08f);
  left.drag = right.drag = true;
  ObstacleField field(shaders(), {left, right, fixed}, n, GradientMode::Analytic, kRho0, kRadiusCells);
  ASSERT_TRUE(field.moves());
  field.update(0);
  const double dt = 0.01;
  // near the right one (0.1 from its surface), a slow motion: velocity = motion / dt
  ASSERT_TRUE(field.drag(0.7f, 0.68f, 0.005f, -0.002f, dt, 2.0f, 0.15f));
  EXPECT_FLOAT_EQ(positionAt(field.shapes()[1], 0).x, 0.705f);
  EXPECT_FLOAT_EQ(positionAt(field.shapes()[1], 0).y, 0.498f);
  EXPECT_FLOAT_EQ(positionAt(field.shapes()[0], 0).x, 0.25f) << "only the nearest moves";
  EXPECT_NEAR(velocityAt(field.shapes()[1], 0).x, 0.5f, 1e-5);
  EXPECT_NEAR(velocityAt(field.shapes()[1], 0).y, -0.2f, 1e-5);
  // the field follows: the GPU at the dragged place and velocity, as the twin has them
  long before = sf::gl::drawCount();
  field.update(0);
  EXPECT_EQ(sf::gl::drawCount() - before, 1);
  expectFieldsMatch(field.download(), obstacleField(field.shapes(), n, 0, GradientMode::Analytic, kRho0, kRadiusCells),
                    GradientMode::Analytic, "dragged");
  EXPECT_NEAR(field.download().velocity.u(16, 22), 0.5f, 1e-5) << "inside the dragged circle";
  // a fast motion on the left one: its velocity is clamped to the limit, along the motion
  ASSERT_TRUE(field.drag(0.25f, 0.5f, 0.06f, 0.08f, dt, 2.0f, 0.15f));
  const Vec2 v = velocityAt(field.shapes()[0], 0);
  EXPECT_NEAR(std::hypot(v.x, v.y), 2.0f, 1e-5);
  EXPECT_NEAR(v.x / v.y, 0.75f, 1e-5);
  EXPECT_FLOAT_EQ(positionAt(field.shapes()[0], 0).x, 0.31f);
  EXPECT_NEAR(field.fastestSpeed(), 2.0f, 1e-5);
  // out of reach of every draggable shape (the fixed one does not count)
  EXPECT_FALSE(field.drag(0.5f, 0.2f, 0.01f, 0, dt, 2.0f, 0.05f));
  EXPECT_FALSE(field.drag(0.5f, 0.9f, 0.01f, 0, dt, 2.0f, 0.1f));
  // after the step the dragged shapes stop where they are, and the field is made again
  field.update(0);
  field.endStep();
  EXPECT_EQ(field.fastestSpeed(), 0);
  EXPECT_FLOAT_EQ(positionAt(field.shapes()[0], 0).x, 0.31f);
  before = sf::gl::drawCount();
  field.update(0);
  EXPECT_EQ(sf::gl::drawCount() - before, 1);
  EXPECT_EQ(field.download().velocity.u.abs().maxCoeff(), 0);
}
