// Chapter 10's program as a learner runs it: each solver dispatched to its chapter (--describe
// names the chapter's passes), the fields listed with the effect that made them, and bad scenes
// refused at their line with exit 2: no solver, an unknown one, chapter 07's `fluid` in its
// place, an effect the solver does not offer, an effect without the one it needs, and a misspelt
// key in an effect's table (did you mean).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "scenes.h"
#include "support/run_command.h"

namespace {

std::string ch10() { return sf::test::program("ch10_scenes"); }

std::string describe(const std::string& scene) {
  const auto r = sf::test::runCommand(ch10() + " --headless --describe --scene '" + scene + "' 2>&1");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return r.output;
}

std::string gallery(const std::string& name) { return scenes::galleryScene(name, true).string(); }

}  // namespace

// The pass that only the intended chapter's solver has, for a scene of each solver.
TEST(Dispatch, EachSolverRunsItsChaptersSolver) {
  EXPECT_NE(describe(gallery("smoke_dye")).find(". one pass"), std::string::npos) << "smoke: chapter 03's one pass";
  const std::string liquid = describe(gallery("dam_break"));
  EXPECT_NE(liquid.find("splat"), std::string::npos) << liquid;
  EXPECT_EQ(liquid.find(". one pass"), std::string::npos) << liquid;
  EXPECT_TRUE(std::regex_search(describe(gallery("island_waves")), std::regex("surface"))) << "shallow water: its surface pass";
  EXPECT_TRUE(std::regex_search(describe(gallery("smoke_3d_particles")), std::regex("state +24x24x24"))) << "a 3D state";
  EXPECT_TRUE(std::regex_search(describe(gallery("liquid_3d_terrain")), std::regex("velocity new +24x24x24"))) << "the 3D liquid";
  const std::string gas = sf::test::scratchFile("gas.toml", "solver = \"gas\"\n[params]\nresolution = 32\n");
  EXPECT_NE(describe(gas).find("dt limits"), std::string::npos) << "gas: chapter 02's split passes";
}

TEST(Describe, ListsEachFieldWithTheEffectThatMadeIt) {
  const std::string out = describe(gallery("candle"));
  EXPECT_NE(out.find("effects running: smoke, temperature, buoyancy, vorticity, fire"), std::string::npos) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\n  fuel +128x128 +\\S+ +\\d+  \\(fire\\)\n"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\n  curl +64x64 +\\S+ +\\d+  \\(vorticity\\)\n"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("\n  state +64x64 +RGBA32F +65536\n"))) << "the solver's own field, nobody's\n" << out;
}

TEST(BadScene, NoSolverOrAnUnknownOneFailsWithTheList) {
  const std::string list = "the solvers: gas, smoke, liquid, shallow_water, smoke_3d, liquid_3d";
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" + sf::test::scratchFile("none.toml", "effects = [\"smoke\"]\n") + "'",
                          {"none.toml: no top-level `solver`", list});
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" + sf::test::scratchFile("smok.toml", "\nsolver = \"smok\"\n") + "'",
                          {"smok.toml:2:10", "unknown solver 'smok' (did you mean 'smoke'?)", list});
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" +
                              sf::test::scratchFile("fluid.toml", "solver = \"liquid\"\nfluid = \"liquid\"\n") + "'",
                          {"fluid.toml:2:9", "unknown section 'fluid'", "solver"});
}

TEST(BadScene, AnEffectTheSolverDoesNotOfferFailsAtItsEntryWithWhatItOffers) {
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" +
                              sf::test::scratchFile("fire.toml", "solver = \"liquid\"\neffects = [\"wall_density\", \"fire\"]\n") + "'",
                          {"fire.toml:2:28", "unknown effect 'fire'", "this chapter's effects: wall_density, projection, emitter, obstacles"});
}

TEST(BadScene, AnEffectWithoutOneItNeedsFailsAtItsEntry) {
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" +
                              sf::test::scratchFile("needs.toml", "solver = \"smoke\"\neffects = [\"smoke\", \"fire\"]\n") + "'",
                          {"needs.toml:2:21", "effect 'fire' needs temperature", "smoke, temperature, buoyancy, vorticity, fire, emitters, obstacles"});
}

TEST(BadScene, AnUnknownKeyInAnEffectsTableFailsAtItWithDidYouMean) {
  const std::string obstacle = sf::test::scratchFile(
      "radus.toml", "solver = \"smoke\"\neffects = [\"smoke\", \"obstacles\"]\n[[obstacle]]\nkind = \"circle\"\nradus = 0.1\n");
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" + obstacle + "'", {"radus.toml:5:9", "did you mean 'radius'?"});
  const std::string emitter = sf::test::scratchFile(
      "tempature.toml", "solver = \"smoke\"\neffects = [\"smoke\", \"temperature\"]\n[[emitter]]\nx = 0.5\ny = 0.1\ntempature = 1\n");
  sf::test::expectRefused(ch10() + " --headless --describe --scene '" + emitter + "'", {"tempature.toml:6:13", "did you mean 'temperature'?"});
}
