// The parameter registry and scene files: values, ranges, suggestions, file:line:column.
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

#include "app/errors.h"
#include "app/params.h"
#include "app/scene.h"
#include "support/error_message.h"
#include "support/run_command.h"

using namespace sf::app;

namespace {
Registry sample() {
  Registry r;
  r.addFloat("viscosity", 0.1, 0, 1, "m^2/s", "kinematic viscosity");
  r.addInt("iterations", 10, 0, 200, "", "Jacobi iterations").rebuilds();
  r.addBool("vorticity", false, "vorticity confinement");
  r.addChoice("scheme", "semi-lagrangian", {"semi-lagrangian", "maccormack", "bfecc"}, "advection scheme");
  return r;
}

std::string messageOf(const std::function<void()>& f) { return sf::test::messageOf<UsageError>(f); }

std::string writeScene(const std::string& text) { return sf::test::scratchFile("scene.toml", text); }

// Why applying the [params] of the scene file `path` to `r` was refused ("(no error)": it was not).
std::string refusalApplying(const std::string& path, Registry& r) {
  return messageOf([&] { Scene::load(path).applyParams(r); });
}
}  // namespace

TEST(Params, SetParsesEachType) {
  Registry r = sample();
  r.assign("viscosity=0.25");
  r.assign("iterations=40");
  r.assign("vorticity=true");
  r.assign("scheme=bfecc");
  EXPECT_DOUBLE_EQ(r.number("viscosity"), 0.25);
  EXPECT_EQ(r.i("iterations"), 40);
  EXPECT_TRUE(r.b("vorticity"));
  EXPECT_EQ(r.choice("scheme"), "bfecc");
  EXPECT_TRUE(r.param("iterations").rebuild);
  EXPECT_FALSE(r.param("viscosity").rebuild);
}

TEST(Params, UnknownNameSuggestsTheNearestAndListsAll) {
  Registry r = sample();
  const std::string msg = messageOf([&] { r.assign("viscosty=0.2"); });
  EXPECT_NE(msg.find("unknown parameter 'viscosty'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'viscosity'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("iterations, vorticity, scheme"), std::string::npos) << msg;
}

TEST(Params, OutOfRangeSaysTheRange) {
  Registry r = sample();
  const std::string msg = messageOf([&] { r.assign("viscosity=3"); });
  EXPECT_NE(msg.find("out of range [0, 1] m^2/s"), std::string::npos) << msg;
  EXPECT_DOUBLE_EQ(r.number("viscosity"), 0.1) << "a rejected value must not stick";
}

TEST(Params, RejectsMalformedValues) {
  Registry r = sample();
  EXPECT_NE(messageOf([&] { r.assign("viscosity=abc"); }).find("expects a number"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.assign("iterations=2.5"); }).find("whole number"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.assign("scheme=rk4"); }).find("semi-lagrangian|maccormack|bfecc"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.assign("vorticity=maybe"); }).find("true or false"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.assign("viscosity"); }).find("name=value"), std::string::npos);
  EXPECT_NE(messageOf([&] { r.assign("viscosity=nan"); }).find("expects a number"), std::string::npos);
}

TEST(Params, DescribeShowsRangeUnitAndHelp) {
  const std::string d = sample().describe();
  EXPECT_NE(d.find("viscosity (float) = 0.1  default 0.1  range [0, 1] m^2/s"), std::string::npos) << d;
  EXPECT_NE(d.find("kinematic viscosity"), std::string::npos);
  EXPECT_NE(d.find("[rebuilds]"), std::string::npos);
}

TEST(Scene, SetsParamsFromTheParamsTable) {
  Registry r = sample();
  Scene::load(writeScene("[params]\nviscosity = 0.5\niterations = 3\nvorticity = true\nscheme = \"maccormack\"\n")).applyParams(r);
  EXPECT_DOUBLE_EQ(r.number("viscosity"), 0.5);
  EXPECT_EQ(r.i("iterations"), 3);
  EXPECT_TRUE(r.b("vorticity"));
  EXPECT_EQ(r.choice("scheme"), "maccormack");
}

TEST(Scene, MalformedTomlGivesFileLineColumn) {
  const std::string path = writeScene("[params]\nviscosity = 0.5\niterations = = 3\n");
  const std::string msg = messageOf([&] { Scene::load(path); });
  EXPECT_NE(msg.find(path + ":3:"), std::string::npos) << msg;
}

TEST(Scene, BadParameterIsReportedAtItsLine) {
  Registry r = sample();
  const std::string path = writeScene("# comment\n[params]\nviscosity = 7.0\n");
  const std::string msg = refusalApplying(path, r);
  EXPECT_NE(msg.find(path + ":3:13: parameter viscosity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST(Scene, UnknownSectionIsReported) {
  const std::string path = writeScene("[params]\n[shapes]\nx = 1\n");
  const std::string msg = messageOf([&] { Scene::load(path).checkSections({"shape"}); });
  EXPECT_NE(msg.find(path + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown section 'shapes'"), std::string::npos) << msg;
}

TEST(Params, NumbersAreWrittenSoTheyReadBackExactly) {
  Registry r;
  r.addFloat("period", 6.283185307179586, 0, 10, "s", "a period");
  r.addFloat("nu", 0.1, 0, 1, "", "a round value");
  EXPECT_EQ(r.param("period").text(), "6.283185307179586");
  EXPECT_EQ(r.param("nu").text(), "0.1");
}

TEST(Scene, ParameterOfTheWrongTomlTypeIsReported) {
  Registry r = sample();
  const std::string path = writeScene("[params]\nviscosity = \"0.5\"\n");
  const std::string msg = refusalApplying(path, r);
  EXPECT_NE(msg.find(path + ":2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("viscosity needs a number"), std::string::npos) << msg;
  const std::string path2 = writeScene("[params]\nscheme = 3\n");
  EXPECT_NE(refusalApplying(path2, r).find("semi-lagrangian|maccormack|bfecc"), std::string::npos);
  Scene::load(writeScene("[params]\nviscosity = 1\n")).applyParams(r);  // an integer is a number too
  EXPECT_DOUBLE_EQ(r.number("viscosity"), 1.0);
}

// The values become floats on the GPU: one beyond float's range (about 3.4e38) would be infinite
// there. It is refused naming the float range, from --set, from [params] and from a chapter's
// own scene tables (Scene::number); a declaration whose range goes beyond float's is a mistake.
TEST(Params, ValueBeyondFloatRangeIsRefused) {
  Registry r;
  r.addFloat("speed", 1, -1e30, 1e30, "m/s", "a wide range, still within float's");
  const std::string msg = messageOf([&] { r.assign("speed=-1e39"); });
  EXPECT_NE(msg.find("speed = -1e+39 is beyond float range [-3.4028235e+38, 3.4028235e+38]"), std::string::npos) << msg;
  EXPECT_DOUBLE_EQ(r.number("speed"), 1.0) << "a rejected value must not stick";
  r.assign("speed=1e30");
  EXPECT_DOUBLE_EQ(r.number("speed"), 1e30);
  EXPECT_THROW(Registry().addFloat("huge", 0, 0, 1e39, "", "beyond float"), std::logic_error);

  const std::string path = writeScene("[params]\nspeed = 1e39\n\n[source]\nu = 1e39\nv = 2\n");
  const Scene scene = Scene::load(path);
  EXPECT_NE(messageOf([&] { scene.applyParams(r); }).find(path + ":2:9: parameter speed = 1e+39 is beyond float range"), std::string::npos);
  const toml::table& source = *scene.table().get("source")->as_table();
  const std::string own = messageOf([&] { scene.number(source, "u", 0); });
  EXPECT_NE(own.find(path + ":5:5: 'u' = 1e+39 is beyond float range"), std::string::npos) << own;
  EXPECT_DOUBLE_EQ(scene.number(source, "v", 0), 2.0);
}

// TOML allows characters outside ASCII in strings and comments only. toml++ 3.3.0 reaches
// undefined behaviour on many of them elsewhere (scene.cpp says which), so the reader refuses
// them first, at their line and column; in comments, strings and a leading byte order mark they
// are read as before.
TEST(Scene, CharactersOutsideAsciiAreReadOnlyWhereTomlAllowsThem) {
  Registry r = sample();
  Scene::load(writeScene("\xEF\xBB\xBF# the viscosity \xCE\xBD (nu)\n[params]\nviscosity = 0.5 # \xCF\x81\n"
                         "[note]\ntext = \"\xCF\x81 = 1\"\nmore = '''\n\xC2\xB0'''\n"))
      .applyParams(r);
  EXPECT_DOUBLE_EQ(r.number("viscosity"), 0.5);
  const std::string path = writeScene("[params]\nviscosity = 0.5 \xCF\x81\n");
  const std::string msg = messageOf([&] { Scene::load(path); });
  EXPECT_NE(msg.find(path + ":2:17: a character outside ASCII outside a string or a comment"), std::string::npos) << msg;
  const std::string continued = writeScene("s = \"\"\"\\\n\xC2\xA7\"\"\"\n");
  EXPECT_NE(messageOf([&] { Scene::load(continued); }).find(continued + ":2:1: a character outside ASCII right after a line-ending backslash"),
            std::string::npos);
}
