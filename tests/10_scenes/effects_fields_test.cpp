// The smallest mechanism chapter 10 adds to common/app/effects.h, checked on probes: each field
// is named after the effect whose construction made it (app::Effect's base constructor notes the
// fields made so far, the first app::Step over the effects closes each one's range), the solver's
// own fields before and after the effects are nobody's, a second Step renames nothing; the
// scene's effects list fails at an entry whose needs it does not name (with namesEveryNeed) and
// at an entry that conflicts with one before it; conflictAmong names two running that conflict.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "app/effects.h"
#include "app/errors.h"
#include "app/scene.h"
#include "gl/field.h"
#include "support/gl_environment.h"

using sf::gl::Field;
using sf::gl::FieldSpec;

namespace {

// An effect that makes `count` fields named "<name> k" (8x8 R32F) and adds one pass, "<name> pass".
class FieldsEffect final : public sf::app::Effect {
 public:
  FieldsEffect(const std::string& name, int count) : name_(name) {
    for (int k = 0; k < count; ++k)
      fields_.push_back(std::make_unique<Field>(FieldSpec{8, 8, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, name + " " + std::to_string(k)}));
  }
  void addPasses(int, sf::gl::PassList& passes) override { passes.add(name_ + " pass", [] {}); }

 private:
  std::string name_;
  std::vector<std::unique_ptr<Field>> fields_;
};

// The owner of every live field made after `after`: "name=owner" in the order made.
std::vector<std::string> ownersSince(std::uint64_t after) {
  std::vector<std::string> out;
  for (const auto& f : sf::gl::liveFields())
    if (f.serial > after) out.push_back(f.name + "=" + sf::app::effectThatMade(f.serial));
  return out;
}

FieldSpec named(const std::string& name) { return {4, 4, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, name}; }

}  // namespace

TEST(EffectFields, EachFieldIsNamedAfterTheEffectWhoseConstructionMadeIt) {
  sf::test::context();
  const std::uint64_t before = sf::gl::fieldsMadeSoFar();
  Field coreBefore(named("core before"));
  std::vector<std::unique_ptr<FieldsEffect>> effects;
  effects.push_back(std::make_unique<FieldsEffect>("alpha", 2));
  effects.push_back(std::make_unique<FieldsEffect>("beta", 0));  // an effect with passes and no field
  effects.push_back(std::make_unique<FieldsEffect>("gamma", 1));
  sf::gl::PassList passes;
  { sf::app::Step step(passes, {"alpha", "beta", "gamma"}, effects); step.effects(0); }
  Field coreAfter(named("core after"));
  EXPECT_EQ(ownersSince(before), (std::vector<std::string>{"core before=", "alpha 0=alpha", "alpha 1=alpha", "gamma 0=gamma", "core after="}));
  ASSERT_EQ(passes.passes().size(), 3u);
  EXPECT_EQ(passes.passes()[1].by, "beta");

  // A second Step over the same effects (a live rebuild of the pass list) names nothing anew:
  // the field made since is the solver's, not the last effect's.
  Field later(named("later"));
  { sf::app::Step again(passes, {"alpha", "beta", "gamma"}, effects); again.effects(0); }
  EXPECT_EQ(ownersSince(before).back(), "later=");
}

namespace {

std::vector<sf::app::EffectSpec> specs() {
  return {{"smoke", "a scalar", {}, true, nullptr},
          {"heat", "another", {}, true, nullptr},
          {"fire", "needs both", {"smoke", "heat"}, false, nullptr},
          {"rain", "cannot run with fire", {}, false, nullptr, {"fire"}}};
}

// The message applySceneEffects throws for this scene text ("" when it throws nothing).
std::string refusal(const std::string& text, bool namesEveryNeed) {
  sf::app::Registry params;
  sf::app::declareEffects(params, specs());
  try {
    sf::app::applySceneEffects(sf::app::Scene::parse(text, "probe.toml"), specs(), params, namesEveryNeed);
  } catch (const sf::app::UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneEffects, AnEffectWithoutWhatItNeedsFailsAtItsEntryWhenTheSceneMustNameEveryNeed) {
  const std::string text = "effects = [\"smoke\",\n  \"fire\"]\n";
  EXPECT_EQ(refusal(text, false), "") << "elsewhere a listed effect pulls in its needs";
  const std::string why = refusal(text, true);
  EXPECT_NE(why.find("probe.toml:2:3"), std::string::npos) << why;
  EXPECT_NE(why.find("'fire' needs heat"), std::string::npos) << why;
  EXPECT_NE(why.find("smoke, heat, fire, rain"), std::string::npos) << "the list of what the solver offers\n" << why;
  EXPECT_EQ(refusal("effects = [\"smoke\", \"heat\", \"fire\"]\n", true), "");
}

TEST(SceneEffects, TwoEffectsThatConflictFailAtTheSecond) {
  const std::string why = refusal("effects = [\"fire\", \"smoke\", \"heat\",\n\"rain\"]\n", false);
  EXPECT_NE(why.find("probe.toml:2:1"), std::string::npos) << why;
  EXPECT_NE(why.find("'rain' conflicts with 'fire'"), std::string::npos) << why;
  EXPECT_NE(why.find("smoke, heat, fire, rain"), std::string::npos) << why;
  EXPECT_EQ(refusal("effects = [\"smoke\", \"rain\"]\n", false), "");

  sf::app::Registry params;
  sf::app::declareEffects(params, specs());
  params.setNumber("rain", 1);  // --set rain=true beside the default smoke, heat: no conflict
  EXPECT_EQ(sf::app::conflictAmong(specs(), params), "");
  params.setNumber("fire", 1);
  EXPECT_EQ(sf::app::conflictAmong(specs(), params), "effects fire and rain cannot run together: switch one off");
}
