// The read budget of chapter 06's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h): the small
// waves scene as the program runs it on a machine without a GPU (the particles, the splat by
// method=auto, the gather here, each particle's mass its height), with each splat method and the
// Euler move, without the wall correction, and the eulerian variant with each velocity scheme
// (MacCormack with and without its limiter) and continuity form, on the wet dam break.
#include <gtest/gtest.h>

#include "shallow_water.h"
#include "support/read_count.h"
#include "support/solver_fixture.h"

using namespace shallow_water;

namespace {

struct Fixture : sf::test::SceneFixture<ShallowWater, chapter> {
  Fixture(const std::string& sceneFile, std::vector<std::string> sets)
      : SceneFixture("chapters/06_shallow_water/scenes/", sets, sceneFile) {}
};

void expectDeclaredAsCounted(const std::string& scene, const std::vector<std::string>& sets) {
  Fixture f(scene, sets);
  f.shaders = sf::test::countingLibrary();
  auto sim = f.make();
  std::string label = scene;
  for (const auto& s : sets) label += ", " + s;
  sf::test::expectDeclaredAsCounted(sf::test::countStepReads(*sim), label);
}

}  // namespace

TEST(ReadBudget, EveryPassOfTheParticlesDeclaresWhatItReads) {
  expectDeclaredAsCounted("waves_small.toml", {});
  for (const std::string method : {"rasterizer", "atomics", "gather"}) expectDeclaredAsCounted("waves_small.toml", {"method=" + method});
  expectDeclaredAsCounted("waves_small.toml", {"integrator=euler", "wall_correction=false"});
}

TEST(ReadBudget, EveryPassOfTheEulerianVariantDeclaresWhatItReads) {
  for (const std::string continuity : {"advective", "conservative"}) {
    expectDeclaredAsCounted("dam_break_wet_small.toml", {"solver=eulerian", "continuity=" + continuity});
    expectDeclaredAsCounted("dam_break_wet_small.toml", {"solver=eulerian", "velocity_scheme=maccormack", "continuity=" + continuity});
  }
  expectDeclaredAsCounted("dam_break_wet_small.toml", {"solver=eulerian", "velocity_scheme=maccormack", "limiter=false"});
}
