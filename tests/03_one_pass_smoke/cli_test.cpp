// Chapter 03's program as a user runs it: bad input (an unknown effect, an emitter outside the
// domain, a negative emission rate, a smoke grid coarser than the velocity grid) exits 2 with the
// reason; --describe lists an effect's passes, fields and bytes exactly when the scene calls for
// it; and a headless run writes a picture and a dump in which the smoke rose.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "support/npy.h"
#include "support/png.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch03_one_pass_smoke");

// Runs the program for one step with `args` at a small size, expecting exit 2 and `reason`.
void expectRefused(const std::string& args, const std::string& reason) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set resolution=16 --set smoke_resolution=16 " + args, {reason});
}
}  // namespace

TEST(Cli03, BadInputExitsTwoWithTheReason) {
  // An unknown effect, in a scene's list and as a switch: the known ones are named.
  const std::string unknown = sf::test::scratchFile("unknown.toml", "effects = [\"smoke\", \"smok\"]\n");
  expectRefused("--scene " + unknown, unknown + ":1:21: unknown effect 'smok' (did you mean 'smoke'?)");
  expectRefused("--scene " + unknown, "this chapter's effects: smoke, temperature, buoyancy, vorticity, fire, emitters");
  expectRefused("--set vorticty=true", "did you mean 'vorticity'?");

  const std::string outside = sf::test::scratchFile("outside.toml", "[[emitter]]\nx = 0.5\ny = 1.25\nradius = 0.05\n");
  expectRefused("--scene " + outside, outside + ":3:5: emitter centre (0.5, 1.25) lies outside the box");
  const std::string left = sf::test::scratchFile("left.toml", "[[emitter]]\nx = -0.1\ny = 0.5\n");
  expectRefused("--scene " + left, left + ":2:5: emitter centre (-0.1, 0.5) lies outside the box");

  for (const char* rate : {"smoke", "temperature", "fuel"}) {
    const std::string negative =
        sf::test::scratchFile(std::string(rate) + ".toml", std::string("[[emitter]]\nx = 0.5\ny = 0.1\n") + rate + " = -0.5\n");
    expectRefused("--scene " + negative, negative + ":4:");
    expectRefused("--scene " + negative, std::string("emitter ") + rate + " rate");
    expectRefused("--scene " + negative, "is negative");
  }
  const std::string radius = sf::test::scratchFile("radius.toml", "[[emitter]]\nx = 0.5\ny = 0.1\nradius = -0.05\n");
  expectRefused("--scene " + radius, "'radius' must be above zero");

  expectRefused("--set resolution=32 --set smoke_resolution=24",
                "smoke_resolution = 24 is below resolution = 32: the smoke grid must be at least as fine");
}

// The smoke grid may equal the velocity grid, or be finer without being a multiple of it.
TEST(Cli03, ASmokeGridAtOrAboveTheVelocityGridRuns) {
  for (const char* m : {"32", "48"}) {
    const auto r = runCommand(kProgram + " --headless --steps 2 --set resolution=32 --set smoke_resolution=" + m);
    EXPECT_EQ(r.exitCode, 0) << m << "\n" << r.output;
  }
}

// --describe of the same scene without and with vorticity: its two passes and its curl field
// (velocity grid, R32F, n^2 x 4 bytes) appear with it, nothing of it without, and the totals
// differ by exactly the curl's bytes. 32^2 velocity, 48^2 smoke: smoke's fields are 48x48.
TEST(Cli03, DescribeListsAnEffectsPassesFieldsAndBytesOnlyWhenItRuns) {
  auto describe = [](const std::string& effects) {
    const std::string scene =
        sf::test::scratchFile("d.toml", "effects = [" + effects + "]\n[[emitter]]\nx = 0.5\ny = 0.1\n");
    const auto r = runCommand(kProgram + " --describe --set resolution=32 --set smoke_resolution=48 --scene " + scene);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return r.output;
  };
  const std::string without = describe("\"smoke\""), with = describe("\"smoke\", \"vorticity\"");
  // 2 x 32^2 x 16 (state) + 2 x 48^2 x 4 (smoke) = 51200; + 32^2 x 4 (curl) = 55296.
  EXPECT_NE(without.find("total: 4 fields, 51200 bytes"), std::string::npos) << without;
  EXPECT_NE(with.find("total: 5 fields, 55296 bytes"), std::string::npos) << with;
  EXPECT_NE(without.find("smoke  48x48        R32F            9216"), std::string::npos) << without;
  EXPECT_NE(with.find("curl   32x32        R32F            4096"), std::string::npos) << with;
  for (const char* line : {". vorticity: curl", ". vorticity: confinement"}) {
    EXPECT_NE(with.find(line), std::string::npos) << line << "\n" << with;
    EXPECT_EQ(without.find(line), std::string::npos) << line << "\n" << without;
  }
  EXPECT_EQ(without.find("curl "), std::string::npos) << without;
  EXPECT_NE(with.find("effects running: smoke, vorticity"), std::string::npos) << with;
  EXPECT_NE(without.find("effects off: temperature, buoyancy, vorticity, fire"), std::string::npos) << without;
  // The one pass is there in both, after the forces and before the transport.
  const size_t force = with.find(". vorticity: confinement"), flow = with.find(". one pass"), carry = with.find(". smoke: advect");
  ASSERT_NE(flow, std::string::npos) << with;
  EXPECT_LT(force, flow);
  EXPECT_LT(flow, carry);
}

namespace {

struct Centre {
  double dump = 0, picture = 0;  // the smoke's centre of mass, y up, domain units
  double mass = 0;
  double t = 0;  // the time the run reached (fields.json)
};

// Runs 300 steps of an emitter at (0.5, 0.08) at 64^2 (smoke 128^2) with `effects`; the
// smoke's centre of mass from its dump, and from the PNG (grey level as weight, rows flipped).
Centre plume(const std::string& effects) {
  const std::string dir = sf::test::scratchDir();
  sf::test::writeText(dir + "/scene.toml",
                      "effects = [" + effects + "]\n[[emitter]]\nx = 0.5\ny = 0.08\nradius = 0.05\nsmoke = 1\ntemperature = 1\n");
  const auto r = runCommand(kProgram + " --headless --steps 300 --set resolution=64 --set smoke_resolution=128 --set show=smoke --scene " +
                            dir + "/scene.toml --png " + dir + "/smoke.png --dump " + dir + "/out");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  Centre c;
  std::smatch m;
  const std::string json = sf::test::readText(dir + "/out/fields.json");
  if (std::regex_search(json, m, std::regex("\"t\": ([-+0-9.eE]+)"))) c.t = std::stod(m[1]);
  EXPECT_GT(c.t, 0) << json;
  const sf::test::Npy s = sf::test::loadNpy(dir + "/out/smoke.npy");
  EXPECT_EQ(s.shape, (std::vector<size_t>{128, 128}));
  double sum = 0, sy = 0;
  for (size_t j = 0; j < 128; ++j)
    for (size_t i = 0; i < 128; ++i) sum += s.at(j, i), sy += s.at(j, i) * (j + 0.5) / 128;
  c.mass = sum / (128.0 * 128.0), c.dump = sy / sum;
  const sf::test::Png png = sf::test::loadPng(dir + "/smoke.png");
  EXPECT_TRUE(png.failure.empty()) << png.failure;
  if (!png.failure.empty()) return c;
  double w = 0, wy = 0;
  for (int row = 0; row < png.height; ++row)
    for (int x = 0; x < png.width; ++x) {
      const double grey = png.at(x, row)[0];
      w += grey, wy += grey * (png.height - row - 0.5) / png.height;
    }
  c.picture = wy / w;
  return c;
}

}  // namespace

// Without buoyancy the gas stays at rest, so the smoke stays where it is emitted: its centre of
// mass is the emitter's disk's, y = 0.08 (within 1e-3: the disk's coverage on 128 cells). With
// buoyancy (the default plume's effects) the hot gas rises and carries the smoke up: measured
// 0.149 after 300 steps (1.44 s) at 64^2 (0.105 with the first dt, 0.9 s); 0.095 asks for more
// than half of the smaller rise. The PNG
// says the same as the dump (smoke drawn grey: brightness as weight), to within a cell.
TEST(Cli03, HeadlessRunWritesAPictureInWhichTheSmokeRose) {
  const Centre still = plume("\"smoke\", \"temperature\""), rising = plume("\"smoke\", \"temperature\", \"buoyancy\", \"vorticity\"");
  std::printf("smoke's centre of mass after 300 steps: without buoyancy y = %.4f (picture %.4f), with %.4f (picture %.4f)\n",
              still.dump, still.picture, rising.dump, rising.picture);
  EXPECT_NEAR(still.dump, 0.08, 1e-3);
  EXPECT_GT(rising.dump, 0.095);
  EXPECT_NEAR(still.picture, still.dump, 1.0 / 64);
  EXPECT_NEAR(rising.picture, rising.dump, 1.0 / 64);
  EXPECT_GT(rising.picture, still.picture + 0.01);
  // The emitter adds 1 a second over its disk, pi 0.05^2 = 7.85e-3 of the domain: t of it is
  // 7.85e-3 t of smoke on average over the domain, at rest (nothing transported, nothing lost);
  // 2 % for the disk's rim on 128 cells (measured 0.25 %).
  EXPECT_NEAR(still.mass, still.t * 3.141592653589793 * 0.05 * 0.05, 2e-2 * still.mass);
}

// Without --scene the program runs its own plume at the paper's sizes (256^2 gas, 512^2 smoke),
// or, on a software renderer (llvmpipe: no GPU, as where the tests usually run), the same plume
// at 128^2 for both (scenes/plume_small.toml), said in one line; --full runs the paper's there too.
TEST(Cli03, WithoutASceneASoftwareRendererRunsTheSmallPlume) {
  const bool software = sf::test::context().info().softwareRenderer();
  const auto r = runCommand(kProgram + " --describe");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("03_one_pass_smoke: no GPU (") != std::string::npos, software) << r.output;
  if (software) {
    EXPECT_NE(r.output.find("): running plume_small.toml (128x128 cells); --full for the full-size default\n"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("smoke        128x128"), std::string::npos) << r.output;
  }
  const auto full = runCommand(kProgram + " --describe --full");
  ASSERT_EQ(full.exitCode, 0) << full.output;
  EXPECT_EQ(full.output.find("no GPU"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("state        256x256"), std::string::npos) << full.output;
  EXPECT_NE(full.output.find("smoke        512x512"), std::string::npos) << full.output;
  // Both build the plume's effects (the small scene names the ones the program's own plume runs).
  for (const char* effect : {"(smoke)", "(temperature)", "(buoyancy)", "(vorticity)"}) {
    EXPECT_NE(r.output.find(effect), std::string::npos) << effect << " in\n" << r.output;
    EXPECT_NE(full.output.find(effect), std::string::npos) << effect << " in\n" << full.output;
  }
}

// The emitters' push is an effect: --describe marks its pass with its name when a scene's
// emitter has a velocity and the effect is listed, and a list without it builds no such pass.
TEST(Cli03, TheEmittersPushIsAnEffect) {
  const std::string tables = "[[emitter]]\nx = 0.5\ny = 0.1\nradius = 0.1\nsmoke = 1\nv = 0.3\n";
  const std::string with = sf::test::scratchFile("with.toml", "effects = [\"smoke\", \"emitters\"]\n" + tables);
  const auto on = runCommand(kProgram + " --headless --describe --set resolution=16 --set smoke_resolution=16 --scene " + with);
  ASSERT_EQ(on.exitCode, 0) << on.output;
  EXPECT_NE(on.output.find(". emitters: velocity  (emitters)"), std::string::npos) << on.output;
  const std::string without = sf::test::scratchFile("without.toml", "effects = [\"smoke\"]\n" + tables);
  const auto off = runCommand(kProgram + " --headless --describe --set resolution=16 --set smoke_resolution=16 --scene " + without);
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("emitters: velocity"), std::string::npos) << off.output;
  EXPECT_NE(off.output.find(". smoke: emit  (smoke)"), std::string::npos) << "the smoke still emits its own:\n" << off.output;
}
