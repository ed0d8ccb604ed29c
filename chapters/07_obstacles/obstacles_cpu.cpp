// Chapter 07's shapes, scene reader and CPU twins (obstacles_cpu.h says what each function is).
// Float arithmetic in the order the shaders do it, so the GPU and these agree to rounding.
#include "obstacles_cpu.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/errors.h"
#include "app/files.h"
#include "density_pressure.h"  // chapter 02: readList
#include "pic_flip_cpu.h"      // chapter 05: kWallGap

namespace obstacles {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kNoObstacle = 1e30f;  // phi where no shape is: farther than anything in the domain

float length(Vec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }
float dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
Vec2 minus(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }

// A vector turned by `degrees` counter-clockwise.
Vec2 rotate(Vec2 a, float degrees) {
  const float r = degrees * float(kPi / 180), c = std::cos(r), s = std::sin(r);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

}  // namespace

const std::vector<std::string>& kindNames() {
  static const std::vector<std::string> names = {"circle", "box", "capsule", "metaballs", "terrain", "mask"};
  return names;
}

// ---- motion ---------------------------------------------------------------------------------

Vec2 positionAt(const Shape& s, double t) {
  double x = s.x + s.dragX, y = s.y + s.dragY;
  if (s.path == Path::Linear) {
    const double phase = t / s.period - std::floor(t / s.period);  // 0 .. 1 over a period
    const double along = phase < 0.5 ? 2 * phase : 2 - 2 * phase;  // out, then back: 0 .. 1 .. 0
    x += along * s.travelX, y += along * s.travelY;
  } else if (s.path == Path::Circular) {
    const double a = 2 * kPi * t / s.period;
    x += s.pathRadius * std::cos(a), y += s.pathRadius * std::sin(a);
  }
  return {float(x), float(y)};
}

Vec2 velocityAt(const Shape& s, double t) {
  double u = s.dragU, v = s.dragV;
  if (s.path == Path::Linear) {
    const double phase = t / s.period - std::floor(t / s.period);
    const double speed = (phase < 0.5 ? 2 : -2) / s.period;  // d along / dt
    u += speed * s.travelX, v += speed * s.travelY;
  } else if (s.path == Path::Circular) {
    const double w = 2 * kPi / s.period, a = w * t;
    u += -s.pathRadius * w * std::sin(a), v += s.pathRadius * w * std::cos(a);
  }
  return {float(u), float(v)};
}

// ---- the shapes' distances --------------------------------------------------------------------

// [listing box-sdf-cpu]
Distance boxDistance(Vec2 p, float hx, float hy) {
  const Vec2 q = {std::abs(p.x) - hx, std::abs(p.y) - hy};  // per axis: beyond the face (> 0) or inside (< 0)
  const Vec2 s = {p.x < 0 ? -1.0f : 1.0f, p.y < 0 ? -1.0f : 1.0f};  // back to p's quadrant
  if (q.x > 0 || q.y > 0) {  // outside: only the axes beyond their face count
    const Vec2 beyond = {std::max(q.x, 0.0f), std::max(q.y, 0.0f)};
    const float phi = length(beyond);
    return {phi, {s.x * beyond.x / phi, s.y * beyond.y / phi}};
  }
  // inside: the nearest face is the one q is largest (least negative) for
  return q.x > q.y ? Distance{q.x, {s.x, 0}} : Distance{q.y, {0, s.y}};
}
// [/listing]

Distance circleDistance(Vec2 p, float r) {
  const float d = length(p);
  if (d == 0) return {-r, {0, 1}};  // the centre: any direction is the nearest
  return {d - r, {p.x / d, p.y / d}};
}

Distance capsuleDistance(Vec2 p, float length, float r) {
  const float half = 0.5f * length;
  const Vec2 q = {p.x - std::clamp(p.x, -half, half), p.y};  // from the nearest point of the segment
  return circleDistance(q, r);
}

// f = sum r_i^2 / d_i^2, grad f = sum -2 r_i^2 (p - c_i) / d_i^4 with d_i^2 at least kNearBall
// (a ball's own centre), and phi = (T - f) / |grad f| with |grad f| at least kFlat (a saddle).
Distance metaballDistance(Vec2 p, const std::vector<Ball>& balls, float threshold) {
  constexpr float kNearBall = 1e-12f, kFlat = 1e-6f;
  float f = 0;
  Vec2 grad = {0, 0};
  for (const Ball& b : balls) {
    const Vec2 d = {p.x - b.dx, p.y - b.dy};
    const float d2 = std::max(d.x * d.x + d.y * d.y, kNearBall);
    const float w = b.r * b.r / d2;
    f += w;
    grad.x -= 2 * w * d.x / d2, grad.y -= 2 * w * d.y / d2;
  }
  const float g = std::max(length(grad), kFlat);
  // f falls outwards, so the outward normal is -grad f
  return {(threshold - f) / g, {-grad.x / g, -grad.y / g}};
}

// The nearest point over the polyline's segments; inside (below it) the sign flips. The sign
// comes from the height at p.x (x clamped into [0, 1]), the gradient from the nearest point.
Distance terrainDistance(Vec2 p, const std::vector<float>& heights) {
  const int segments = int(heights.size()) - 1;
  float best = kNoObstacle;
  Vec2 away = {0, 1};
  for (int k = 0; k < segments; ++k) {
    const Vec2 a = {float(k) / segments, heights[k]}, b = {float(k + 1) / segments, heights[k + 1]};
    const Vec2 ab = minus(b, a), ap = minus(p, a);
    const float along = std::clamp(dot(ap, ab) / dot(ab, ab), 0.0f, 1.0f);
    const Vec2 d = {ap.x - along * ab.x, ap.y - along * ab.y};  // from the nearest point to p
    const float dist = length(d);
    if (dist < best) {
      best = dist;
      const float abLength = length(ab);
      away = dist > 0 ? Vec2{d.x / dist, d.y / dist} : Vec2{-ab.y / abLength, ab.x / abLength};
    }
  }
  // the height of the polyline at p.x
  const float x = std::clamp(p.x, 0.0f, 1.0f) * segments;
  const int k = std::min(int(x), segments - 1);
  const float height = heights[k] + (x - k) * (heights[k + 1] - heights[k]);
  const bool below = p.y < height;
  if (below && best > 0) away = {-away.x, -away.y};  // inside: the outward normal points to the line
  return {below ? -best : best, away};
}

Distance shapeDistance(const Shape& s, Vec2 p, double t) {
  const Vec2 at = positionAt(s, t);
  if (s.kind == Kind::Terrain) return terrainDistance({p.x - (at.x - s.x), p.y - (at.y - s.y)}, s.heights);
  if (s.kind == Kind::Mask) {  // bilinear between the cell centres, its gradient by centred differences
    const float n = float(s.maskDistance.cols()), dx = 1.0f / n;
    auto phiAt = [&](float x, float y) { return advection::sampleBilinear(s.maskDistance, {x * n, y * n}); };
    return {phiAt(p.x, p.y),
            {(phiAt(p.x + dx, p.y) - phiAt(p.x - dx, p.y)) / (2 * dx),
             (phiAt(p.x, p.y + dx) - phiAt(p.x, p.y - dx)) / (2 * dx)}};
  }
  const Vec2 local = rotate(minus(p, at), -s.angle);  // into the shape's own frame
  Distance d;
  switch (s.kind) {
    case Kind::Circle: d = circleDistance(local, s.radius); break;
    case Kind::Box: d = boxDistance(local, s.halfWidth, s.halfHeight); break;
    case Kind::Capsule: d = capsuleDistance(local, s.length, s.radius); break;
    default: d = metaballDistance(local, s.balls, s.threshold); break;
  }
  d.gradient = rotate(d.gradient, s.angle);  // back to the domain's frame
  return d;
}

Sample sampleObstacles(const std::vector<Shape>& shapes, Vec2 p, double t) {
  Sample out;
  out.d.phi = kNoObstacle;
  for (const Shape& s : shapes) {
    const Distance d = shapeDistance(s, p, t);
    if (s.operation == Operation::Union && d.phi < out.d.phi) {
      out = {d, velocityAt(s, t)};
    } else if (s.operation == Operation::Subtract && -d.phi > out.d.phi) {
      out = {{-d.phi, {-d.gradient.x, -d.gradient.y}}, velocityAt(s, t)};
    }
  }
  return out;
}

// ---- the scene --------------------------------------------------------------------------------

namespace {

// The keys each kind reads (besides kind, operation and the motion's).
std::vector<std::string> shapeKeys(Kind kind) {
  switch (kind) {
    case Kind::Circle: return {"x", "y", "radius"};
    case Kind::Box: return {"x", "y", "angle", "half_width", "half_height"};
    case Kind::Capsule: return {"x", "y", "angle", "length", "radius"};
    case Kind::Metaballs: return {"x", "y", "angle", "balls", "threshold"};
    case Kind::Terrain: return {"heights"};
    default: return {"image"};
  }
}

std::string knownKinds() {
  std::string all;
  for (const auto& k : kindNames()) all += (all.empty() ? "" : ", ") + k;
  return all;
}

const toml::array& arrayAt(const sf::app::Scene& scene, const toml::table& t, const char* key, const char* what) {
  const toml::array* a = t.get(key)->as_array();
  if (!a) scene.fail(*t.get(key), std::string("'") + key + "' must be " + what);
  return *a;
}

float numberIn(const sf::app::Scene& scene, const toml::node& node, const char* what) {
  const auto v = node.value<double>();
  if (!v || !std::isfinite(*v)) scene.fail(node, std::string(what) + " must be a finite number");
  if (!sf::app::fitsFloat(*v)) scene.fail(node, std::string(what) + " is beyond float range " + sf::app::floatRangeText());
  return float(*v);
}

// The mask's image at the cell centres of an n x n grid: 1 where darker than half (solid).
Grid maskOf(const sf::app::Scene& scene, const toml::table& t, int n) {
  const toml::node& node = *t.get("image");
  const std::string name = scene.string(t, "image", "");
  const std::filesystem::path path = scene.file().parent_path() / name;
  if (!std::filesystem::is_regular_file(path)) scene.fail(node, "mask image not found: " + path.string());
  sf::app::Image8 image;
  try {
    image = sf::app::readPng(path, 1);
  } catch (const std::runtime_error& e) {
    scene.fail(node, "mask image " + path.string() + " is not a PNG that can be read (" + e.what() + ")");
  }
  Grid mask(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {  // the nearest pixel; the image's row 0 is its top (y = 1)
      const int px = std::min(int((i + 0.5) / n * image.width), image.width - 1);
      const int row = std::min(int((1 - (j + 0.5) / n) * image.height), image.height - 1);
      mask(j, i) = image.pixels[size_t(row) * image.width + px] < 128 ? 1.0f : 0.0f;
    }
  return mask;
}

}  // namespace

std::vector<Shape> readObstacles(const sf::app::Scene& scene, int n) {
  int balls = 0, heights = 0, masks = 0;
  std::vector<Shape> shapes = density_pressure::readList<Shape>(scene, "obstacle", [&](const toml::table& t) {
    Shape s;
    const toml::node* kindNode = t.get("kind");
    if (!kindNode) scene.fail(t, "an [[obstacle]] needs a kind (the kinds: " + knownKinds() + ")");
    const std::string kind = scene.string(t, "kind", "");
    const auto found = std::find(kindNames().begin(), kindNames().end(), kind);
    if (found == kindNames().end())
      scene.fail(*kindNode, "unknown obstacle kind '" + kind + "' (the kinds: " + knownKinds() + ")");
    s.kind = Kind(found - kindNames().begin());

    // The keys: the kind's own, the algebra's, and the motion's that its path uses.
    const std::string path = scene.string(t, "path", "none");
    std::vector<std::string> keys = shapeKeys(s.kind);
    for (const char* k : {"kind", "operation", "path", "drag"}) keys.push_back(k);
    if (path == "linear") keys.insert(keys.end(), {"travel", "period"});
    if (path == "circular") keys.insert(keys.end(), {"path_radius", "period"});
    if (s.kind == Kind::Mask) {
      for (const char* k : {"path", "drag"})
        if (t.get(k)) scene.fail(*t.get(k), std::string("a mask does not move: '") + k + "' is for the other kinds");
    }
    scene.checkKeys(t, keys);

    const std::string operation = scene.string(t, "operation", "union");
    if (operation != "union" && operation != "subtract")
      scene.fail(*t.get("operation"), "operation '" + operation + "' is not one of: union, subtract");
    s.operation = operation == "union" ? Operation::Union : Operation::Subtract;

    s.x = float(scene.number(t, "x", s.x)), s.y = float(scene.number(t, "y", s.y));
    s.angle = float(scene.number(t, "angle", s.angle));
    switch (s.kind) {
      case Kind::Circle: s.radius = float(scene.positive(t, "radius", s.radius)); break;
      case Kind::Box:
        s.halfWidth = float(scene.positive(t, "half_width", s.halfWidth));
        s.halfHeight = float(scene.positive(t, "half_height", s.halfHeight));
        break;
      case Kind::Capsule:
        s.length = float(scene.positive(t, "length", s.length));
        s.radius = float(scene.positive(t, "radius", s.radius));
        break;
      case Kind::Metaballs: {
        s.threshold = float(scene.positive(t, "threshold", s.threshold));
        if (!t.get("balls")) scene.fail(t, "metaballs need balls = [[dx, dy, r], ...]");
        for (const auto& item : arrayAt(scene, t, "balls", "an array of [dx, dy, r]")) {
          const toml::array* b = item.as_array();
          if (!b || b->size() != 3) scene.fail(item, "each ball is [dx, dy, r]");
          Ball ball{numberIn(scene, *b->get(0), "a ball's dx"), numberIn(scene, *b->get(1), "a ball's dy"),
                    numberIn(scene, *b->get(2), "a ball's r")};
          if (!(ball.r > 0)) scene.fail(*b->get(2), "a ball's r must be above zero");
          if (++balls > kMaxBalls)
            scene.fail(item, "at most " + std::to_string(kMaxBalls) + " balls in all the metaballs (obstacles.glsl's arrays)");
          s.balls.push_back(ball);
        }
        if (s.balls.empty()) scene.fail(*t.get("balls"), "metaballs need at least one ball");
        break;
      }
      case Kind::Terrain: {
        if (!t.get("heights")) scene.fail(t, "terrain needs heights = [h0, h1, ...] (at least 2)");
        const toml::array& list = arrayAt(scene, t, "heights", "an array of numbers");
        for (const auto& h : list) s.heights.push_back(numberIn(scene, h, "a height"));
        if (s.heights.size() < 2) scene.fail(*t.get("heights"), "terrain needs at least 2 heights (its two ends)");
        heights += int(s.heights.size());
        if (heights > kMaxHeights)
          scene.fail(*t.get("heights"),
                     "at most " + std::to_string(kMaxHeights) + " heights in all the terrains (obstacles.glsl's arrays)");
        break;
      }
      case Kind::Mask:
        if (!t.get("image")) scene.fail(t, "a mask needs image = \"file.png\" (relative to the scene file)");
        if (++masks > 1) scene.fail(t, "at most one mask");
        s.mask = maskOf(scene, t, n);
        s.maskDistance = exactDistance(s.mask);
        break;
    }

    if (path == "linear") {
      s.path = Path::Linear;
      if (const toml::node* travel = t.get("travel")) {
        const toml::array* a = travel->as_array();
        if (!a || a->size() != 2) scene.fail(*travel, "'travel' must be [dx, dy]");
        s.travelX = numberIn(scene, *a->get(0), "travel's dx"), s.travelY = numberIn(scene, *a->get(1), "travel's dy");
      }
    } else if (path == "circular") {
      s.path = Path::Circular;
      s.pathRadius = float(scene.positive(t, "path_radius", 0.1));
    } else if (path != "none") {
      scene.fail(*t.get("path"), "path '" + path + "' is not one of: none, linear, circular");
    }
    s.period = float(scene.positive(t, "period", s.period));
    if (const toml::node* drag = t.get("drag")) {
      if (!drag->is_boolean()) scene.fail(*drag, "'drag' must be true or false");
      s.drag = drag->value<bool>().value();
    }
    return s;
  });
  if (int(shapes.size()) > kMaxShapes)
    scene.fail(*scene.table().get("obstacle")->as_array()->get(kMaxShapes),
               "at most " + std::to_string(kMaxShapes) + " [[obstacle]]s (obstacles.glsl's arrays)");
  return shapes;
}

void checkNotCovering(const std::vector<Shape>& shapes, int n) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (sampleObstacles(shapes, {(i + 0.5f) / n, (j + 0.5f) / n}, 0).d.phi >= 0) return;
  throw sf::app::UsageError("the obstacles cover the whole domain: every cell centre of the " + std::to_string(n) + " x " +
                            std::to_string(n) + " grid is inside one, so no fluid is left to flow");
}

// ---- the obstacle field ---------------------------------------------------------------------

float obstacleDensity(float phi, float rho0, float radiusCells, float dx) {
  const float l = radiusCells * dx;  // the splat radius in domain units
  return std::max(rho0 * (l - phi) / (2 * l), 0.0f);
}

Field obstacleField(const std::vector<Shape>& shapes, int n, double t, GradientMode mode, float rho0, float radiusCells) {
  const float dx = 1.0f / n;
  Field f{Grid(n, n), Grid(n, n), Grid(n, n), Grid(n, n), {Grid(n, n), Grid(n, n)}};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Sample s = sampleObstacles(shapes, {(i + 0.5f) * dx, (j + 0.5f) * dx}, t);
      f.phi(j, i) = s.d.phi;
      f.gradX(j, i) = s.d.gradient.x, f.gradY(j, i) = s.d.gradient.y;
      f.velocity.u(j, i) = s.velocity.x, f.velocity.v(j, i) = s.velocity.y;
      f.density(j, i) = obstacleDensity(s.d.phi, rho0, radiusCells, dx);
    }
  if (mode == GradientMode::FiniteDifference) {
    // centred over two cells; at the domain's edge cells one-sided, over one
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int l = std::max(i - 1, 0), r = std::min(i + 1, n - 1), b = std::max(j - 1, 0), top = std::min(j + 1, n - 1);
        f.gradX(j, i) = (f.phi(j, r) - f.phi(j, l)) / (float(r - l) * dx);
        f.gradY(j, i) = (f.phi(top, i) - f.phi(b, i)) / (float(top - b) * dx);
      }
  }
  return f;
}

// ---- the mask's distance transform ------------------------------------------------------------

namespace {

// phi of a cell whose nearest centre of the other kind is `squared` cells^2 away (the cells'
// centres), in domain units: that distance less half a cell, negative for a solid cell.
// Without any cell of the other kind, +-kNoOther.
constexpr float kNoOther = 2;  // beyond any distance in the unit square
float phiOfCell(bool solid, int squared, float dx) {
  if (squared < 0) return solid ? -kNoOther : kNoOther;
  const float d = (std::sqrt(float(squared)) - 0.5f) * dx;
  return solid ? -d : d;
}

}  // namespace

Grid exactDistance(const Grid& mask) {
  const int h = int(mask.rows()), w = int(mask.cols());
  auto solid = [&](int i, int j) { return mask(j, i) > 0.5f; };
  // the boundary cells: a 4-neighbour of the other kind (the nearest cell of the other kind is
  // always one: one step from it towards the cell is nearer, so of the cell's kind)
  std::vector<std::pair<int, int>> boundary;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      bool edge = false;
      for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int a = i + di, b = j + dj;
        if (a >= 0 && a < w && b >= 0 && b < h && solid(a, b) != solid(i, j)) edge = true;
      }
      if (edge) boundary.push_back({i, j});
    }
  Grid phi(h, w);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      int best = -1;
      for (auto [a, b] : boundary)
        if (solid(a, b) != solid(i, j)) {
          const int d2 = (a - i) * (a - i) + (b - j) * (b - j);
          if (best < 0 || d2 < best) best = d2;
        }
      phi(j, i) = phiOfCell(solid(i, j), best, 1.0f / w);
    }
  return phi;
}

// The jump flood, as the GPU runs it ("mask distance", obstacle_field.cpp):
//   seeds   a seed is a cell index, index = j * w + i; "no seed" is -1. Every cell holds two:
//           the nearest solid cell and the nearest fluid cell it has seen. At the start a solid
//           cell holds (itself, -1), a fluid cell (-1, itself).
//   passes  the steps k of jumpFloodSteps(w), in order (w = 64: 32, 16, 8, 4, 2, 1, 2, 1).
//           Each pass reads the previous pass's seeds only (ping-pong). For each kind on its
//           own, a cell looks at the cells (i + dx, j + dy) for (dy, dx) = (-k, -k), (-k, 0),
//           (-k, k), (0, -k), (0, 0), (0, k), (k, -k), (k, 0), (k, k), in that order, skipping
//           those outside the grid; starting from "no seed", a neighbour's seed replaces the best
//           so far only when it is strictly nearer (the squared distance between the two cells'
//           centres, in whole cells: exact integers), so a tie keeps the first found.
//   phi     after the last pass, as exactDistance: with r the distance in cells from the cell's
//           centre to its seed of the other kind's, phi = (r - 0.5) dx for a fluid cell,
//           -(r - 0.5) dx for a solid one (dx = 1 / w), and +-kNoOther (2) where that seed is
//           still -1 (a mask of one kind only).
std::vector<int> jumpFloodSteps(int n) {
  std::vector<int> steps;
  for (int k = std::max(n / 2, 1);; k = (k + 1) / 2) {
    steps.push_back(k);
    if (k == 1) break;
  }
  steps.insert(steps.end(), {2, 1});  // JFA+2
  return steps;
}

Grid jumpFloodDistance(const Grid& mask) {
  const int h = int(mask.rows()), w = int(mask.cols());
  auto solid = [&](int i, int j) { return mask(j, i) > 0.5f; };
  std::vector<int> seedSolid(size_t(w) * h), seedFluid(size_t(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      seedSolid[j * w + i] = solid(i, j) ? j * w + i : -1;
      seedFluid[j * w + i] = solid(i, j) ? -1 : j * w + i;
    }
  auto squared = [&](int seed, int i, int j) {
    const int a = seed % w - i, b = seed / w - j;
    return a * a + b * b;
  };
  for (int k : jumpFloodSteps(w)) {
    std::vector<int> nextSolid(seedSolid.size()), nextFluid(seedFluid.size());
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        int bestSolid = -1, bestFluid = -1;
        for (int dy = -k; dy <= k; dy += k)
          for (int dx = -k; dx <= k; dx += k) {
            const int a = i + dx, b = j + dy;
            if (a < 0 || a >= w || b < 0 || b >= h) continue;
            const int s = seedSolid[b * w + a], f = seedFluid[b * w + a];
            if (s >= 0 && (bestSolid < 0 || squared(s, i, j) < squared(bestSolid, i, j))) bestSolid = s;
            if (f >= 0 && (bestFluid < 0 || squared(f, i, j) < squared(bestFluid, i, j))) bestFluid = f;
          }
        nextSolid[j * w + i] = bestSolid, nextFluid[j * w + i] = bestFluid;
      }
    seedSolid.swap(nextSolid), seedFluid.swap(nextFluid);
  }
  Grid phi(h, w);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int seed = solid(i, j) ? seedFluid[j * w + i] : seedSolid[j * w + i];
      phi(j, i) = phiOfCell(solid(i, j), seed < 0 ? -1 : squared(seed, i, j), 1.0f / w);
    }
  return phi;
}

// ---- the boundary passes' twins -----------------------------------------------------------------

// [listing boundary-velocity-cpu]
Vec2 boundaryVelocity(Vec2 u, Vec2 obstacleVelocity, Vec2 normal) {
  const float approach = dot(minus(u, obstacleVelocity), normal);  // the normal part relative to the wall
  return {u.x - approach * normal.x, u.y - approach * normal.y};
}
// [/listing]

namespace {

// The boundary pass on the velocity: the obstacle's inside, boundaryVelocity in the band.
// Returns whether (i, j) is inside.
bool boundaryCell(Velocity& u, const Field& field, int i, int j) {
  const float phi = field.phi(j, i), dx = 1.0f / float(field.phi.cols());
  const Vec2 uo = {field.velocity.u(j, i), field.velocity.v(j, i)};
  if (phi < 0) {
    u.u(j, i) = uo.x, u.v(j, i) = uo.y;
    return true;
  }
  if (phi < dx) {
    const Vec2 g = {field.gradX(j, i), field.gradY(j, i)};
    const float len = length(g);
    if (len > 0) {
      const Vec2 w = boundaryVelocity({u.u(j, i), u.v(j, i)}, uo, {g.x / len, g.y / len});
      u.u(j, i) = w.x, u.v(j, i) = w.y;
    }
  }
  return false;
}

}  // namespace

void smokeBoundary(Velocity& u, Grid& rho, const Field& field, float rho0) {
  for (int j = 0; j < field.phi.rows(); ++j)
    for (int i = 0; i < field.phi.cols(); ++i)
      if (boundaryCell(u, field, i, j)) rho(j, i) = rho0;
}

void liquidBoundary(Velocity& u, const Field& field) {
  for (int j = 0; j < field.phi.rows(); ++j)
    for (int i = 0; i < field.phi.cols(); ++i) boundaryCell(u, field, i, j);
}

int pushOut(Points& positions, Points& velocities, const std::vector<Shape>& shapes, double t, int n) {
  const float dx = 1.0f / n, margin = kPushMargin * dx;
  const float lo = pic_flip::kWallGap * dx, hi = 1 - pic_flip::kWallGap * dx;
  int moved = 0;
  for (int k = 0; k < positions.rows(); ++k) {
    Vec2 x = {positions(k, 0), positions(k, 1)};
    Sample s = sampleObstacles(shapes, x, t);
    if (s.d.phi >= margin) continue;
    ++moved;
    for (int step = 0; step < kPushIterations && s.d.phi < margin; ++step) {  // Newton along n
      const float len = length(s.d.gradient);
      if (len == 0) break;
      const float by = (margin - s.d.phi) / len;
      x = {std::clamp(x.x + by * s.d.gradient.x, lo, hi), std::clamp(x.y + by * s.d.gradient.y, lo, hi)};
      s = sampleObstacles(shapes, x, t);
    }
    positions(k, 0) = x.x, positions(k, 1) = x.y;
    // no velocity into the obstacle, relative to it, at the point it now sits
    const float len = length(s.d.gradient);
    if (len > 0) {
      const Vec2 normal = {s.d.gradient.x / len, s.d.gradient.y / len};
      const Vec2 u = {velocities(k, 0), velocities(k, 1)};
      const float approach = dot(minus(u, s.velocity), normal);
      if (approach < 0) velocities(k, 0) = u.x - approach * normal.x, velocities(k, 1) = u.y - approach * normal.y;
    }
  }
  return moved;
}

int particlesInside(const Points& positions, const std::vector<Shape>& shapes, double t) {
  int inside = 0;
  for (int k = 0; k < positions.rows(); ++k)
    if (sampleObstacles(shapes, {positions(k, 0), positions(k, 1)}, t).d.phi < 0) ++inside;
  return inside;
}

}  // namespace obstacles
