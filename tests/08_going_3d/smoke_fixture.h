// What chapter 08's smoke tests build their solvers from: the chapter's parameters and effects as
// the program declares them, on a small cube (16^3 unless a test says otherwise), every effect off
// unless named, an optional scene given as text, then more --sets.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "going_3d.h"
#include "smoke_3d.h"
#include "support/gl_environment.h"

namespace sf::test::ch08 {

struct SmokeFixture {
  app::Registry params;
  app::Scene scene;
  gl::ShaderLibrary shaders = gl::ShaderLibrary::reference();

  // `sceneText`: a scene's TOML ("" for none); `sets` after it, as --set comes after --scene.
  explicit SmokeFixture(std::vector<std::string> sets = {}, const std::string& sceneText = "") {
    const app::Chapter chapter = going3d::chapter();
    chapter.declareAll(params);
    params.assign("resolution=16");
    for (const auto& e : going3d::effectSpecs()) params.assign(e.name + "=false");
    if (!sceneText.empty()) {
      scene = app::Scene::parse(sceneText, "test_scene.toml");
      app::applySceneEffects(scene, chapter.effects, params);
      scene.applyParams(params);
    }
    for (const auto& s : sets) params.assign(s);
  }
  std::unique_ptr<going3d::Smoke3D> make(std::uint64_t seed = 1) {
    return std::make_unique<going3d::Smoke3D>(app::Setup{params, shaders, scene, seed, context().info()});
  }
};

// Runs the pass of that name alone (it must be in the solver's list).
inline void runPass(going3d::Smoke3D& sim, const std::string& name) {
  for (const gl::Pass& p : sim.passes().passes())
    if (p.name == name) return p.run();
  ADD_FAILURE() << "no pass '" << name << "' in the solver's list";
}

}  // namespace sf::test::ch08
