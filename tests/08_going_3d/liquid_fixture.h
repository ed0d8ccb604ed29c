// What chapter 08's liquid tests build their solvers from: the liquid's parameters and effects
// as the program declares them (going3d::chapter(Fluid::Liquid)), on a small cube (16^3 unless a
// test says otherwise), every effect off unless the scene or a --set names it, a scene given as
// text, then more --sets.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "going_3d.h"
#include "liquid_3d.h"
#include "support/gl_environment.h"

namespace sf::test::ch08 {

struct LiquidFixture {
  app::Registry params;
  app::Scene scene;
  gl::ShaderLibrary shaders = gl::ShaderLibrary::reference();

  explicit LiquidFixture(const std::string& sceneText, std::vector<std::string> sets = {}) {
    const app::Chapter chapter = going3d::chapter(going3d::Fluid::Liquid);
    chapter.declareAll(params);
    params.assign("resolution=16");
    for (const auto& e : going3d::liquidEffectSpecs()) params.assign(e.name + "=false");
    scene = app::Scene::parse("fluid = \"liquid\"\n" + sceneText, "test_scene.toml");
    app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& s : sets) params.assign(s);
  }
  std::unique_ptr<going3d::Liquid3D> make(std::uint64_t seed = 1) {
    return std::make_unique<going3d::Liquid3D>(app::Setup{params, shaders, scene, seed, context().info()});
  }
};

// Runs the pass of that name alone (it must be in the solver's list).
inline void runLiquidPass(going3d::Liquid3D& sim, const std::string& name) {
  for (const gl::Pass& p : sim.passes().passes())
    if (p.name == name) return p.run();
  ADD_FAILURE() << "no pass '" << name << "' in the solver's list";
}

// A pool over the floor to `depth`, as a scene's text.
inline std::string poolScene(double depth) {
  return "[[liquid]]\nkind = \"box\"\nx0 = 0.0\ny0 = 0.0\nz0 = 0.0\nx1 = 1.0\ny1 = " + std::to_string(depth) + "\nz1 = 1.0\n";
}

// A terrain of one bump and a stone, as a scene's text (the effect switched on).
inline const char* kObstacleScene =
    "[terrain]\nbase = 0.1\n[[terrain.bump]]\nx = 0.3\nz = 0.6\nheight = 0.15\nwidth = 0.2\n"
    "[stone]\nx = 0.6\ny = 0.35\nz = 0.45\nradius = 0.15\n";

}  // namespace sf::test::ch08
