// The read budget of chapter 08's volume and particle passes (gl::Reads, printed by --describe as
// "reads N texels a cell") against an independent count from the shaders each solver runs
// (tests/support/read_count.h, which counts a layered pass's reads in the cell (i, j, k) of the
// layer each fragment was drawn into, and a trilinear sample as its eight texels): the smoke with
// every effect, a pushing emitter and passive particles, in both continuity forms; the liquid
// with the walls' density, the obstacles and an emitter, by each splat method, and with the Euler
// move (one sample of u^{n+1} where RK2 takes two), without the walls' density and with the
// paper's pressure (which reads no density at the cell itself).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "liquid_fixture.h"
#include "smoke_fixture.h"
#include "splat_3d.h"
#include "support/read_count.h"

using sf::test::ch08::LiquidFixture;
using sf::test::ch08::SmokeFixture;

namespace {

std::string labelOf(const std::string& what, const std::vector<std::string>& sets) {
  std::string label = what;
  for (const auto& s : sets) label += ", " + s;
  return label;
}

// Every effect, an emitter that pushes the gas (its velocity pass), and particles.
const char* kSmokeScene =
    "effects = [\"smoke\", \"temperature\", \"buoyancy\"]\n"
    "[[emitter]]\nx = 0.5\ny = 0.2\nz = 0.4\nradius = 0.15\nsmoke = 1\ntemperature = 1\nv = 0.3\n";

void expectSmokeAsCounted(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"particles=500"};
  all.insert(all.end(), sets.begin(), sets.end());
  SmokeFixture f(all, kSmokeScene);
  f.shaders = sf::test::countingLibrary();
  auto sim = f.make();
  sim->step();  // the emitters have put smoke and heat in: every pass has something to read
  const std::vector<sf::test::PassReads> reads = sf::test::countVolumeStepReads(*sim);
  EXPECT_EQ(reads.size(), 8u) << "smoke: emit, temperature: emit, the velocity emitter, buoyancy, one pass, two advections, particles";
  sf::test::expectDeclaredAsCounted(reads, labelOf("smoke", sets));
}

// A column of liquid beside the stone over the terrain, and a jet pouring in.
const std::string kLiquidScene = std::string("effects = [\"wall_density\", \"obstacles\", \"emitter\"]\n") +
                                 "[[liquid]]\nkind = \"box\"\nx0 = 0.0\ny0 = 0.2\nz0 = 0.0\nx1 = 0.4\ny1 = 0.7\nz1 = 1.0\n" +
                                 "[[emitter]]\nx = 0.1\ny = 0.8\nz = 0.5\nradius = 0.1\nu = 1.0\nrate = 2000\n" +
                                 sf::test::ch08::kObstacleScene;

void expectLiquidAsCounted(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"particles=2000", "max_particles=4096"};
  all.insert(all.end(), sets.begin(), sets.end());
  LiquidFixture f(kLiquidScene, all);
  f.shaders = sf::test::countingLibrary();
  auto sim = f.make();
  for (int s = 0; s < 3; ++s) sim->step();  // the grid splatted and the jet pouring
  sf::test::expectDeclaredAsCounted(sf::test::countVolumeStepReads(*sim), labelOf("liquid", sets));
}

}  // namespace

TEST(ReadBudget, EveryPassOfTheSmokeDeclaresWhatItReads) {
  expectSmokeAsCounted({});
  expectSmokeAsCounted({"continuity=conservative", "precision=fp16"});
}

TEST(ReadBudget, EveryPassOfTheLiquidDeclaresWhatItReads) {
  expectLiquidAsCounted({"method=rasterizer"});
  const auto atomics = splatting::atomicsSupport(sf::test::context().info());
  if (atomics.compute) expectLiquidAsCounted({"method=atomics"});
  expectLiquidAsCounted({"method=rasterizer", "integrator=euler", "wall_density=false", "pressure=paper"});
}
