// A chapter's solver built as its program builds it: the chapter's parameters at their
// defaults (on a 64^2 grid, small enough for tests), changed by "name=value" strings.
// ChapterFixture is the fixture of a test that needs nothing more; SceneFixture the one of a
// chapter whose scenes switch its effects on.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/simulation.h"
#include "support/gl_environment.h"

namespace sf::test {

template <class Solver>
struct SolverFixture {
  app::Registry params;
  app::Scene scene;
  gl::ShaderLibrary shaders = gl::ShaderLibrary::reference();

  SolverFixture(void (*declare)(app::Registry&), const std::vector<std::string>& sets) {
    declare(params);
    params.assign("resolution=64");
    for (const auto& s : sets) params.assign(s);
  }
  std::unique_ptr<Solver> make(std::uint64_t seed = 1) {
    return std::make_unique<Solver>(app::Setup{params, shaders, scene, seed, context().info()});
  }
};

// The fixture of a chapter's tests: `using Fixture = sf::test::ChapterFixture<HelloGrid, declareParameters>;`
template <class Solver, void (*declare)(app::Registry&)>
struct ChapterFixture : SolverFixture<Solver> {
  explicit ChapterFixture(std::vector<std::string> sets = {}) : SolverFixture<Solver>(declare, sets) {}
};

// The fixture of a chapter whose solver a scene assembles from effects: its parameters and
// effects declared, then the scene `sceneFile` (a name in `sceneDir`, or an absolute path) when
// given, its effects switched on and its [params] applied, then `sets`, as the program applies
// --set after the scene.
template <class Solver, app::Chapter (*chapter)()>
struct SceneFixture : SolverFixture<Solver> {
  SceneFixture(const std::string& sceneDir, const std::vector<std::string>& sets, const std::string& sceneFile)
      : SolverFixture<Solver>(declareAll, {}) {
    if (!sceneFile.empty()) {
      this->scene = app::Scene::load(sceneFile[0] == '/' ? sceneFile : sceneDir + sceneFile);
      app::applySceneEffects(this->scene, chapter().effects, this->params);
      this->scene.applyParams(this->params);
    }
    for (const auto& s : sets) this->params.assign(s);
  }
  static void declareAll(app::Registry& p) { chapter().declareAll(p); }
};

}  // namespace sf::test
