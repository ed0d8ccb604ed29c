#include "check.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "app/manifest.h"

namespace sf::exercises {

namespace {

// A function-local static, so that checks registered from other files' static initialisers
// always find the map constructed.
std::map<std::string, Check>& registry() {
  static std::map<std::string, Check> checks;
  return checks;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// A guess at what went wrong in one cell, from the value the step started with.
std::string guess(float in, float expected, float got, float tolerance) {
  if (!std::isfinite(got)) return " (not a number: a division by zero, or an unbounded value?)";
  if (std::abs(got - in) <= tolerance) return " (unchanged input?)";
  if (std::abs(got) <= tolerance) return " (zero?)";
  const float change = expected - in, yours = got - in;
  if (std::abs(yours + change) <= 0.01f * std::abs(change) + tolerance) return " (the right change with the wrong sign?)";
  return "";
}

}  // namespace

bool registerCheck(const std::string& name, Check check) {
  registry()[name] = std::move(check);
  return true;
}

bool isRegistered(const std::string& name) { return registry().count(name) > 0; }

std::vector<std::string> registeredChecks() {
  std::vector<std::string> names;
  for (const auto& [name, check] : registry()) names.push_back(name);
  return names;
}

CheckResult runCheck(const std::string& name, const gl::ShaderLibrary& shaders) {
  auto it = registry().find(name);
  if (it == registry().end()) return {false, "no check named '" + name + "' is registered (a bug in the course)"};
  try {
    return it->second(shaders);
  } catch (const gl::ShaderError& e) {
    return {false, std::string("your shader does not build:\n") + e.what()};
  }
}

CheckResult compareGrids(const std::string& what, const cpu::Grid& got, const cpu::Grid& expected, float tolerance,
                         const cpu::Grid* input) {
  if (got.rows() != expected.rows() || got.cols() != expected.cols())
    return {false, "FAIL  " + what + ": the result has the wrong size"};
  const Eigen::Index ny = got.rows(), nx = got.cols();
  Eigen::Index worstI = 0, worstJ = 0, wrong = 0, wrongInside = 0;
  float worst = -1;
  for (Eigen::Index j = 0; j < ny; ++j)
    for (Eigen::Index i = 0; i < nx; ++i) {
      const float d = std::abs(got(j, i) - expected(j, i));
      const bool bad = !(d <= tolerance);  // NaN counts as wrong
      const float size = std::isfinite(d) ? d : INFINITY;
      if (size > worst) worst = size, worstI = i, worstJ = j;
      if (!bad) continue;
      ++wrong;
      if (i > 0 && j > 0 && i < nx - 1 && j < ny - 1) ++wrongInside;
    }
  if (wrong == 0)
    return {true, "ok    " + what + " (largest difference " + format("%.1e", worst) + ", tolerance " +
                      format("%.0e", tolerance) + ")"};
  std::string r = "FAIL  " + what + ": " + std::to_string(wrong) + " of " + std::to_string(nx * ny) +
                  " cells differ by more than " + format("%.0e", tolerance);
  if (wrongInside == 0) r += ", all of them on the edge of the grid (check what happens at the walls)";
  const float e = expected(worstJ, worstI), g = got(worstJ, worstI);
  r += "; the worst, cell (" + std::to_string(worstI) + ", " + std::to_string(worstJ) + "): expected " +
       format("%.4f", e) + " (the CPU reference), your shader gave " + format("%.4f", g);
  if (input) r += guess((*input)(worstJ, worstI), e, g, tolerance);
  return {false, r};
}

std::filesystem::path manifestPath() { return app::manifestPath(); }

std::vector<Exercise> loadManifest(const std::filesystem::path& file) {
  // id, chapter, file and reference are read (and checked) by app::Manifest, the part the
  // chapter programs' --learner needs too; the other keys here.
  const app::Manifest manifest = app::Manifest::load(file);
  std::vector<Exercise> out;
  for (const auto& e : manifest.entries()) {
    auto required = [&](const char* key) { return manifest.required(e, key); };
    Exercise x{e.id,   e.chapter, required("title"), e.file, e.reference,
               required("check"), required("hint"),    required("expected")};
    out.push_back(std::move(x));
  }
  return out;
}

cpu::Grid noiseGrid(int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  cpu::Grid g(ny, nx);
  for (Eigen::Index k = 0; k < g.size(); ++k) g.data()[k] = uniform(rng);
  return g;
}

}  // namespace sf::exercises
