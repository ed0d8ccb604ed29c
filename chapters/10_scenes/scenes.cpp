#include "scenes.h"

#include <algorithm>
#include <cstring>

#include "app/errors.h"
#include "app/session.h"
#include "gl/paths.h"
#include "density_pressure.h"
#include "going_3d.h"
#include "obstacles.h"
#include "shallow_water.h"

namespace scenes {

const char* const kDefaultScene = "chapters/10_scenes/scenes/smoke_dye.toml";
const char* const kSmallScene = "chapters/10_scenes/scenes/small/smoke_dye.toml";

const std::vector<SolverEntry>& solvers() {
  static const std::vector<SolverEntry> list = {
      {"gas", Solver::Gas, "02_density_pressure"},           {"smoke", Solver::Smoke, "07_obstacles"},
      {"liquid", Solver::Liquid, "07_obstacles"},            {"shallow_water", Solver::ShallowWater, "06_shallow_water"},
      {"smoke_3d", Solver::Smoke3D, "08_going_3d"},          {"liquid_3d", Solver::Liquid3D, "08_going_3d"}};
  return list;
}

namespace {

std::string solverList() {
  std::string s;
  for (const SolverEntry& e : solvers()) s += (s.empty() ? "" : ", ") + std::string(e.name);
  return "the solvers: " + s;
}

// The chapter whose solver runs, as that chapter's own program runs it.
// [listing dispatch]
sf::app::Chapter baseChapter(Solver solver) {
  switch (solver) {
    case Solver::Gas: return density_pressure::chapter();
    case Solver::Smoke: return obstacles::chapter(obstacles::Fluid::Smoke);
    case Solver::Liquid: return obstacles::chapter(obstacles::Fluid::Liquid);
    case Solver::ShallowWater: return shallow_water::chapter();
    case Solver::Smoke3D: return going3d::chapter(going3d::Fluid::Smoke);
    case Solver::Liquid3D: return going3d::chapter(going3d::Fluid::Liquid);
  }
  throw std::logic_error("scenes: a solver without a chapter");
}
// [/listing]

}  // namespace

Solver solverOf(const sf::app::Scene& scene) {
  const toml::node* node = scene.table().get("solver");
  if (!node)
    throw sf::app::UsageError(scene.file().string() + ": no top-level `solver`: a scene of chapter 10 names the solver it runs, "
                              "e.g. solver = \"smoke\" before any table; " + solverList());
  const std::string name = scene.string(scene.table(), "solver", "");
  for (const SolverEntry& e : solvers())
    if (name == e.name) return e.solver;
  std::vector<std::string> names;
  for (const SolverEntry& e : solvers()) names.push_back(e.name);
  scene.fail(*node, "unknown solver '" + name + "' (did you mean '" + sf::app::nearest(name, names) + "'?); " + solverList());
}

Solver solverOf(int argc, char** argv) {
  std::string file = (sf::sourceRoot() / kDefaultScene).string();
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--scene") == 0 && k + 1 < argc) file = argv[k + 1];
    if (std::strncmp(argv[k], "--scene=", 8) == 0) file = argv[k] + 8;
  }
  return solverOf(sf::app::Scene::load(file));
}

sf::app::Chapter chapter(Solver solver) {
  sf::app::Chapter c = baseChapter(solver);
  const auto entry = std::find_if(solvers().begin(), solvers().end(), [&](const SolverEntry& e) { return e.solver == solver; });
  c.title = "scenes: solver " + std::string(entry->name) + ", chapter " + std::string(entry->chapter).substr(0, 2) + "'s — " + c.title;
  c.id = "10_scenes";
  c.defaultScene = kDefaultScene;
  c.smallScene = kSmallScene;
  // `solver` says what chapters 07 and 08 read from `fluid`: the one key, not two that could disagree.
  c.sceneSections.erase(std::remove(c.sceneSections.begin(), c.sceneSections.end(), "fluid"), c.sceneSections.end());
  c.sceneSections.push_back("solver");
  c.sceneNamesEveryNeed = true;
  return c;
}

Configured configure(const std::filesystem::path& file, const std::vector<std::string>& sets) {
  sf::app::Scene scene = sf::app::Scene::load(file);
  Configured c{chapter(solverOf(scene)), {}, scene};
  // As sf::app::run reads it: the declared defaults, then the scene and the --set values.
  c.chapter.declareAll(c.params);
  sf::app::applyScene(c.chapter, c.scene, c.params, sets);
  return c;
}

std::vector<std::string> gallery() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(sf::sourceRoot() / "chapters/10_scenes/scenes"))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path galleryScene(const std::string& name, bool small) {
  return sf::sourceRoot() / "chapters/10_scenes/scenes" / (small ? "small/" + name + ".toml" : name + ".toml");
}

}  // namespace scenes
