// The read budget of chapter 07's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h), in both
// fluids: the smoke past the cylinder (the program's default scene, its small version: the
// cylinder on a path, so that its field is drawn and read each step), the metaballs and the
// mask (whose jump flood reads on the first step only); the liquid round the dragged paddle (on
// its path) and over the terrain (still: its field, made when the solver was, is not drawn
// again, and its passes read nothing), each with the gradient by differences and analytic.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "gl/paths.h"
#include "obstacles.h"
#include "support/gl_environment.h"
#include "support/read_count.h"

using namespace obstacles;

namespace {

void expectDeclaredAsCounted(Fluid fluid, const std::string& scene, const std::vector<std::string>& sets = {}) {
  sf::app::Chapter chapter = obstacles::chapter(fluid);
  sf::app::Registry params;
  chapter.declareAll(params);
  const sf::app::Scene loaded = sf::app::Scene::load((sf::sourceRoot() / "chapters/07_obstacles/scenes" / scene).string());
  sf::app::applySceneEffects(loaded, chapter.effects, params);
  loaded.applyParams(params);
  for (const auto& s : sets) params.assign(s);
  const sf::gl::ShaderLibrary shaders = sf::test::countingLibrary();
  auto sim = chapter.create(sf::app::Setup{params, shaders, loaded, 1, sf::test::context().info()});
  std::string label = scene;
  for (const auto& s : sets) label += ", " + s;
  sf::test::expectDeclaredAsCounted(sf::test::countStepReads(*sim), label);
}

}  // namespace

TEST(ReadBudget, EveryPassOfTheSmokeDeclaresWhatItReads) {
  for (const std::string gradient : {"fd", "analytic"})
    expectDeclaredAsCounted(Fluid::Smoke, "smoke_past_cylinder_small.toml", {"obstacle_gradient=" + gradient});
  expectDeclaredAsCounted(Fluid::Smoke, "metaballs_small.toml");
  expectDeclaredAsCounted(Fluid::Smoke, "mask.toml");
}

TEST(ReadBudget, EveryPassOfTheLiquidDeclaresWhatItReads) {
  for (const std::string gradient : {"fd", "analytic"}) {
    expectDeclaredAsCounted(Fluid::Liquid, "paddle_small.toml", {"obstacle_gradient=" + gradient});
    expectDeclaredAsCounted(Fluid::Liquid, "liquid_over_terrain_small.toml", {"obstacle_gradient=" + gradient});
  }
}

// The comparison itself: a pass that drew and read other than it declares fails, whichever kind
// differs; one that drew nothing and read nothing (its field unchanged) passes.
TEST(ReadBudget, TheComparisonFailsAPassThatDrewAndReadOtherThanItDeclares) {
  const sf::test::PassReads fewer{"field", 5, 4, {5, 0, 0, 0}, {4, 0, 0, 0}, 1};
  EXPECT_NONFATAL_FAILURE(sf::test::expectDeclaredAsCounted({fewer}, "fewer"), "declares 5 texels a cell, and its shaders read 4");
  const sf::test::PassReads particles{"move", 0, 0, {0, 0, 8, 4}, {0, 0, 8, 5}, 0};
  EXPECT_NONFATAL_FAILURE(sf::test::expectDeclaredAsCounted({particles}, "move"), "declares 4 buffer values a particle");
  const sf::test::PassReads undeclared{"silent", -1, 0, {-1, -1, -1, -1}, {0, 0, 0, 0}, 1};
  EXPECT_NONFATAL_FAILURE(sf::test::expectDeclaredAsCounted({undeclared}, "silent"), "declares no read budget");
  const sf::test::PassReads unchanged{"field", 5, 0, {5, 0, 0, 0}, {0, 0, 0, 0}, 0};
  sf::test::expectDeclaredAsCounted({unchanged}, "unchanged");
}
