// Effects (common/app/effects.h) on a fake chapter (effects_probe.h) whose effects each add one
// named pass and one named field: which effects run, what the registry and the scene say, and
// that the solver builds the passes and fields of the running effects and of no others.
// The expected lists, bytes and file:line:column below are worked out by hand from the probe.
#include <algorithm>
#include <functional>
#include <gtest/gtest.h>
#include <set>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/errors.h"
#include "app/session.h"
#include "common/effects_probe.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "support/error_message.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using sf::app::EffectSpec;
using sf::app::Registry;
using sf::app::Scene;
using sf::app::Session;
using Names = std::vector<std::string>;

namespace {

// The probe chapter's registry as a run declares it: its own parameters, then the effects'.
Registry probeRegistry() {
  Registry r;
  effects_probe::chapter().declare(r);
  sf::app::declareEffects(r, effects_probe::specs());
  return r;
}

// Switches exactly `on` on, every other effect off.
void switchOn(Registry& r, const std::set<std::string>& on) {
  for (const auto& e : effects_probe::specs()) r.setNumber(e.name, on.count(e.name) ? 1 : 0);
}

Names active(const Registry& r) { return sf::app::activeEffects(effects_probe::specs(), r); }

std::string usageMessageOf(const std::function<void()>& f) { return sf::test::messageOf<sf::app::UsageError>(f); }

std::string logicMessageOf(const std::function<void()>& f) { return sf::test::messageOf<std::logic_error>(f); }

// Runs the probe chapter's program in this process (as sf::app::run), returns its exit code and stdout.
int runProbe(std::vector<std::string> args, std::string* out) {
  args.insert(args.begin(), "effects_probe");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  static const sf::app::Chapter chapter = effects_probe::chapter();
  const int code = sf::app::run(int(argv.size()), argv.data(), chapter);
  *out = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  sf::test::context().makeCurrent();  // run() made and dropped its own headless context
  return code;
}

// The value --list-params prints for `name` ("true", "2"...), "" when the line is missing.
std::string listedValue(const std::string& listing, const std::string& name) {
  const size_t at = listing.find("\n" + name + " (");
  const std::string line = listing.substr(at == std::string::npos ? 0 : at + 1, listing.find('\n', at + 1) - at - 1);
  if (line.rfind(name + " (", 0) != 0) return "";
  const size_t eq = line.find(" = ");
  return line.substr(eq + 3, line.find("  default") - eq - 3);
}

struct Built {
  Names passes;
  std::multiset<std::string> fields;
  size_t bytes = 0;
};

Built build(Registry& params) {
  const sf::app::Chapter chapter = effects_probe::chapter();
  Session session(chapter, params, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  Built b;
  b.passes = session.sim().passes().names();
  for (const auto& f : session.solverFields()) b.fields.insert(f.name), b.bytes += f.bytes;
  return b;
}

}  // namespace

TEST(Effects, DeclaresASwitchPerEffectThenItsParametersGroupedUnderIt) {
  const Registry r = probeRegistry();
  Names order;
  for (const auto& p : r.all()) order.push_back(p.name);
  EXPECT_EQ(order, (Names{"resolution", "alpha", "alpha_gain", "beta", "gamma", "delta", "delta_rate"}));
  for (const char* name : {"alpha", "beta", "gamma", "delta"}) {
    const auto& p = r.param(name);
    EXPECT_EQ(p.type, sf::app::ParamType::Bool) << name;
    EXPECT_TRUE(p.rebuild) << name << ": switching an effect changes the pass list";
    EXPECT_EQ(p.group, "effects") << name;
  }
  EXPECT_TRUE(r.b("alpha")) << "on by default";
  EXPECT_FALSE(r.b("delta"));
  EXPECT_EQ(r.param("gamma").help, "needs beta, and through it alpha");
  EXPECT_EQ(r.param("alpha_gain").group, "alpha");
  EXPECT_EQ(r.param("delta_rate").group, "delta");
  EXPECT_EQ(r.param("resolution").group, "") << "the chapter's own";
}

TEST(Effects, DeclaringANeedThatIsUnknownOrListedAfterIsAProgrammingError) {
  Registry r;
  std::string msg = logicMessageOf([&] { sf::app::declareEffects(r, {{"fire", "", {"fuel"}, false, nullptr}}); });
  EXPECT_NE(msg.find("fire needs 'fuel', which is not one of the effects"), std::string::npos) << msg;
  Registry r2;
  msg = logicMessageOf(
      [&] { sf::app::declareEffects(r2, {{"fire", "", {"smoke"}, false, nullptr}, {"smoke", "", {}, false, nullptr}}); });
  EXPECT_NE(msg.find("fire needs smoke, listed after it"), std::string::npos) << msg;
  Registry r3;
  msg = logicMessageOf([&] { sf::app::declareEffects(r3, {{"loop", "", {"loop"}, false, nullptr}}); });
  EXPECT_NE(msg.find("loop needs loop, listed after it"), std::string::npos) << "an effect cannot need itself: " << msg;
  Registry r4;
  r4.addFloat("smoke", 0, 0, 1, "", "a chapter parameter of the same name");
  msg = logicMessageOf([&] { sf::app::declareEffects(r4, {{"smoke", "", {}, false, nullptr}}); });
  EXPECT_NE(msg.find("already declared"), std::string::npos) << msg;
}

TEST(Effects, TheRunningOnesAreTheSwitchedOnAndAllTheyNeedInListOrder) {
  Registry r = probeRegistry();
  EXPECT_EQ(active(r), (Names{"alpha"})) << "the defaults";
  switchOn(r, {});
  EXPECT_EQ(active(r), Names{});
  switchOn(r, {"beta"});
  EXPECT_EQ(active(r), (Names{"alpha", "beta"}));
  switchOn(r, {"gamma"});
  EXPECT_EQ(active(r), (Names{"alpha", "beta", "gamma"})) << "gamma needs beta needs alpha: the closure goes two links";
  switchOn(r, {"delta", "gamma"});
  EXPECT_EQ(active(r), (Names{"alpha", "beta", "gamma", "delta"})) << "in the list's order";
  switchOn(r, {"delta"});
  EXPECT_EQ(active(r), (Names{"delta"}));
}

TEST(Effects, NeededByNamesTheRunningEffectsThatPulledOneIn) {
  Registry r = probeRegistry();
  const auto specs = effects_probe::specs();
  switchOn(r, {"gamma"});
  EXPECT_EQ(sf::app::neededBy(specs, r, "beta"), "gamma");
  EXPECT_EQ(sf::app::neededBy(specs, r, "alpha"), "beta");
  EXPECT_EQ(sf::app::neededBy(specs, r, "gamma"), "") << "switched on itself";
  EXPECT_EQ(sf::app::neededBy(specs, r, "delta"), "") << "does not run";
  switchOn(r, {"gamma", "beta"});
  EXPECT_EQ(sf::app::neededBy(specs, r, "beta"), "") << "runs because it is switched on";

  // Two that need the same one, both named.
  const std::vector<EffectSpec> shared = {
      {"smoke", "", {}, false, nullptr}, {"buoyancy", "", {"smoke"}, false, nullptr}, {"fire", "", {"smoke"}, false, nullptr}};
  Registry s;
  sf::app::declareEffects(s, shared);
  s.set("buoyancy", "true");
  s.set("fire", "true");
  EXPECT_EQ(sf::app::neededBy(shared, s, "smoke"), "buoyancy, fire");
  s.set("buoyancy", "false");
  EXPECT_EQ(sf::app::neededBy(shared, s, "smoke"), "fire") << "a switched-off effect pulls nothing in";
}

TEST(EffectsScene, ItsListSwitchesOnExactlyTheListedOnes) {
  Registry r = probeRegistry();
  const Scene scene = Scene::load(sf::test::scratchFile("scene.toml", "effects = [\"delta\", \"beta\"]\n"));
  sf::app::applySceneEffects(scene, effects_probe::specs(), r);
  EXPECT_FALSE(r.b("alpha")) << "on by default, but not in the list";
  EXPECT_TRUE(r.b("beta"));
  EXPECT_FALSE(r.b("gamma"));
  EXPECT_TRUE(r.b("delta"));
  EXPECT_EQ(active(r), (Names{"alpha", "beta", "delta"})) << "alpha still runs: beta needs it";

  Registry untouched = probeRegistry();
  untouched.set("delta", "true");
  sf::app::applySceneEffects(Scene::load(sf::test::scratchFile("scene.toml", "[params]\nresolution = 8\n")),
                             effects_probe::specs(), untouched);
  EXPECT_TRUE(untouched.b("alpha")) << "without the key nothing changes";
  EXPECT_TRUE(untouched.b("delta"));

  Registry none = probeRegistry();
  sf::app::applySceneEffects(Scene::load(sf::test::scratchFile("scene.toml", "effects = []\n")), effects_probe::specs(), none);
  EXPECT_EQ(active(none), Names{}) << "an empty list: the bare solver";
}

TEST(EffectsScene, AnUnknownNameFailsAtItsLineWithTheNearestAndTheKnownList) {
  Registry r = probeRegistry();
  const std::string file = sf::test::scratchFile("scene.toml", "# two effects\neffects = [\"alpha\", \"gama\"]\n");
  const Scene scene = Scene::load(file);
  const std::string msg = usageMessageOf([&] { sf::app::applySceneEffects(scene, effects_probe::specs(), r); });
  EXPECT_EQ(msg, scene.file().string() +
                     ":2:21: unknown effect 'gama' (did you mean 'gamma'?); this chapter's effects: alpha, beta, gamma, delta");
  EXPECT_TRUE(r.b("alpha")) << "a failed list changes nothing";
}

TEST(EffectsScene, NotAnArrayOrNotAStringFailsAtItsLine) {
  Registry r = probeRegistry();
  const Scene notArray = Scene::load(sf::test::scratchFile("scene.toml", "effects = \"gamma\"\n"));
  std::string msg = usageMessageOf([&] { sf::app::applySceneEffects(notArray, effects_probe::specs(), r); });
  EXPECT_EQ(msg.rfind(notArray.file().string() + ":1:11: 'effects' must be an array of effect names", 0), 0u) << msg;
  EXPECT_NE(msg.find("this chapter's effects: alpha, beta, gamma, delta"), std::string::npos) << msg;

  const Scene notString = Scene::load(sf::test::scratchFile("scene.toml", "effects = [\"alpha\", 3]\n"));
  msg = usageMessageOf([&] { sf::app::applySceneEffects(notString, effects_probe::specs(), r); });
  EXPECT_EQ(msg.rfind(notString.file().string() + ":1:21: an entry of 'effects' must be an effect's name", 0), 0u) << msg;
  EXPECT_NE(msg.find("this chapter's effects: alpha, beta, gamma, delta"), std::string::npos) << msg;
}

TEST(EffectsScene, AChapterWithoutEffectsRefusesTheKey) {
  Registry r;
  const Scene scene = Scene::load(sf::test::scratchFile("scene.toml", "\neffects = [\"vorticity\"]\n"));
  const std::string msg = usageMessageOf([&] { sf::app::applySceneEffects(scene, {}, r); });
  EXPECT_EQ(msg.rfind(scene.file().string() + ":2:11: 'effects': this chapter has no effects", 0), 0u) << msg;
}

// Declared defaults, then the scene's list, then [params], then --set: each later one wins.
TEST(EffectsScene, TheListThenParamsThenSetAsTheProgramReadsThem) {
  const std::string scene = sf::test::scratchFile("scene.toml",
                                                  "effects = [\"delta\"]\n"
                                                  "[params]\nbeta = true\ngamma = true\n");
  std::string out;
  ASSERT_EQ(runProbe({"--scene", scene, "--set", "gamma=false", "--list-params"}, &out), 0) << out;
  EXPECT_EQ(listedValue(out, "alpha"), "false") << "on by default, off since the list leaves it out\n" << out;
  EXPECT_EQ(listedValue(out, "beta"), "true") << "[params] comes after the list\n" << out;
  EXPECT_EQ(listedValue(out, "gamma"), "false") << "--set comes after [params]\n" << out;
  EXPECT_EQ(listedValue(out, "delta"), "true") << "the list\n" << out;

  ASSERT_EQ(runProbe({"--scene", scene, "--set", "delta=false", "--list-params"}, &out), 0) << out;
  EXPECT_EQ(listedValue(out, "delta"), "false") << "--set comes after the list\n" << out;
  EXPECT_NE(out.find("alpha (bool) = false  default true  range true|false  [rebuilds]  [effect: switches alpha on or off]"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("delta_rate (int) = 2  default 2  range [0, 5] 1/s  [effect delta's parameter]"), std::string::npos) << out;

  // The same precedence reaches the solver: --describe lists the passes it built.
  ASSERT_EQ(runProbe({"--scene", scene, "--describe"}, &out), 0) << out;
  // (each effect's pass marked with the effect that added it)
  EXPECT_NE(out.find("1. flow\n  2. gamma  (gamma)\n  3. delta  (delta)\n  4. alpha  (alpha)\n  5. beta  (beta)\n"), std::string::npos)
      << out;
}

TEST(EffectsScene, TheProgramExitsTwoOnABadListOrAKeyForAChapterWithoutEffects) {
  std::string out;
  EXPECT_EQ(runProbe({"--scene", sf::test::scratchFile("scene.toml", "effects = [\"omega\"]\n"), "--describe"}, &out), 2);
  EXPECT_NE(out.find("unknown effect 'omega'"), std::string::npos) << out;
  EXPECT_NE(out.find("this chapter's effects: alpha, beta, gamma, delta"), std::string::npos) << out;

  sf::app::Chapter plain = effects_probe::chapter();
  plain.effects.clear();
  std::string arg0 = "plain", flag = "--scene", file = sf::test::scratchFile("scene.toml", "effects = [\"alpha\"]\n"),
              list = "--list-params";
  std::vector<char*> argv = {arg0.data(), flag.data(), file.data(), list.data()};
  testing::internal::CaptureStderr();
  const int code = sf::app::run(int(argv.size()), argv.data(), plain);
  out = testing::internal::GetCapturedStderr();
  sf::test::context().makeCurrent();
  EXPECT_EQ(code, 2);
  EXPECT_NE(out.find("this chapter has no effects"), std::string::npos) << out;
}

TEST(EffectsSolver, AllOnBuildsEveryPassStageByStage) {
  Registry r = probeRegistry();
  switchOn(r, {"alpha", "beta", "gamma", "delta"});
  const Built b = build(r);
  EXPECT_EQ(b.passes, (Names{"flow", "gamma", "delta", "alpha", "beta"})) << "stage Early, then Late; in list order within one";
  EXPECT_EQ(b.bytes, effects_probe::baseBytes(16) + 4 * effects_probe::kEffectFieldBytes);
}

// For every effect: without it, none of its passes and none of its fields (by name and in the
// byte total), with all the others that can run without it; with it alone, its own and its needs'.
TEST(EffectsSolver, AnEffectThatDoesNotRunHasNoPassAndNoField) {
  const auto specs = effects_probe::specs();
  for (const auto& e : specs) {
    SCOPED_TRACE(e.name);
    // Every effect whose running does not need e.
    Registry r = probeRegistry();
    std::set<std::string> others;
    for (const auto& o : specs) {
      switchOn(r, {o.name});
      const Names with = active(r);
      if (std::find(with.begin(), with.end(), e.name) == with.end()) others.insert(o.name);
    }
    switchOn(r, others);
    Built without = build(r);
    EXPECT_EQ(std::count(without.passes.begin(), without.passes.end(), e.name), 0);
    EXPECT_EQ(without.fields.count(e.name + "_field"), 0u);
    EXPECT_EQ(without.passes.size(), 1 + others.size()) << "flow and the others' passes";
    EXPECT_EQ(without.bytes, effects_probe::baseBytes(16) + others.size() * effects_probe::kEffectFieldBytes);

    switchOn(r, {e.name});
    const Names running = active(r);
    Built with = build(r);
    EXPECT_EQ(std::count(with.passes.begin(), with.passes.end(), e.name), 1);
    EXPECT_EQ(with.fields.count(e.name + "_field"), 1u);
    for (const auto& o : specs) {
      const bool runs = std::find(running.begin(), running.end(), o.name) != running.end();
      EXPECT_EQ(with.fields.count(o.name + "_field"), runs ? 1u : 0u) << o.name;
    }
    EXPECT_EQ(with.bytes, effects_probe::baseBytes(16) + running.size() * effects_probe::kEffectFieldBytes);
  }
}

TEST(EffectsSolver, ASwitchChangedBeforeARebuildChangesThePassesAndFields) {
  Registry r = probeRegistry();
  const sf::app::Chapter chapter = effects_probe::chapter();
  Session session(chapter, r, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  EXPECT_EQ(session.sim().passes().names(), (Names{"flow", "alpha"}));
  r.set("delta", "true");
  session.rebuild();
  EXPECT_EQ(session.sim().passes().names(), (Names{"flow", "delta", "alpha"}));
  size_t deltaFields = 0;
  for (const auto& f : session.solverFields()) deltaFields += f.name == "delta_field";
  EXPECT_EQ(deltaFields, 1u);
  r.set("alpha", "false");
  r.set("delta", "false");
  session.rebuild();
  EXPECT_EQ(session.sim().passes().names(), (Names{"flow"}));
  EXPECT_EQ(session.solverFields().size(), 2u) << "state and scratch only";
}

TEST(EffectsSolver, DescribeNamesTheRunningEffectsWhyAndTheOnesOff) {
  Registry r = probeRegistry();
  switchOn(r, {"gamma"});
  const sf::app::Chapter chapter = effects_probe::chapter();
  const Session session(chapter, r, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const std::string text = session.describe();
  EXPECT_NE(text.find("\neffects running: alpha (needed by beta), beta (needed by gamma), gamma\neffects off: delta\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("gamma_field"), std::string::npos) << text;
  EXPECT_EQ(text.find("delta_field"), std::string::npos) << text;

  switchOn(r, {});
  const Session bare(chapter, r, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  EXPECT_NE(bare.describe().find("\neffects running: (none)\neffects off: alpha, beta, gamma, delta\n"), std::string::npos)
      << bare.describe();
}

TEST(EffectsSolver, DrawCountCountsOneDrawPerPassAcrossAStep) {
  Registry r = probeRegistry();
  const sf::app::Chapter chapter = effects_probe::chapter();
  for (const std::set<std::string>& on : {std::set<std::string>{}, std::set<std::string>{"gamma", "delta"}}) {
    switchOn(r, on);
    Session session(chapter, r, Scene(), sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
    const long before = sf::gl::drawCount();
    session.step();
    const long draws = sf::gl::drawCount() - before;
    EXPECT_EQ(draws, long(session.sim().passes().passes().size())) << "each probe pass is one draw";
    EXPECT_EQ(draws, on.empty() ? 1 : 5) << "flow alone; flow + gamma, beta, alpha, delta";
  }
}

TEST(EffectsSolver, DrawCountCountsAComputeDispatchAndADisplayDrawOnceEach) {
  if (!sf::test::context().info().hasCompute()) GTEST_SKIP() << "OpenGL " << sf::test::context().info().version << " has no compute shaders";
  sf::gl::Program fill = sf::gl::Program::compute(sf::gl::ShaderLibrary({sf::sourceRoot() / "tests/common/shaders"}), "fill_index.comp");
  sf::gl::Field f({9, 7, 3, 1});
  fill.use();
  f.bindImage(0, GL_WRITE_ONLY);
  long before = sf::gl::drawCount();
  sf::gl::dispatchCompute(f.width(), f.height(), f.depth(), 4, 4, 1);  // 3 x 2 x 3 groups, one call
  EXPECT_EQ(sf::gl::drawCount() - before, 1);
  // The display's draw into a bound framebuffer (the window, a PNG canvas) is one too.
  const sf::gl::Program copy = sf::gl::Program::fullscreen(sf::gl::ShaderLibrary::reference(), "lib/copy.frag");
  sf::gl::Field source({4, 4}), target({4, 4});
  target.bindAsTarget();
  copy.use();
  copy.texture("u_field", 0, source.texture());
  before = sf::gl::drawCount();
  sf::gl::drawFullscreenBound();
  EXPECT_EQ(sf::gl::drawCount() - before, 1);
  sf::gl::checkError("draw count test");
}
