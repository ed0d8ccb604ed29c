#include "diffusion_cpu.h"

#include <cmath>
#include <random>

namespace hello {

// [listing substeps]
Substeps substeps(double diffusivity, double dt, double dx) {
  const double alpha = diffusivity * dt / (dx * dx);
  const int count = std::max(1, int(std::ceil(alpha / 0.25 - 1e-9)));
  return {count, float(alpha / count)};
}
// [/listing]

void paint(Grid& u, float cx, float cy, float radius, float amount, float sign) {
  for (Eigen::Index j = 0; j < u.rows(); ++j)
    for (Eigen::Index i = 0; i < u.cols(); ++i) {
      const float dx = (float(i) + 0.5f - cx) / radius, dy = (float(j) + 0.5f - cy) / radius;
      const float s = std::max(0.0f, 1.0f - (dx * dx + dy * dy));
      u(j, i) = std::max(0.0f, u(j, i) + sign * amount * s * s);
    }
}

namespace {

// Uniform in [0, 1) from 24 random bits: the same numbers on every standard library.
float uniform01(std::mt19937_64& rng) { return float(rng() >> 40) / float(1 << 24); }

void addShape(Grid& u, const sf::app::Scene& scene, const toml::table& shape, std::mt19937_64& rng) {
  const int n = int(u.cols());
  const std::string kind = scene.string(shape, "kind", "");
  const double value = scene.number(shape, "value", 1.0);
  if (kind == "noise") {
    scene.checkKeys(shape, {"kind", "value"});
    for (Eigen::Index k = 0; k < u.size(); ++k) u.data()[k] += float(value * uniform01(rng));
    return;
  }
  if (kind == "disk") scene.checkKeys(shape, {"kind", "x", "y", "radius", "value"});
  if (kind == "box") scene.checkKeys(shape, {"kind", "x", "y", "width", "height", "value"});
  const double x = scene.number(shape, "x", 0.5), y = scene.number(shape, "y", 0.5);
  if (kind == "disk") {
    const double r = scene.positive(shape, "radius", 0.1);
    for (Eigen::Index j = 0; j < u.rows(); ++j)
      for (Eigen::Index i = 0; i < n; ++i) {
        const double px = (i + 0.5) / n - x, py = (j + 0.5) / n - y;
        if (px * px + py * py <= r * r) u(j, i) += float(value);
      }
  } else if (kind == "box") {
    const double w = scene.positive(shape, "width", 0.2), h = scene.positive(shape, "height", 0.2);
    for (Eigen::Index j = 0; j < u.rows(); ++j)
      for (Eigen::Index i = 0; i < n; ++i)
        if (std::abs((i + 0.5) / n - x) <= w / 2 && std::abs((j + 0.5) / n - y) <= h / 2) u(j, i) += float(value);
  } else {
    scene.fail(shape, "shape kind must be \"disk\", \"box\" or \"noise\", not \"" + kind + "\"");
  }
}

}  // namespace

Grid initialField(const sf::app::Scene& scene, int n, std::uint64_t seed) {
  Grid u = Grid::Zero(n, n);
  std::mt19937_64 rng(seed);
  const toml::node* shapes = scene.table().get("shape");
  if (!shapes) {
    // The default picture: a hot disk and a warm box.
    paint(u, 0.35f * n, 0.55f * n, 0.12f * n, 1.0f, 1.0f);
    for (Eigen::Index j = Eigen::Index(0.2 * n); j < Eigen::Index(0.45 * n); ++j)
      for (Eigen::Index i = Eigen::Index(0.55 * n); i < Eigen::Index(0.8 * n); ++i) u(j, i) += 0.6f;
    return u;
  }
  const toml::array* list = shapes->as_array();
  if (!list) scene.fail(*shapes, "'shape' must be an array of tables: [[shape]]");
  for (const auto& item : *list) {
    const toml::table* t = item.as_table();
    if (!t) scene.fail(item, "each [[shape]] must be a table");
    addShape(u, scene, *t, rng);
  }
  return u;
}

}  // namespace hello
