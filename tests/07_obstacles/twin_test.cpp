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
    for (int x = 0; x < 4; ++x)
      for (std::uint8_t c : {std::uint8_t(y == 0 ? 0 : 255), std::uint8_t(y == 0 ? 0 : 255), std::uint8_t(y == 0 ? 0 : 255), std::uint8_t(255)})
        rgba.push_back(c);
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
  sf::test::writeText(dir + "/two.toml", "[[obstacle]]\nkind = \"mask\"\nimage = \"ok.png\"\n[[obstacle]]\nkind = \"mask\"\nimage = \"ok.png\"\n");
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
