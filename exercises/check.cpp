#include "check.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <random>

#include "app/manifest.h"
#include "gl/paths.h"

namespace sf::exercises {

namespace {

// A function-local static, so that checks registered from other files' static initialisers
// always find the map constructed.
std::map<std::string, Check>& registry() {
  static std::map<std::string, Check> checks;
  return checks;
}

// A guess at what went wrong, from the field the step started with. Each guess must hold for
// (nearly) the whole grid: one cell that happens to keep its value says nothing about the shader.
std::string guess(const cpu::Grid& in, const cpu::Grid& expected, const cpu::Grid& got, float tolerance,
                  float worstGot) {
  if (!std::isfinite(worstGot)) return " (not a number: a division by zero, or an unbounded value?)";
  auto share = [&](auto&& holds) {
    Eigen::Index n = 0;
    for (Eigen::Index k = 0; k < got.size(); ++k) n += holds(in.data()[k], expected.data()[k], got.data()[k]);
    return double(n) / double(got.size());
  };
  if (share([&](float i, float, float g) { return std::abs(g - i) <= tolerance; }) == 1.0) return " (unchanged input?)";
  if (share([&](float, float, float g) { return std::abs(g) <= tolerance; }) == 1.0) return " (zero?)";
  // The right change with the wrong sign, in the cells that change at all (99 %: rounding).
  const double changing = share([&](float i, float e, float) { return std::abs(e - i) > tolerance; });
  const double flipped = share([&](float i, float e, float g) {
    const float change = e - i, yours = g - i;
    return std::abs(change) > tolerance && std::abs(yours + change) <= 0.01f * std::abs(change) + tolerance;
  });
  if (changing > 0 && flipped >= 0.99 * changing) return " (the right change with the wrong sign?)";
  return "";
}

// The optional `covers` list of one [[exercise]]: "path#region" strings.
std::vector<std::string> coveredRegions(const app::Scene& toml, const toml::table& exercise) {
  std::vector<std::string> out;
  const toml::node* node = exercise.get("covers");
  if (!node) return out;
  if (!node->as_array()) toml.fail(*node, "'covers' must be a list of \"path#region\" strings");
  for (const toml::node& item : *node->as_array()) {
    const auto* text = item.as_string();
    if (!text || text->get().find('#') == std::string::npos) toml.fail(item, "each 'covers' entry must be \"path#region\"");
    out.push_back(text->get());
  }
  return out;
}

// The `hints` array of one [[exercise]]: non-empty strings, each without the blank lines that
// TOML's multi-line strings leave at their ends.
std::vector<std::string> hintTiers(const app::Scene& toml, const toml::table& exercise) {
  const toml::node* node = exercise.get("hints");
  if (!node || !node->as_array() || node->as_array()->empty())
    toml.fail(node ? *node : static_cast<const toml::node&>(exercise),
              "this exercise needs 'hints', a list of strings: the idea, then the formula, then the code");
  std::vector<std::string> tiers;
  for (const toml::node& tier : *node->as_array()) {
    const auto* text = tier.as_string();
    std::string s = text ? text->get() : "";
    s.erase(0, s.find_first_not_of("\n"));
    s.erase(s.find_last_not_of(" \n") + 1);
    if (s.empty()) toml.fail(tier, "each hint must be a non-empty string");
    tiers.push_back(s);
  }
  return tiers;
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
  if (input && input->rows() == ny && input->cols() == nx) r += guess(*input, expected, got, tolerance, g);
  return {false, r};
}

float scaledTolerance(const cpu::Grid& expected, float relative) {
  return relative * std::max(1.0f, expected.abs().maxCoeff());
}

void append(CheckResult& all, const CheckResult& one) {
  all.passed = all.passed && one.passed;
  all.report += one.report + "\n";
}

std::filesystem::path manifestPath() { return app::manifestPath(); }

WithReferenceFiles judgedAlone(const Exercise& x, const std::vector<Exercise>& all, const gl::ShaderLibrary& learner) {
  const std::string below = "shaders/";  // the library's names are paths below it
  std::vector<std::string> others;
  for (const Exercise& e : all)
    if (e.reference != x.reference && e.reference.rfind(below, 0) == 0) others.push_back(e.reference.substr(below.size()));
  return WithReferenceFiles(learner, others);
}

std::vector<Exercise> loadManifest(const std::filesystem::path& file) {
  // id, chapter, file and reference are read (and checked) by app::Manifest, the part the
  // chapter programs' --learner needs too; the other keys here.
  const app::Manifest manifest = app::Manifest::load(file);
  std::vector<Exercise> out;
  for (const auto& e : manifest.entries()) {
    auto required = [&](const char* key) { return manifest.required(e, key); };
    Exercise x{e.id,   e.chapter, required("title"), e.file, e.reference, required("check"),
               coveredRegions(manifest.toml(), *e.table), hintTiers(manifest.toml(), *e.table), required("expected")};
    out.push_back(std::move(x));
  }
  return out;
}

std::string nameMistake(const cpu::Grid& got, const cpu::Grid& before, const std::vector<Mistake>& mistakes,
                        float tolerance, double share) {
  for (const Mistake& m : mistakes) {
    const cpu::Grid mistaken = m.step(before);
    if (mistaken.rows() != got.rows() || mistaken.cols() != got.cols()) continue;
    const auto same = ((got - mistaken).abs() <= tolerance).count();
    if (double(same) >= share * double(got.size())) return "\n      it looks like " + m.looksLike;
  }
  return "";
}

cpu::Grid noiseGrid(int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  cpu::Grid g(ny, nx);
  for (Eigen::Index k = 0; k < g.size(); ++k) g.data()[k] = uniform(rng);
  return g;
}

WithReferenceFiles::WithReferenceFiles(const gl::ShaderLibrary& shaders, const std::vector<std::string>& names) {
  static std::atomic<int> made{0};  // one folder each, should two be alive at once
  root_ = std::filesystem::temp_directory_path() /
          ("sf-check-" + std::to_string(::getpid()) + "-" + std::to_string(made++));
  const gl::ShaderLibrary reference = gl::ShaderLibrary::reference();
  for (const std::string& name : names) {
    std::filesystem::create_directories((root_ / name).parent_path());
    std::filesystem::copy_file(reference.find(name), root_ / name, std::filesystem::copy_options::overwrite_existing);
  }
  std::vector<std::filesystem::path> roots{root_};
  roots.insert(roots.end(), shaders.roots().begin(), shaders.roots().end());
  library_ = gl::ShaderLibrary(roots);
}

WithReferenceFiles::~WithReferenceFiles() {
  std::error_code ignored;
  std::filesystem::remove_all(root_, ignored);
}

// ---- the harness

gl::Field upload(const std::vector<const cpu::Grid*>& channels, const std::string& name) {
  const int count = channels.size() == 3 ? 4 : int(channels.size());
  gl::Field f({int(channels[0]->cols()), int(channels[0]->rows()), 1, count, gl::Precision::F32, gl::Filter::Nearest, name});
  f.upload(channels);
  return f;
}

Draw& Draw::input(const char* sampler, const gl::Field& field) {
  inputs_.emplace_back(sampler, &field);
  return *this;
}

Draw& Draw::input(const char* sampler, const std::vector<const cpu::Grid*>& channels) {
  return input(sampler, uploaded_.emplace_back(upload(channels, sampler)));
}

void Draw::into(gl::Field& target) {
  pass_.use();
  for (size_t unit = 0; unit < inputs_.size(); ++unit)
    pass_.texture(inputs_[unit].first, int(unit), inputs_[unit].second->texture());
  gl::drawFullscreen(target);
}

Components Draw::read(int nx, int ny, int channels) {
  gl::Field target({nx, ny, 1, channels, gl::Precision::F32, gl::Filter::Nearest, "check result"});
  into(target);
  return cpu::splitChannels(target.download(), nx, ny, channels);
}

cpu::Grid finite(const cpu::Grid& got) {
  return got.unaryExpr([](float v) { return std::isfinite(v) ? v : 1e30f; });
}

CheckResult judge(const std::string& what, const cpu::Grid& got, const cpu::Grid& expected, float tolerance,
                  const std::vector<Mistake>& mistakes, const cpu::Grid* before, double share) {
  CheckResult r = compareGrids(what, got, expected, tolerance, before);
  if (!r.passed) r.report += nameMistake(finite(got), before ? *before : cpu::Grid(), mistakes, tolerance, share);
  return r;
}

std::vector<Mistake> unlessUnchanged(const std::vector<Mistake>& mistakes, const cpu::Grid& got, const cpu::Grid& before,
                                     float tolerance) {
  if ((got - before).abs().maxCoeff() <= tolerance) return {};
  return mistakes;
}

namespace {

// The components `which` (empty: all) one above the other in one grid, so that a mistake is
// recognised in all of them at once (one component alone of a mistake may look like another's).
cpu::Grid stacked(const Components& parts, const std::vector<int>& which) {
  std::vector<int> chosen = which;
  if (chosen.empty())
    for (int c = 0; c < int(parts.size()); ++c) chosen.push_back(c);
  const Eigen::Index rows = parts[0].rows();
  cpu::Grid all(Eigen::Index(chosen.size()) * rows, parts[0].cols());
  for (size_t k = 0; k < chosen.size(); ++k) all.middleRows(Eigen::Index(k) * rows, rows) = parts[size_t(chosen[k])];
  return all;
}

}  // namespace

CheckResult judgeComponents(const std::string& what, const std::vector<std::string>& names, const Components& got,
                            const Components& expected, float tolerance, const std::vector<ComponentMistake>& mistakes) {
  CheckResult all{true, ""};
  Components comparable;
  for (size_t c = 0; c < expected.size(); ++c) {
    append(all, compareGrids(what + ", " + names[c], got[c], expected[c], tolerance));
    comparable.push_back(finite(got[c]));
  }
  if (all.passed) return all;
  for (const ComponentMistake& m : mistakes) {
    const Mistake one{m.looksLike, [&m](const cpu::Grid&) { return stacked(m.gives(), m.which); }};
    const std::string guess = nameMistake(stacked(comparable, m.which), cpu::Grid(), {one}, tolerance, kMistakeShare);
    if (guess.empty()) continue;
    all.report.insert(all.report.size() - 1, guess);  // under the last line, before its newline
    break;
  }
  return all;
}

CheckResult combine(const std::vector<CheckResult>& cases, const std::string& note) {
  CheckResult all{true, note.empty() ? "" : note + "\n"};
  for (const CheckResult& c : cases) append(all, c);
  return all;
}

std::vector<float> evaluateAt(const gl::Program& pass, const std::vector<float>& inputs) {
  cpu::Grid row(1, Eigen::Index(inputs.size()));
  for (size_t k = 0; k < inputs.size(); ++k) row(0, Eigen::Index(k)) = inputs[k];
  const cpu::Grid got = Draw(pass).input("u_inputs", {&row}).read(int(inputs.size()), 1, 1)[0];
  return std::vector<float>(got.data(), got.data() + got.size());
}

CheckResult judgeFormula(const std::string& what, const std::vector<float>& inputs, const std::vector<float>& got,
                         const std::function<double(double)>& right, double relative,
                         const std::vector<FormulaMistake>& mistakes) {
  auto near = [relative](double value, double wanted) {
    return std::isfinite(value) && std::abs(value - wanted) <= relative * std::max(1e-6, std::abs(wanted));
  };
  CheckResult all{true, ""};
  for (size_t k = 0; k < inputs.size(); ++k) {
    const double wanted = right(inputs[k]);
    const bool ok = near(got[k], wanted);
    all.passed = all.passed && ok;
    if (k > 0) all.report += "\n";
    all.report += (ok ? "ok    " : "FAIL  ") + what + format("(%g) = %.6g, expected %.6g", inputs[k], got[k], wanted);
    if (!ok) all.report += format(" (to %.0e of it)", relative);
  }
  if (all.passed) return all;
  for (const FormulaMistake& m : mistakes) {
    bool same = true;
    for (size_t k = 0; k < inputs.size() && same; ++k) same = near(got[k], m.gives(inputs[k]));
    if (same) return {false, all.report + "\n      it looks like " + m.looksLike};
  }
  if (std::all_of(got.begin(), got.end(), [&](float g) { return g == got.front(); }))
    all.report += "\n      your answer is the same whatever the input: the right one changes with it";
  return all;
}

std::string measuredItems(const std::string& intro, const std::vector<float>& inputs, const std::vector<float>& got,
                          const std::function<bool(float answer)>& applies,
                          const std::function<std::string(float input, float answer)>& measure) {
  std::string items;
  for (size_t k = 0; k < inputs.size(); ++k)
    if (applies(got[k])) items += (items.empty() ? " " : ", ") + measure(inputs[k], got[k]);
  return items.empty() ? "" : "\n      " + intro + items;
}

gl::ShaderLibrary withCheckPasses(const gl::ShaderLibrary& shaders, const std::string& folder) {
  std::vector<std::filesystem::path> roots{sourceRoot() / "exercises" / folder / "check"};
  roots.insert(roots.end(), shaders.roots().begin(), shaders.roots().end());
  return gl::ShaderLibrary(roots);
}

}  // namespace sf::exercises
