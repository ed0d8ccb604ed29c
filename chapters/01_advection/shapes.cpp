#include "shapes.h"

#include <cmath>

namespace advection {

namespace {

Shape readShape(const sf::app::Scene& scene, const toml::table& t, const std::vector<std::string>& alsoAllowed) {
  Shape s;
  const toml::node* kindNode = t.get("kind");
  const std::string kind = scene.string(t, "kind", "");
  if (kind == "disk") s.kind = Shape::Disk;
  else if (kind == "box") s.kind = Shape::Box;
  else if (kind == "bump") s.kind = Shape::Bump;
  else if (kind == "slotted_disk") s.kind = Shape::SlottedDisk;
  else scene.fail(kindNode ? *kindNode : static_cast<const toml::node&>(t),
                  "shape kind must be \"disk\", \"box\", \"bump\" or \"slotted_disk\", not \"" + kind + "\"");
  // The keys each kind reads (and the caller's own): any other key is a typo, not something to ignore.
  std::vector<std::string> keys;
  switch (s.kind) {
    case Shape::Disk:
    case Shape::Bump: keys = {"kind", "x", "y", "radius", "value"}; break;
    case Shape::Box: keys = {"kind", "x", "y", "width", "height", "value"}; break;
    case Shape::SlottedDisk: keys = {"kind", "x", "y", "radius", "slot_width", "slot_top", "value"}; break;
  }
  keys.insert(keys.end(), alsoAllowed.begin(), alsoAllowed.end());
  scene.checkKeys(t, keys);
  s.x = scene.number(t, "x", s.x);
  s.y = scene.number(t, "y", s.y);
  s.radius = scene.positive(t, "radius", s.radius);
  s.width = scene.positive(t, "width", s.width);
  s.height = scene.positive(t, "height", s.height);
  s.slotWidth = scene.positive(t, "slot_width", s.slotWidth);
  s.slotTop = scene.number(t, "slot_top", s.slotTop);
  s.value = scene.number(t, "value", s.value);
  return s;
}

double shapeAt(const Shape& s, double x, double y) {
  const double dx = x - s.x, dy = y - s.y, r2 = dx * dx + dy * dy;
  switch (s.kind) {
    case Shape::Disk: return r2 <= s.radius * s.radius ? s.value : 0.0;
    case Shape::Box: return std::abs(dx) <= s.width / 2 && std::abs(dy) <= s.height / 2 ? s.value : 0.0;
    case Shape::Bump: {
      const double w = std::max(0.0, 1.0 - r2 / (s.radius * s.radius));
      return s.value * w * w;
    }
    case Shape::SlottedDisk: {
      const bool inSlot = std::abs(dx) < s.slotWidth / 2 && y < s.slotTop;
      return r2 <= s.radius * s.radius && !inSlot ? s.value : 0.0;
    }
  }
  return 0.0;
}

}  // namespace

std::vector<Shape> readShapes(const sf::app::Scene& scene, const std::vector<std::string>& alsoAllowed) {
  const toml::node* shapes = scene.table().get("shape");
  if (!shapes) return {Shape{}};  // Zalesak's slotted disk
  const toml::array* list = shapes->as_array();
  if (!list) scene.fail(*shapes, "'shape' must be an array of tables: [[shape]]");
  std::vector<Shape> out;
  for (const auto& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) scene.fail(item, "each [[shape]] must be a table");
    out.push_back(readShape(scene, *t, alsoAllowed));
  }
  return out;
}

double dyeAt(const std::vector<Shape>& shapes, double x, double y) {
  double sum = 0;
  for (const Shape& s : shapes) sum += shapeAt(s, x, y);
  return sum;
}

Grid initialDye(const std::vector<Shape>& shapes, int n) {
  Grid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g(j, i) = float(dyeAt(shapes, (i + 0.5) / n, (j + 0.5) / n));
  return g;
}

bool exactDye(const std::vector<Shape>& shapes, const FlowSpec& flow, int n, double t, Grid* out) {
  Grid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      double x0, y0;
      if (!startingPoint(flow, (i + 0.5) / n, (j + 0.5) / n, t, &x0, &y0)) return false;
      g(j, i) = float(dyeAt(shapes, x0, y0));
    }
  *out = std::move(g);
  return true;
}

}  // namespace advection
