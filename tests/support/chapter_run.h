// A chapter as its program runs it, for tests that step a whole Session (the physics tests of
// chapters 05 and 06): the chapter's parameters and effects declared, the scene with its
// `effects` and [params], then `sets` as --set would. `Solver` is the chapter's solver class,
// which sim() hands back for the test to read.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/effects.h"
#include "app/session.h"
#include "support/gl_environment.h"

namespace sf::test {

template <class Solver>
struct ChapterRun {
  app::Chapter chapter;
  app::Registry params;
  app::Scene scene;
  std::unique_ptr<app::Session> session;

  ChapterRun(app::Chapter c, app::Scene s, const std::vector<std::string>& sets, std::uint64_t seed)
      : chapter(std::move(c)), scene(std::move(s)) {
    chapter.declareAll(params);
    app::applySceneEffects(scene, chapter.effects, params);
    scene.applyParams(params);
    for (const auto& set : sets) params.assign(set);
    session = std::make_unique<app::Session>(chapter, params, scene, gl::ShaderLibrary::reference(), seed, context());
  }
  Solver& sim() { return static_cast<Solver&>(session->sim()); }
  int n() { return sim().width(); }
  void step() { session->step(); }
  // Steps until the solver's clock reaches t (the step that passes it is the last).
  void runUntil(double t) {
    while (sim().time() < t) step();
  }
  // The stats column `name` of the solver as it stands (NaN, and a failure, when there is none).
  double stat(const std::string& name) {
    for (const auto& [key, value] : sim().diagnose().extra)
      if (key == name) return value;
    ADD_FAILURE() << "no stats column " << name;
    return std::nan("");
  }
};

}  // namespace sf::test
