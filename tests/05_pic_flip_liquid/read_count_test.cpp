// The read budget of chapter 05's passes (gl::Reads, printed by --describe) against an
// independent count from the shaders the solver runs (tests/support/read_count.h): the small
// dam break as the program runs it on a machine without a GPU (the splat by method=auto, the
// gather here), with each splat method, each pressure form (the eos reads rho_t at the cell as
// well), without rho_walls, with the Euler move (one sample of u^{n+1} where RK2 takes two), with
// the projection effect, and the pour (an emitter's pass reads nothing on the GPU).
#include <gtest/gtest.h>

#include "pic_flip.h"
#include "support/read_count.h"
#include "support/solver_fixture.h"

using namespace pic_flip;

namespace {

struct Fixture : sf::test::SceneFixture<PicFlip, chapter> {
  Fixture(const std::string& sceneFile, std::vector<std::string> sets)
      : SceneFixture("chapters/05_pic_flip_liquid/scenes/", sets, sceneFile) {}
};

// `steps` first (the pour starts with an empty box: its particles come from the first step's emit).
void expectDeclaredAsCounted(const std::string& scene, const std::vector<std::string>& sets, int steps = 0) {
  Fixture f(scene, sets);
  f.shaders = sf::test::countingLibrary();
  auto sim = f.make();
  for (int k = 0; k < steps; ++k) sim->step();
  std::string label = scene;
  for (const auto& s : sets) label += ", " + s;
  sf::test::expectDeclaredAsCounted(sf::test::countStepReads(*sim), label);
}

}  // namespace

TEST(ReadBudget, EveryPassOfTheDamBreakDeclaresWhatItReads) {
  expectDeclaredAsCounted("dam_break_small.toml", {});
  for (const std::string method : {"rasterizer", "atomics", "gather"}) expectDeclaredAsCounted("dam_break_small.toml", {"method=" + method});
  expectDeclaredAsCounted("dam_break_small.toml", {"pressure=paper", "integrator=euler", "wall_density=false"});
  expectDeclaredAsCounted("dam_break_small.toml", {"projection=true", "jacobi=3"});
  expectDeclaredAsCounted("pour_small.toml", {}, 3);
}
