// Chapter 07's shapes and CPU twins (obstacles_cpu.cpp) against answers that do not come from
// their code: each shape's distance to its boundary sampled densely here (or its formula
// written another way), the metaball's error against the circle it is for one ball, paths
// against finite differences in time, the transforms on masks whose distance is known, the
// scene reader's messages, and what the boundary passes and the push-out must leave (no
// relative normal velocity, every particle outside). No OpenGL: field_test.cpp judges the GPU
// against these. Suites are named Twin* so that `ctest -L ch07 -R Twin` runs them alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "app/errors.h"
#include "app/files.h"
#include "obstacles_cpu.h"
#include "support/run_command.h"

using namespace obstacles;

namespace {

constexpr double kPi = 3.141592653589793;

sf::app::Scene sceneOf(const std::string& text) { return sf::app::Scene::load(sf::test::scratchFile("scene.toml", text)); }

// The message of the UsageError that reading `text` throws ("" if none).
std::string usageError(const std::string& text, int n = 32) {
  try {
    readObstacles(sceneOf(text), n);
  } catch (const sf::app::UsageError& e) {
    return e.what();
  }
  return "";
}

// Points of the boundary, closely spaced, and the distance from p to the nearest one.
using Outline = std::vector<Vec2>;
void addSegment(Outline& out, Vec2 a, Vec2 b, int count) {
  for (int k = 0; k <= count; ++k) {
    const double s = double(k) / count;
    out.push_back({float(a.x + s * (b.x - a.x)), float(a.y + s * (b.y - a.y))});
  }
}
void addArc(Outline& out, Vec2 c, double r, double from, double to, int count) {
  for (int k = 0; k <= count; ++k) {
    const double a = from + (to - from) * k / count;
    out.push_back({float(c.x + r * std::cos(a)), float(c.y + r * std::sin(a))});
  }
}
double nearest(const Outline& outline, Vec2 p) {
  double best = 1e9;
  for (Vec2 q : outline) best = std::min(best, std::hypot(double(p.x) - q.x, double(p.y) - q.y));
  return best;
}

// Domain point -> the frame of a shape at (cx, cy) turned by `degrees`, in double.
Vec2 toLocal(Vec2 p, double cx, double cy, double degrees) {
  const double a = degrees * kPi / 180, x = p.x - cx, y = p.y - cy;
  return {float(std::cos(a) * x + std::sin(a) * y), float(-std::sin(a) * x + std::cos(a) * y)};
}
Vec2 toDomain(Vec2 q, double cx, double cy, double degrees) {
  const double a = degrees * kPi / 180;
  return {float(cx + std::cos(a) * q.x - std::sin(a) * q.y), float(cy + std::sin(a) * q.x + std::cos(a) * q.y)};
}

// Checks phi at the cell centres of a `cells`^2 grid against +-the distance to `outline`,
// the sign from `inside`; returns the largest error.
double worstError(const Shape& s, const Outline& outline, const std::function<bool(Vec2)>& inside, int cells = 32) {
  double worst = 0;
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const Vec2 p = {(i + 0.5f) / cells, (j + 0.5f) / cells};
      const double want = (inside(p) ? -1 : 1) * nearest(outline, p);
      worst = std::max(worst, std::abs(shapeDistance(s, p, 0).phi - want));
    }
  return worst;
}

Shape circle(float x, float y, float r) {
  Shape s;
  s.kind = Kind::Circle, s.x = x, s.y = y, s.radius = r;
  return s;
}
Shape box(float x, float y, float hx, float hy, float angle = 0) {
  Shape s;
  s.kind = Kind::Box, s.x = x, s.y = y, s.halfWidth = hx, s.halfHeight = hy, s.angle = angle;
  return s;
}
Shape metaballs(std::vector<Ball> balls, float threshold = 1, float x = 0.5f, float y = 0.5f) {
  Shape s;
  s.kind = Kind::Metaballs, s.x = x, s.y = y, s.balls = std::move(balls), s.threshold = threshold;
  return s;
}

}  // namespace

// ---- the shapes against their exact distances ---------------------------------------------------

TEST(TwinShapes, CircleIsItsFormula) {
  const Shape s = circle(0.3f, 0.6f, 0.12f);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const Vec2 p = {(i + 0.5f) / 32, (j + 0.5f) / 32};
      const double r = std::hypot(p.x - 0.3, p.y - 0.6);
      const Distance d = shapeDistance(s, p, 0);
      EXPECT_NEAR(d.phi, r - 0.12, 1e-6);
      EXPECT_NEAR(d.gradient.x, (p.x - 0.3) / r, 1e-5);
      EXPECT_NEAR(d.gradient.y, (p.y - 0.6) / r, 1e-5);
    }
}

TEST(TwinShapes, RotatedBoxIsTheDistanceToItsOutline) {
  const double cx = 0.45, cy = 0.55, hx = 0.2, hy = 0.08, angle = 30;
  const Shape s = box(cx, cy, hx, hy, angle);
  Outline outline;
  const Vec2 corners[4] = {{float(-hx), float(-hy)}, {float(hx), float(-hy)}, {float(hx), float(hy)}, {float(-hx), float(hy)}};
  for (int k = 0; k < 4; ++k)
    addSegment(outline, toDomain(corners[k], cx, cy, angle), toDomain(corners[(k + 1) % 4], cx, cy, angle), 1000);
  auto inside = [&](Vec2 p) {
    const Vec2 q = toLocal(p, cx, cy, angle);
    return std::abs(q.x) < hx && std::abs(q.y) < hy;
  };
  // outline points 4e-4 apart: the nearest is within 2e-4 of the true distance
  EXPECT_LT(worstError(s, outline, inside), 2.5e-4);
  // a box turned a quarter is the box with its sides swapped
  const Shape turned = box(0.5f, 0.5f, 0.1f, 0.25f, 90), swapped = box(0.5f, 0.5f, 0.25f, 0.1f);
  for (Vec2 p : {Vec2{0.9f, 0.8f}, Vec2{0.55f, 0.45f}, Vec2{0.1f, 0.52f}})
    EXPECT_NEAR(shapeDistance(turned, p, 0).phi, shapeDistance(swapped, p, 0).phi, 1e-6);
}

TEST(TwinShapes, BoxCornerIsTheDistanceToTheCorner) {
  // beyond both faces the nearest point is the corner, not a face
  const Distance d = boxDistance({0.3f, 0.4f}, 0.1f, 0.1f);
  EXPECT_NEAR(d.phi, std::hypot(0.2, 0.3), 1e-6);
  EXPECT_NEAR(d.gradient.x, 0.2 / std::hypot(0.2, 0.3), 1e-6);
  EXPECT_NEAR(d.gradient.y, 0.3 / std::hypot(0.2, 0.3), 1e-6);
  // inside, the nearest face, and its outward normal
  const Distance in = boxDistance({-0.07f, 0.02f}, 0.1f, 0.2f);
  EXPECT_NEAR(in.phi, -0.03, 1e-6);
  EXPECT_EQ(in.gradient.x, -1.0f);
  EXPECT_EQ(in.gradient.y, 0.0f);
}

TEST(TwinShapes, RotatedCapsuleIsTheDistanceToItsOutline) {
  const double cx = 0.5, cy = 0.4, length = 0.3, r = 0.07, angle = -40;
  Shape s;
  s.kind = Kind::Capsule, s.x = cx, s.y = cy, s.length = length, s.radius = r, s.angle = angle;
  Outline outline;
  const float h = float(length / 2);
  addSegment(outline, toDomain({-h, float(r)}, cx, cy, angle), toDomain({h, float(r)}, cx, cy, angle), 1000);
  addSegment(outline, toDomain({-h, float(-r)}, cx, cy, angle), toDomain({h, float(-r)}, cx, cy, angle), 1000);
  const Vec2 right = toDomain({h, 0}, cx, cy, angle), left = toDomain({-h, 0}, cx, cy, angle);
  const double a = angle * kPi / 180;
  addArc(outline, right, r, a - kPi / 2, a + kPi / 2, 1000);
  addArc(outline, left, r, a + kPi / 2, a + 3 * kPi / 2, 1000);
  auto inside = [&](Vec2 p) {  // the rectangle between the ends, or one of the two end disks
    const Vec2 q = toLocal(p, cx, cy, angle);
    return (std::abs(q.x) < h && std::abs(q.y) < r) || std::hypot(q.x - h, q.y) < r || std::hypot(q.x + h, q.y) < r;
  };
  EXPECT_LT(worstError(s, outline, inside), 2.5e-4);
}

TEST(TwinShapes, TerrainIsTheDistanceToItsPolyline) {
  Shape s;
  s.kind = Kind::Terrain, s.heights = {0.2f, 0.35f, 0.1f, 0.3f, 0.25f};
  Outline outline;
  const int m = int(s.heights.size());
  for (int k = 0; k + 1 < m; ++k)
    addSegment(outline, {float(k) / (m - 1), s.heights[k]}, {float(k + 1) / (m - 1), s.heights[k + 1]}, 1000);
  auto inside = [&](Vec2 p) {  // below the line through the heights either side of x
    const double x = p.x * (m - 1);
    const int k = std::min(int(x), m - 2);
    return p.y < s.heights[k] * (k + 1 - x) + s.heights[k + 1] * (x - k);
  };
  EXPECT_LT(worstError(s, outline, inside), 2.5e-4);
  // on a flat stretch, straight above and below: the height difference, normal up
  Shape flat;
  flat.kind = Kind::Terrain, flat.heights = {0.3f, 0.3f};
  const Distance below = shapeDistance(flat, {0.4f, 0.1f}, 0), above = shapeDistance(flat, {0.6f, 0.7f}, 0);
  EXPECT_NEAR(below.phi, -0.2, 1e-6);
  EXPECT_NEAR(above.phi, 0.4, 1e-6);
  EXPECT_NEAR(below.gradient.y, 1, 1e-6);
  EXPECT_NEAR(above.gradient.y, 1, 1e-6);
}

TEST(TwinShapes, OneMetaballIsItsCircleToSecondOrder) {
  // f = r^2 / d^2, so phi = (1 - f) / |f'| = d (d^2 - r^2) / (2 r^2) = e + e^2 (d + 2r) / (2 r^2)
  // for d = r + e: the circle's distance e to first order, within 1.7 e^2 / r for |e| < 0.3 r.
  const float r = 0.1f;
  const Shape s = metaballs({{0, 0, r}});
  for (double e = -0.3 * r; e <= 0.3 * r; e += 0.01 * r)
    for (double a : {0.3, 2.0, 4.4}) {
      const Vec2 p = {float(0.5 + (r + e) * std::cos(a)), float(0.5 + (r + e) * std::sin(a))};
      const Distance d = shapeDistance(s, p, 0);
      EXPECT_NEAR(d.phi, e, 1.7 * e * e / r + 1e-6) << "e = " << e;
      EXPECT_NEAR(d.gradient.x, std::cos(a), 1e-4);
      EXPECT_NEAR(d.gradient.y, std::sin(a), 1e-4);
    }
  // the threshold scales the radius: f = T at d = r / sqrt(T)
  EXPECT_NEAR(shapeDistance(metaballs({{0, 0, r}}, 4), {0.5f + r / 2, 0.5f}, 0).phi, 0, 1e-6);
}

TEST(TwinShapes, TwoMetaballsHaveTheSignOfTheirBlendAndItsDistanceNearTheSurface) {
  const std::vector<Ball> balls = {{-0.08f, 0, 0.07f}, {0.08f, 0.02f, 0.06f}};
  const Shape s = metaballs(balls);
  auto f = [&](double x, double y) {
    double sum = 0;
    for (const Ball& b : balls) sum += b.r * b.r / ((x - 0.5 - b.dx) * (x - 0.5 - b.dx) + (y - 0.5 - b.dy) * (y - 0.5 - b.dy));
    return sum;
  };
  // the surface f = 1 by bisection along rays from the blob's middle (it is star-shaped from there)
  Outline contour;
  for (int k = 0; k < 4000; ++k) {
    const double a = 2 * kPi * k / 4000, c = std::cos(a), sn = std::sin(a);
    double in = 0, out = 0.3;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (in + out);
      (f(0.5 + mid * c, 0.5 + mid * sn) >= 1 ? in : out) = mid;
    }
    contour.push_back({float(0.5 + in * c), float(0.5 + in * sn)});
  }
  int near = 0;
  double worst = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const Vec2 p = {0.25f + (i + 0.5f) / 128, 0.25f + (j + 0.5f) / 128};
      const double phi = shapeDistance(s, p, 0).phi;
      ASSERT_EQ(phi < 0, f(p.x, p.y) >= 1) << "at (" << p.x << ", " << p.y << ")";
      const double d = nearest(contour, p);
      if (d < 0.01) {  // within a sixth of a ball's radius of the surface
        ++near;
        worst = std::max(worst, (std::abs(std::abs(phi) - d) - 2e-4) / d);
      }
    }
  EXPECT_GT(near, 100);
  // the estimate's error, relative to the distance, less the contour's sampling (points 2e-4 apart)
  EXPECT_LT(worst, 0.25);
}

TEST(TwinShapes, UnionAndSubtractionTakeTheRightShapeAndItsVelocity) {
  Shape a = circle(0.4f, 0.5f, 0.15f), b = circle(0.62f, 0.5f, 0.15f);
  b.path = Path::Linear, b.travelX = 0.2f, b.period = 2;  // b moves at 0.2 domain/s to the right at t = 0
  const std::vector<Shape> both = {a, b};
  auto phiA = [](Vec2 p) { return std::hypot(p.x - 0.4, p.y - 0.5) - 0.15; };
  auto phiB = [](Vec2 p) { return std::hypot(p.x - 0.62, p.y - 0.5) - 0.15; };
  for (Vec2 p : {Vec2{0.3f, 0.5f}, Vec2{0.75f, 0.52f}, Vec2{0.5f, 0.9f}, Vec2{0.51f, 0.5f}}) {
    const Sample s = sampleObstacles(both, p, 0);
    EXPECT_NEAR(s.d.phi, std::min(phiA(p), phiB(p)), 1e-6);
    EXPECT_NEAR(s.velocity.x, phiB(p) < phiA(p) ? 0.2 : 0.0, 1e-6) << "the velocity of the nearer shape";
  }
  // a box with a circle carved out of it: inside the hole it is fluid, r - |p - c| from the hole
  Shape hole = circle(0.5f, 0.5f, 0.1f);
  hole.operation = Operation::Subtract;
  const std::vector<Shape> carved = {box(0.5f, 0.5f, 0.3f, 0.2f), hole};
  const Sample middle = sampleObstacles(carved, {0.53f, 0.5f}, 0);
  EXPECT_NEAR(middle.d.phi, 0.1 - 0.03, 1e-6);
  EXPECT_NEAR(middle.d.gradient.x, -1, 1e-5) << "into the fluid: towards the hole's centre";
  const Sample solid = sampleObstacles(carved, {0.5f, 0.35f}, 0);  // in the box, beyond the hole
  EXPECT_NEAR(solid.d.phi, -0.05, 1e-6) << "the box's face is nearer than the hole";
  EXPECT_NEAR(sampleObstacles(carved, {0.9f, 0.5f}, 0).d.phi, 0.1, 1e-6) << "outside the box";
  // a subtraction listed first carves nothing
  const std::vector<Shape> backwards = {hole, box(0.5f, 0.5f, 0.3f, 0.2f)};
  EXPECT_LT(sampleObstacles(backwards, {0.5f, 0.5f}, 0).d.phi, 0);
  EXPECT_GT(sampleObstacles({}, {0.5f, 0.5f}, 0).d.phi, 10) << "no obstacles: far from everything";
}

// ---- the scene ----------------------------------------------------------------------------------

TEST(TwinScene, ReadsEveryKindAndItsKeys) {
  const std::string dir = sf::test::scratchDir();
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < 4; ++y)  // bottom-up: the bottom row black (solid), the rest white
    for (int x = 0; x < 4; ++x) {
      const std::uint8_t grey = y == 0 ? 0 : 255;
      rgba.insert(rgba.end(), {grey, grey, grey, 255});
    }
  sf::app::writePng(dir + "/floor.png", 4, 4, rgba);
  sf::test::writeText(dir + "/scene.toml", R"(fluid = "liquid"
[[obstacle]]
kind = "circle"
x = 0.3
y = 0.7
radius = 0.1
path = "circular"
path_radius = 0.05
period = 3
[[obstacle]]
kind = "box"
x = 0.6
y = 0.4
angle = 15
half_width = 0.1
half_height = 0.02
operation = "subtract"
path = "linear"
travel = [0.2, -0.1]
period = 2
drag = true
[[obstacle]]
kind = "capsule"
length = 0.2
radius = 0.03
[[obstacle]]
kind = "metaballs"
balls = [[0.0, 0.0, 0.05], [0.05, 0.01, 0.04]]
threshold = 1.5
[[obstacle]]
kind = "terrain"
heights = [0.1, 0.2, 0.15]
[[obstacle]]
kind = "mask"
image = "floor.png"
)");
  const std::vector<Shape> s = readObstacles(sf::app::Scene::load(dir + "/scene.toml"), 8);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0].kind, Kind::Circle);
  EXPECT_FLOAT_EQ(s[0].x, 0.3f);
  EXPECT_FLOAT_EQ(s[0].radius, 0.1f);
  EXPECT_EQ(s[0].path, Path::Circular);
  EXPECT_FLOAT_EQ(s[0].pathRadius, 0.05f);
  EXPECT_FLOAT_EQ(s[0].period, 3);
  EXPECT_EQ(s[1].kind, Kind::Box);
  EXPECT_EQ(s[1].operation, Operation::Subtract);
  EXPECT_FLOAT_EQ(s[1].angle, 15);
  EXPECT_FLOAT_EQ(s[1].halfHeight, 0.02f);
  EXPECT_EQ(s[1].path, Path::Linear);
  EXPECT_FLOAT_EQ(s[1].travelY, -0.1f);
  EXPECT_TRUE(s[1].drag);
  EXPECT_FALSE(s[0].drag);
  EXPECT_EQ(s[2].operation, Operation::Union);
  EXPECT_FLOAT_EQ(s[2].length, 0.2f);
  ASSERT_EQ(s[3].balls.size(), 2u);
  EXPECT_FLOAT_EQ(s[3].balls[1].dx, 0.05f);
  EXPECT_FLOAT_EQ(s[3].balls[1].r, 0.04f);
  EXPECT_FLOAT_EQ(s[3].threshold, 1.5f);
  EXPECT_EQ(s[4].heights, (std::vector<float>{0.1f, 0.2f, 0.15f}));
  // the image stretched over the 8 x 8 cells: its bottom pixel row is the two bottom cell rows
  ASSERT_EQ(s[5].mask.rows(), 8);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) EXPECT_EQ(s[5].mask(j, i), j < 2 ? 1.0f : 0.0f) << i << ", " << j;
  // and its distance: the cell row just above is half a cell from the floor
  EXPECT_NEAR(s[5].maskDistance(2, 3), 0.5 / 8, 1e-6);
  EXPECT_NEAR(s[5].maskDistance(0, 3), -1.5 / 8, 1e-6);
  EXPECT_TRUE(readObstacles(sceneOf("fluid = \"smoke\"\n"), 8).empty()) << "no [[obstacle]]: none";
}

TEST(TwinScene, BadInputSaysWhatAndWhere) {
  std::string e = usageError("[[obstacle]]\nkind = \"star\"\n");
  EXPECT_NE(e.find("scene.toml:2:"), std::string::npos) << e;
  for (const std::string& k : kindNames()) EXPECT_NE(e.find(k), std::string::npos) << "lists the kinds: " << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\nradius = -0.1\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("radius"), std::string::npos) << e;
  e = usageError("[[obstacle]]\nkind = \"box\"\nhalf_width = 0.1\nradius = 0.1\n");
  EXPECT_NE(e.find("scene.toml:4:"), std::string::npos) << "a key another kind reads: " << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\nradus = 0.1\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("'radius'"), std::string::npos) << "the nearest key: " << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\ntravel = [0.1, 0]\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << "travel without a linear path: " << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\npath = \"zigzag\"\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\npath = \"linear\"\nperiod = 0\n");
  EXPECT_NE(e.find("scene.toml:4:"), std::string::npos) << e;
  e = usageError("[[obstacle]]\nkind = \"metaballs\"\nballs = [[0, 0, 0.1], [0.1, 0, -0.02]]\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("r must be above zero"), std::string::npos) << e;
  e = usageError("[[obstacle]]\nkind = \"terrain\"\nheights = [0.2]\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 2"), std::string::npos) << e;
  e = usageError("[[obstacle]]\nkind = \"circle\"\noperation = \"intersect\"\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  // nine shapes: the ninth is refused
  std::string nine;
  for (int k = 0; k < 9; ++k) nine += "[[obstacle]]\nkind = \"circle\"\n";
  e = usageError(nine);
  EXPECT_NE(e.find("scene.toml:17:"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 8"), std::string::npos) << e;
  std::string eight;
  for (int k = 0; k < 8; ++k) eight += "[[obstacle]]\nkind = \"circle\"\n";
  EXPECT_EQ(usageError(eight), "") << "eight are fine";
  // more balls than the GPU holds, in all
  std::string balls = "[[obstacle]]\nkind = \"metaballs\"\nballs = [";
  for (int k = 0; k < 9; ++k) balls += std::string(k ? ", " : "") + "[0, 0, 0.01]";
  balls += "]\n";
  e = usageError(balls + balls);
  EXPECT_NE(e.find("at most 16 balls"), std::string::npos) << e;
  EXPECT_EQ(usageError(balls), "") << "nine are fine";
  // and more heights, in all: 40 + 30 > 64
  auto terrain = [](int count) {
    std::string t = "[[obstacle]]\nkind = \"terrain\"\nheights = [";
    for (int k = 0; k < count; ++k) t += std::string(k ? ", " : "") + "0.1";
    return t + "]\n";
  };
  e = usageError(terrain(40) + terrain(30));
  EXPECT_NE(e.find("scene.toml:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 64 heights"), std::string::npos) << e;
  EXPECT_EQ(usageError(terrain(40) + terrain(24)), "") << "64 are fine";
}

TEST(TwinScene, AMaskMustBeAReadablePngThatStaysPut) {
  std::string e = usageError("[[obstacle]]\nkind = \"mask\"\nimage = \"nowhere.png\"\n");
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("nowhere.png"), std::string::npos) << "names the path: " << e;
  const std::string dir = sf::test::scratchDir();
  sf::test::writeText(dir + "/text.png", "this is not a picture\n");
  sf::test::writeText(dir + "/scene.toml", "[[obstacle]]\nkind = \"mask\"\nimage = \"text.png\"\n");
  e.clear();
  try {
    readObstacles(sf::app::Scene::load(dir + "/scene.toml"), 16);
  } catch (const sf::app::UsageError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("scene.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find(dir + "/text.png"), std::string::npos) << "names the path, beside the scene: " << e;
  EXPECT_NE(e.find("not a PNG"), std::string::npos) << e;
  sf::app::writePng(dir + "/ok.png", 1, 1, {0, 0, 0, 255});
  sf::test::writeText(dir + "/moving.toml", "[[obstacle]]\nkind = \"mask\"\nimage = \"ok.png\"\ndrag = true\n");
  e.clear();
  try {
    readObstacles(sf::app::Scene::load(dir + "/moving.toml"), 16);
  } catch (const sf::app::UsageError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("moving.toml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("does not move"), std::string::npos) << e;
  const std::string mask = "[[obstacle]]\nkind = \"mask\"\nimage = \"ok.png\"\n";
  sf::test::writeText(dir + "/two.toml", mask + mask);
  e.clear();
  try {
    readObstacles(sf::app::Scene::load(dir + "/two.toml"), 16);
  } catch (const sf::app::UsageError& x) {
    e = x.what();
  }
  EXPECT_NE(e.find("two.toml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("one mask"), std::string::npos) << e;
}

TEST(TwinScene, ObstaclesCoveringTheDomainAreRefused) {
  try {
    checkNotCovering({box(0.5f, 0.5f, 0.6f, 0.6f)}, 16);
    FAIL() << "no error";
  } catch (const sf::app::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("the obstacles cover the whole domain"), std::string::npos) << e.what();
  }
  // one cell centre left (the corner cell's, at 1/32 from the walls) is enough
  EXPECT_NO_THROW(checkNotCovering({box(0.5f, 0.5f, 0.6f, 0.6f), [] {
                                      Shape hole = circle(1 / 32.0f, 1 / 32.0f, 0.01f);
                                      hole.operation = Operation::Subtract;
                                      return hole;
                                    }()},
                                   16));
}

// ---- the gradient ------------------------------------------------------------------------------

namespace {

// The largest |fd - analytic| over the cells whose stencil lies more than 0.05 into the fluid:
// away from the kinks (a distance's medial axis lies inside) and from the corners, where the
// level sets curve at 1 / distance; there they curve at most 20. Not the domain's edge cells
// (one-sided there).
double fdError(const std::vector<Shape>& shapes, int n) {
  const Field fd = obstacleField(shapes, n, 0, GradientMode::FiniteDifference, 1, 2);
  const Field exact = obstacleField(shapes, n, 0, GradientMode::Analytic, 1, 2);
  double worst = 0;
  for (int j = 1; j + 1 < n; ++j)
    for (int i = 1; i + 1 < n; ++i)
      if (std::min({exact.phi(j, i - 1), exact.phi(j, i + 1), exact.phi(j - 1, i), exact.phi(j + 1, i)}) > 0.05f)
        worst = std::max({worst, std::abs(double(fd.gradX(j, i)) - exact.gradX(j, i)),
                          std::abs(double(fd.gradY(j, i)) - exact.gradY(j, i))});
  return worst;
}

}  // namespace

Shape capsule(float x, float y, float length, float r, float angle) {
  Shape s;
  s.kind = Kind::Capsule, s.x = x, s.y = y, s.length = length, s.radius = r, s.angle = angle;
  return s;
}

TEST(TwinGradient, AnalyticIsUnitWhereTheDistanceIsExact) {
  Shape terrain;
  terrain.kind = Kind::Terrain, terrain.heights = {0.1f, 0.2f, 0.05f};
  const std::vector<Shape> shapes = {circle(0.3f, 0.7f, 0.1f), box(0.7f, 0.6f, 0.1f, 0.05f, 20),
                                     capsule(0.4f, 0.4f, 0.2f, 0.04f, -30), terrain};
  const Field f = obstacleField(shapes, 64, 0, GradientMode::Analytic, 1, 2);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) ASSERT_NEAR(std::hypot(f.gradX(j, i), f.gradY(j, i)), 1, 1e-5) << i << ", " << j;
}

TEST(TwinGradient, FiniteDifferencesConvergeToTheAnalyticGradient) {
  // Measured (n = 64, 128, 256): circle 6.5e-4, 1.8e-4, 4.8e-5 (second order: the centred
  // difference of a smooth distance); the box turned 25 degrees 0.043, 0.027, 0.011 and the
  // capsule 0.013, 0.0095, 0.0045 (first order: their distance is only C1 where a face's
  // region meets a corner's, its curvature jumping from 0 to 1 / distance).
  const std::vector<Shape> round = {circle(0.5f, 0.5f, 0.2f)};
  const std::vector<Shape> turnedBox = {box(0.5f, 0.5f, 0.2f, 0.1f, 25)};
  const std::vector<Shape> turnedCapsule = {capsule(0.5f, 0.5f, 0.3f, 0.08f, 60)};
  EXPECT_LT(fdError(round, 64), 1e-3);
  EXPECT_LT(fdError(round, 128) / fdError(round, 64), 0.3) << "second order: a quarter per doubling";
  for (const auto& shapes : {turnedBox, turnedCapsule}) {
    EXPECT_LT(fdError(shapes, 64), 0.06);
    EXPECT_LT(fdError(shapes, 256) / fdError(shapes, 64), 0.5) << "first order: a quarter over two doublings";
  }
}

// ---- the field ----------------------------------------------------------------------------------

TEST(TwinField, ObstacleDensityIsHalfAtTheSurfaceWholeARadiusInAndGrowsDeeper) {
  const float dx = 1.0f / 32, l = 1.5f;  // a splat radius of 1.5 cells
  EXPECT_NEAR(obstacleDensity(0, 2, l, dx), 1, 1e-6);
  EXPECT_NEAR(obstacleDensity(-l * dx, 2, l, dx), 2, 1e-6);
  EXPECT_NEAR(obstacleDensity(-3 * l * dx, 2, l, dx), 4, 1e-5);
  EXPECT_NEAR(obstacleDensity(0.5f * l * dx, 2, l, dx), 0.5, 1e-6);
  EXPECT_EQ(obstacleDensity(l * dx, 2, l, dx), 0);
  EXPECT_EQ(obstacleDensity(3 * l * dx, 2, l, dx), 0) << "none in the fluid beyond a radius";
}

TEST(TwinField, HoldsTheSamplesAtTheCellCentres) {
  Shape moving = circle(0.3f, 0.4f, 0.12f);
  moving.path = Path::Circular, moving.pathRadius = 0.1f, moving.period = 4;
  const std::vector<Shape> shapes = {moving, box(0.75f, 0.6f, 0.1f, 0.2f)};
  const int n = 32;
  const double t = 1.3;
  const Field f = obstacleField(shapes, n, t, GradientMode::Analytic, 1.5f, 2);
  const double a = 2 * kPi * t / 4, cx = 0.3 + 0.1 * std::cos(a), cy = 0.4 + 0.1 * std::sin(a);
  const double speed = 2 * kPi * 0.1 / 4;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double toCircle = std::hypot(x - cx, y - cy) - 0.12;
      const double toBox = boxDistance({float(x - 0.75), float(y - 0.6)}, 0.1f, 0.2f).phi;
      ASSERT_NEAR(f.phi(j, i), std::min(toCircle, toBox), 1e-6);
      EXPECT_NEAR(f.density(j, i), std::max(0.0, 1.5 * (2.0 / n - f.phi(j, i)) / (2 * 2.0 / n)), 1e-5);
      const bool circles = toCircle < toBox;
      EXPECT_NEAR(f.velocity.u(j, i), circles ? -speed * std::sin(a) : 0, 1e-6);
      EXPECT_NEAR(f.velocity.v(j, i), circles ? speed * std::cos(a) : 0, 1e-6);
    }
}

TEST(TwinField, FiniteDifferencesAreOneSidedAtTheDomainsEdge) {
  // The top face of a huge box turned 20 degrees crosses the domain: phi = n . (p - c) - h is
  // linear there, so every difference, edge cells included, is n = (-sin 20, cos 20).
  const Shape plane = box(0.5f, -10, 100, 10.4f, 20);
  const Field f = obstacleField({plane}, 16, 0, GradientMode::FiniteDifference, 1, 2);
  const double a = 20 * kPi / 180;
  int inside = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      ASSERT_NEAR(f.gradX(j, i), -std::sin(a), 2e-4) << i << ", " << j;
      ASSERT_NEAR(f.gradY(j, i), std::cos(a), 2e-4) << i << ", " << j;
      inside += f.phi(j, i) < 0;
    }
  EXPECT_GT(inside, 0) << "the face crosses the domain";
  EXPECT_LT(inside, 16 * 16);
}

// ---- motion -------------------------------------------------------------------------------------

TEST(TwinMotion, LinearIsATriangleWaveAndCircularGoesAnticlockwise) {
  Shape line = circle(0.2f, 0.3f, 0.05f);
  line.path = Path::Linear, line.travelX = 0.4f, line.travelY = 0.2f, line.period = 2;
  auto near = [](Vec2 a, double x, double y) { return std::hypot(a.x - x, a.y - y) < 1e-6; };
  EXPECT_TRUE(near(positionAt(line, 0), 0.2, 0.3));
  EXPECT_TRUE(near(positionAt(line, 0.5), 0.4, 0.4)) << "half way out at a quarter period";
  EXPECT_TRUE(near(positionAt(line, 1), 0.6, 0.5)) << "there at half the period";
  EXPECT_TRUE(near(positionAt(line, 1.5), 0.4, 0.4));
  EXPECT_TRUE(near(positionAt(line, 2), 0.2, 0.3)) << "back at the period";
  EXPECT_TRUE(near(positionAt(line, 4.5), 0.4, 0.4)) << "and again";
  Shape round = circle(0.5f, 0.5f, 0.05f);
  round.path = Path::Circular, round.pathRadius = 0.2f, round.period = 4;
  EXPECT_TRUE(near(positionAt(round, 0), 0.7, 0.5)) << "starts at angle 0";
  EXPECT_TRUE(near(positionAt(round, 1), 0.5, 0.7)) << "a quarter turn anticlockwise: up";
  EXPECT_TRUE(near(positionAt(round, 2), 0.3, 0.5));
  // the velocity is the position's derivative (away from the linear path's turns)
  for (const Shape& s : {line, round})
    for (double t : {0.2, 0.7, 1.3, 1.9, 3.1}) {
      const double h = 1e-3;
      const Vec2 a = positionAt(s, t - h), b = positionAt(s, t + h), v = velocityAt(s, t);
      EXPECT_NEAR(v.x, (b.x - a.x) / (2 * h), 1e-3) << t;
      EXPECT_NEAR(v.y, (b.y - a.y) / (2 * h), 1e-3) << t;
    }
  // a drag adds its offset and its velocity; a shape without a path stays
  Shape dragged = round;
  dragged.dragX = 0.05f, dragged.dragY = -0.1f, dragged.dragU = 0.3f, dragged.dragV = 0.4f;
  EXPECT_TRUE(near(positionAt(dragged, 1), 0.55, 0.6));
  EXPECT_NEAR(velocityAt(dragged, 1).x, velocityAt(round, 1).x + 0.3, 1e-6);
  EXPECT_NEAR(velocityAt(dragged, 1).y, velocityAt(round, 1).y + 0.4, 1e-6);
  EXPECT_TRUE(near(positionAt(circle(0.1f, 0.2f, 0.05f), 7), 0.1, 0.2));
  EXPECT_TRUE(near(velocityAt(circle(0.1f, 0.2f, 0.05f), 7), 0, 0));
  // a moving shape's distance moves with it
  EXPECT_NEAR(shapeDistance(round, {0.5f, 0.7f}, 1).phi, -0.05, 1e-6);
}

// ---- the mask's transforms ------------------------------------------------------------------------

namespace {

Grid discs(int n) {  // three overlapping and separate discs and a thin bar, in cells
  Grid m = Grid::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      if (std::hypot(x - 0.3, y - 0.3) < 0.15 || std::hypot(x - 0.42, y - 0.4) < 0.1 || std::hypot(x - 0.75, y - 0.7) < 0.08 ||
          (std::abs(x - 0.6) < 0.02 && y > 0.1 && y < 0.5))
        m(j, i) = 1;
    }
  return m;
}

}  // namespace

TEST(TwinTransform, ExactDistanceKnowsASingleCellAndAHalfPlane) {
  const int n = 16;
  const float dx = 1.0f / n;
  Grid one = Grid::Zero(n, n);
  one(5, 9) = 1;
  const Grid d = exactDistance(one);
  EXPECT_NEAR(d(5, 9), -0.5 * dx, 1e-7) << "half a cell to its fluid neighbour's centre";
  EXPECT_NEAR(d(5, 10), 0.5 * dx, 1e-7);
  EXPECT_NEAR(d(9, 12), (5 - 0.5) * dx, 1e-6) << "a 3-4-5 triangle away";
  EXPECT_NEAR(d(0, 0), (std::hypot(9, 5) - 0.5) * dx, 1e-6);
  // solid left of x = 6 cells: phi is the signed distance to that line, on both sides
  Grid half = Grid::Zero(n, n);
  half.leftCols(6) = 1;
  const Grid h = exactDistance(half);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) ASSERT_NEAR(h(j, i), (i + 0.5 - 6) * dx, 1e-6) << i << ", " << j;
  EXPECT_EQ(exactDistance(Grid::Zero(4, 4))(2, 1), 2) << "no solid: farther than the domain";
  EXPECT_EQ(exactDistance(Grid::Ones(4, 4))(2, 1), -2);
  // and the jump flood finds these exactly
  EXPECT_TRUE(jumpFloodDistance(one).isApprox(d, 1e-6f));
  EXPECT_TRUE(jumpFloodDistance(half).isApprox(h, 1e-6f));
}

TEST(TwinTransform, JumpFloodHasTheSignEverywhereAndIsNearlyExact) {
  // Measured: 0 cells off at n = 48 and 64, 1 cell off by 0.04 cells at n = 96 (without JFA+2's
  // two rounds: up to 0.53 cells off).
  EXPECT_EQ(jumpFloodSteps(64), (std::vector<int>{32, 16, 8, 4, 2, 1, 2, 1}));
  EXPECT_EQ(jumpFloodSteps(48), (std::vector<int>{24, 12, 6, 3, 2, 1, 2, 1}));
  for (int n : {48, 64, 96}) {
    const Grid mask = discs(n);
    const Grid exact = exactDistance(mask), flood = jumpFloodDistance(mask);
    int off = 0;
    double worst = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(flood(j, i) < 0, mask(j, i) > 0.5f) << i << ", " << j;
        worst = std::max(worst, std::abs(double(flood(j, i) - exact(j, i))) * n);  // in cells
        off += flood(j, i) != exact(j, i);
      }
    EXPECT_LT(worst, 0.1) << "n = " << n << ": " << off << " cells off";
    EXPECT_LE(off, 5) << "n = " << n;
  }
}

// ---- the boundary passes ------------------------------------------------------------------------

TEST(TwinBoundary, BoundaryVelocityZeroesTheRelativeNormalPartOnly) {
  const Vec2 n = {0.6f, 0.8f}, tangent = {-0.8f, 0.6f};
  const Vec2 u = {1.5f, -0.7f}, uo = {0.3f, 0.2f};
  const Vec2 w = boundaryVelocity(u, uo, n);
  EXPECT_NEAR((w.x - uo.x) * n.x + (w.y - uo.y) * n.y, 0, 1e-6) << "no flow through the wall, relative to it";
  EXPECT_NEAR(w.x * tangent.x + w.y * tangent.y, u.x * tangent.x + u.y * tangent.y, 1e-6) << "free slip";
  // still fluid against a wall moving along n: carried with it
  const Vec2 pushed = boundaryVelocity({0, 0}, {0.5f, 0}, {1, 0});
  EXPECT_NEAR(pushed.x, 0.5, 1e-7);
  EXPECT_NEAR(pushed.y, 0, 1e-7);
}

TEST(TwinBoundary, SmokeAndLiquidTreatInsideBandAndRestApart) {
  const int n = 32;
  const float dx = 1.0f / n;
  Shape c = circle(0.5f, 0.45f, 0.2f);
  c.path = Path::Linear, c.travelX = 0.1f, c.period = 1;  // moving at 0.2 domain/s to the right
  const Field f = obstacleField({c}, n, 0.1, GradientMode::FiniteDifference, 1, 2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> any(-1, 1);
  Velocity u{Grid(n, n), Grid(n, n)};
  Grid rho(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) u.u(j, i) = any(rng), u.v(j, i) = any(rng), rho(j, i) = 0.5f + 0.3f * any(rng);
  Velocity smoke = u, liquid = u;
  Grid smokeRho = rho;
  smokeBoundary(smoke, smokeRho, f, 1.25f);
  liquidBoundary(liquid, f);
  const double cx = 0.5 + 0.02, cy = 0.45;  // at t = 0.1 it has travelled 0.02
  int inside = 0, band = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, phi = std::hypot(x - cx, y - cy) - 0.2;
      for (const Velocity* w : {&smoke, &liquid}) {
        if (phi < 0) {
          EXPECT_NEAR(w->u(j, i), 0.2, 1e-6);
          EXPECT_NEAR(w->v(j, i), 0, 1e-6);
        } else if (phi < dx) {
          const Vec2 g = {f.gradX(j, i), f.gradY(j, i)};
          const float len = std::hypot(g.x, g.y);
          const Vec2 nn = {g.x / len, g.y / len};
          EXPECT_NEAR((w->u(j, i) - 0.2) * nn.x + w->v(j, i) * nn.y, 0, 1e-5);
          EXPECT_NEAR(-w->u(j, i) * nn.y + w->v(j, i) * nn.x, -u.u(j, i) * nn.y + u.v(j, i) * nn.x, 1e-5) << "tangent kept";
        } else {
          EXPECT_EQ(w->u(j, i), u.u(j, i));
          EXPECT_EQ(w->v(j, i), u.v(j, i));
        }
      }
      EXPECT_EQ(smokeRho(j, i), phi < 0 ? 1.25f : rho(j, i)) << "rho0 inside, the density kept elsewhere";
      inside += phi < 0, band += phi >= 0 && phi < dx;
    }
  EXPECT_GT(inside, 100);
  EXPECT_GT(band, 20);
}

// ---- the push-out -------------------------------------------------------------------------------

namespace {

// Particles uniform in [0.05, 0.95]^2 with velocities in [-1, 1]^2.
void scatter(int count, Points& x, Points& u, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> at(0.05f, 0.95f), any(-1, 1);
  x.resize(count, 2), u.resize(count, 2);
  for (int k = 0; k < count; ++k) x(k, 0) = at(rng), x(k, 1) = at(rng), u(k, 0) = any(rng), u(k, 1) = any(rng);
}

}  // namespace

TEST(TwinPushOut, EveryParticleEndsOutsideWithNoInwardVelocity) {
  const int n = 32;
  const float dx = 1.0f / n, margin = kPushMargin * dx;
  Shape moving = box(0.5f, 0.5f, 0.2f, 0.12f, 20);
  moving.dragU = 0.5f, moving.dragV = -0.25f;
  Shape thin = box(0.5f, 0.5f, 0.3f, dx, -10);  // two cells thick
  thin.path = Path::Circular, thin.pathRadius = 0.05f, thin.period = 1;
  const std::vector<std::vector<Shape>> scenes = {{circle(0.45f, 0.55f, 0.2f)}, {moving}, {thin},
                                                  {metaballs({{-0.1f, 0, 0.12f}, {0.1f, 0.03f, 0.1f}})}};
  for (size_t k = 0; k < scenes.size(); ++k) {
    const auto& shapes = scenes[k];
    const double t = 0.3;
    Points x, u;
    scatter(4000, x, u, unsigned(k + 1));
    const bool metaball = shapes[0].kind == Kind::Metaballs;
    // Metaballs: the estimate is good near the surface only (deep inside, phi tends to 0 again
    // at a ball's centre), so its Newton steps start from particles that came in about a cell at
    // most (as a step moves them): f < 2, sqrt(2) times nearer a lone ball's centre than its
    // surface, about 0.3 r in.
    if (metaball)
      for (int p = 0; p < x.rows(); ++p) {
        double f = 0;
        for (const Ball& b : shapes[0].balls)
          f += b.r * b.r / (std::pow(x(p, 0) - 0.5 - b.dx, 2) + std::pow(x(p, 1) - 0.5 - b.dy, 2));
        if (f >= 2) x(p, 0) = x(p, 1) = 0.05f;
      }
    const Points x0 = x, u0 = u;
    int below = 0;
    for (int p = 0; p < x.rows(); ++p) below += sampleObstacles(shapes, {x(p, 0), x(p, 1)}, t).d.phi < margin;
    const int moved = pushOut(x, u, shapes, t, n);
    EXPECT_EQ(moved, below) << "scene " << k;
    EXPECT_GT(moved, 100) << "scene " << k;
    EXPECT_EQ(particlesInside(x, shapes, t), 0) << "scene " << k;
    for (int p = 0; p < x.rows(); ++p) {
      const Sample s = sampleObstacles(shapes, {x(p, 0), x(p, 1)}, t);
      ASSERT_GE(s.d.phi, margin - 1e-6) << "scene " << k << ", particle " << p;
      if (x(p, 0) == x0(p, 0) && x(p, 1) == x0(p, 1)) {  // not moved: velocity untouched
        EXPECT_EQ(u(p, 0), u0(p, 0));
        continue;
      }
      const float len = std::hypot(s.d.gradient.x, s.d.gradient.y);
      const double approach = ((u(p, 0) - s.velocity.x) * s.d.gradient.x + (u(p, 1) - s.velocity.y) * s.d.gradient.y) / len;
      EXPECT_GE(approach, -1e-5) << "nothing inward, relative to the obstacle";
      const double before = ((u0(p, 0) - s.velocity.x) * s.d.gradient.x + (u0(p, 1) - s.velocity.y) * s.d.gradient.y) / len;
      if (before > 0) {
        EXPECT_EQ(u(p, 0), u0(p, 0)) << "outward velocity kept";
      }
    }
  }
}

TEST(TwinPushOut, ACircleSendsAParticleRadiallyToTheMargin) {
  const int n = 32;
  Points x(2, 2), u(2, 2);
  x << 0.55f, 0.5f, 0.9f, 0.9f;
  u << -1.0f, 0.5f, 0.1f, 0.1f;
  const int moved = pushOut(x, u, {circle(0.5f, 0.5f, 0.1f)}, 0, n);
  EXPECT_EQ(moved, 1);
  EXPECT_NEAR(x(0, 0), 0.5 + 0.1 + kPushMargin / n, 1e-6);
  EXPECT_NEAR(x(0, 1), 0.5, 1e-7);
  EXPECT_NEAR(u(0, 0), 0, 1e-7) << "the inward part gone";
  EXPECT_NEAR(u(0, 1), 0.5, 1e-7) << "the tangential part kept";
  EXPECT_EQ(x(1, 0), 0.9f);
  EXPECT_EQ(u(1, 0), 0.1f);
}
