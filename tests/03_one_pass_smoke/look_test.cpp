// Chapter 03's look (show = look, smoke_look.h), judged by what a picture must be and by two
// answers known without the code: the look is the program's default; it is a picture (not blank,
// not blown to white) unlike the diagnostic view of the same run, for the plume and for the fire;
// its passes are the picture's (Simulation::picturePasses), not the step's; the flame's light
// rises in brightness with the temperature, read back from a strip the look's own shader draws
// over a temperature ramp; and a uniform slab of smoke lit from one side lets through, on its
// far side, exp(-sigma s L) of what reaches its near side (Beer-Lambert).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "one_pass_smoke.h"
#include "bare_gas.h"
#include "gl/paths.h"
#include "support/gl_environment.h"
#include "support/picture_checks.h"
#include "support/png.h"
#include "support/run_command.h"
#include "support/solver_fixture.h"

using one_pass_smoke::OnePassSmoke;
using sf::test::runCommand;

namespace {

const std::string kProgram = sf::test::program("ch03_one_pass_smoke");

using Fixture = sf::test::SolverFixture<OnePassSmoke>;

// A solver with only `effects` on (and what they need), at 64^2 velocity and `m`^2 smoke.
std::unique_ptr<OnePassSmoke> solverWith(Fixture& f, const std::vector<std::string>& effects, int m) {
  for (const auto& e : effects) f.params.assign(e + "=true");
  f.params.assign("smoke_resolution=" + std::to_string(m));
  return f.make();
}

// `sim`'s picture drawn into a w x h float target; RGBA, rows bottom-up.
std::vector<float> drawn(OnePassSmoke& sim, int w, int h) {
  sf::gl::Field target(sf::gl::FieldSpec{w, h, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "picture"});
  target.bindAsTarget();
  sim.draw();
  return target.download();
}

double luminance(const std::vector<float>& rgba, int w, int i, int j) {
  const float* p = &rgba[size_t(4 * (j * w + i))];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// The headless program's picture of `args` (at its default scale: 512 pixels across).
sf::test::Png picture(const std::string& args, const std::string& name) {
  const std::string png = sf::test::scratchDir() + "/" + name + ".png";
  const auto r = runCommand(kProgram + " --headless " + args + " --png " + png);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  return sf::test::loadPng(png);
}

}  // namespace

// --list-params: show's first choice and default is the look (the window opens on it).
TEST(Look03, TheLookIsTheProgramsDefault) {
  const auto r = runCommand(kProgram + " --list-params");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("show (choice) = look  default look  range look|smoke|"), std::string::npos) << r.output;
  for (const char* name : {"light_angle", "light_absorption", "light_steps", "light_ambient", "smoke_opacity", "smoke_hue",
                           "background_hue", "glow", "flame_brightness", "flame_kelvin", "fuel_glow"})
    EXPECT_NE(r.output.find(std::string("\n") + name + " ("), std::string::npos) << name << " in:\n" << r.output;
}

// The plume and the fire as the program draws them, the look against the diagnostic view of the
// same run: not blank, not blown to white over more than the stated share (none of the plume's
// smoke is white; the fire's core is, on purpose), and unlike the diagnostic view by more than 8
// of 255 a channel on average. The PNGs are 512 pixels across, drawn at that size.
TEST(Look03, IsAPictureUnlikeTheDiagnosticView) {
  struct Case {
    const char* name;
    std::string args, diagnostic;
    double maxBlown;
  };
  const std::string scenes = sf::sourceRoot().string() + "/chapters/03_one_pass_smoke/scenes/";
  const std::vector<Case> cases = {
      {"plume", "--scene " + scenes + "plume.toml --set resolution=64 --set smoke_resolution=128 --until 1.5", "show=smoke", 0.01},
      {"fire", "--scene " + scenes + "fire.toml --set resolution=64 --set smoke_resolution=128 --until 1.5", "show=temperature", 0.1}};
  for (const Case& c : cases) {
    const sf::test::Png look = picture(c.args, std::string(c.name) + "-look");
    const sf::test::Png diagnostic = picture(c.args + " --set " + c.diagnostic, std::string(c.name) + "-diagnostic");
    ASSERT_FALSE(look.rgba.empty()) << look.failure;
    ASSERT_FALSE(diagnostic.rgba.empty()) << diagnostic.failure;
    EXPECT_EQ(look.width, 512) << c.name << ": drawn at the figure's size";
    const sf::test::PictureSummary s = sf::test::summarise(look);
    EXPECT_FALSE(sf::test::looksBlank(s)) << c.name << ": spread " << s.luminanceSpread << ", " << s.distinctColours << " colours";
    EXPECT_LE(s.blownShare, c.maxBlown) << c.name << ": share blown to white";
    EXPECT_GT(sf::test::meanDifference(look, diagnostic), 8.0) << c.name << ": the look is (nearly) " << c.diagnostic;
    // Drawn at the picture's size, not enlarged cells: a 512-pixel row of a 128-cell field has far
    // more than 128 distinct colours where it crosses the smoke.
    EXPECT_GT(s.distinctColours, 1000u) << c.name;
  }
}

// The look's passes are the picture's: listed by picturePasses (the panel's "Picture"), in none
// of the step's; no look passes for a diagnostic view; without smoke or temperature, density.
TEST(Look03, ItsPassesAreThePicturesNotTheSteps) {
  Fixture f(sf::test::ch03::declareAll, sf::test::ch03::bare());
  auto sim = solverWith(f, {"smoke", "temperature", "fire"}, 64);
  ASSERT_NE(sim->picturePasses(), nullptr);
  EXPECT_EQ(sim->picturePasses()->names(), (std::vector<std::string>{"look: light", "look: picture"}));
  for (const std::string& name : sim->passes().names()) EXPECT_EQ(name.find("look"), std::string::npos) << name;
  const sf::gl::ColormapUse used = [&] {
    sf::gl::Field target(sf::gl::FieldSpec{32, 32, 1, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "picture"});
    target.bindAsTarget();
    return sim->draw();
  }();
  EXPECT_FALSE(used.drawn) << "the look colours by no single value";
  EXPECT_NE(used.look.find("show = look"), std::string::npos) << used.look;
  f.params.assign("show=smoke");
  EXPECT_EQ(sim->picturePasses(), nullptr) << "a diagnostic view has no look passes";

  Fixture bare(sf::test::ch03::declareAll, sf::test::ch03::bare());
  auto gas = bare.make();
  EXPECT_EQ(gas->picturePasses(), nullptr);
  drawn(*gas, 16, 16);
  EXPECT_NE(gas->status().find("show = look but neither smoke nor temperature runs: showing density"), std::string::npos)
      << gas->status();
}

// The flame's ramp through the look's own shader: the temperature rises left to right from 0 to
// 1.5 temperature_display, with no smoke and no fuel; along the row every channel, and so the
// brightness, never falls, the cold end is the background, and the core (T >= temperature_display)
// is saturated to white.
TEST(Look03, TheFlamesLightRisesInBrightnessWithTemperature) {
  Fixture f(sf::test::ch03::declareAll, sf::test::ch03::bare());
  const int m = 256;
  auto sim = solverWith(f, {"smoke", "temperature", "fire"}, m);
  sf::cpu::Grid ramp(m, m);
  for (int i = 0; i < m; ++i) ramp.col(i).setConstant(float(1.5 * i / (m - 1)));
  sim->scalar("temperature")->read().upload(ramp);
  sim->scalar("smoke")->read().fill(0);
  sim->scalar("fuel")->read().fill(0);
  const std::vector<float> rgba = drawn(*sim, m, 8);
  const int row = 4;
  for (int i = 1; i < m; ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_GE(rgba[size_t(4 * (row * m + i) + c)], rgba[size_t(4 * (row * m + i - 1) + c)] - 1e-6f)
          << "channel " << c << " falls at T = " << 1.5 * i / (m - 1);
  EXPECT_GT(luminance(rgba, m, m - 1, row), luminance(rgba, m, 0, row) + 0.5) << "the hot end is far brighter than the cold";
  const int core = int(std::ceil((m - 1) / 1.5)) + 1;  // the first pixel with T > temperature_display
  for (int c = 0; c < 3; ++c) EXPECT_GT(rgba[size_t(4 * (row * m + core) + c)], 0.98f) << "channel " << c << " of the core";
  // The cold end shows no light: a second picture with the flame's brightness at 0 is the same there.
  f.params.assign("flame_brightness=0");
  const std::vector<float> dark = drawn(*sim, m, 8);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgba[size_t(4 * row * m + c)], dark[size_t(4 * row * m + c)], 1e-6) << "channel " << c;
}

// Beer-Lambert: a slab of uniform smoke s0 filling x in [0.25, 0.75] (every row), lit from +x
// (light_angle = 0) with no ambient light and a black background, the smoke opaque and white: a
// pixel's brightness is the light that reached its cell, exp(-sigma s0 (0.75 - x)). Between the
// slab's near and far sides the log of the ratio must be -sigma s0 (x_near - x_far) within 3 %
// (the march's midpoint rule across the slab's smeared edge, and the light field's fp16); and the
// near side is the brighter.
TEST(Look03, ASmokeSlabLitFromOneSideIsDarkerOnItsFarSideByBeerLambert) {
  Fixture f(sf::test::ch03::declareAll, sf::test::ch03::bare());
  const int m = 64;
  auto sim = solverWith(f, {"smoke"}, m);
  for (const char* s : {"light_angle=0", "light_absorption=20", "light_steps=128", "light_ambient=0", "background_brightness=0",
                        "smoke_opacity=1000", "smoke_saturation=0", "smoke_brightness=1"})
    f.params.assign(s);
  const float s0 = 0.1f;
  sf::cpu::Grid slab = sf::cpu::Grid::Zero(m, m);
  for (int i = m / 4; i < 3 * m / 4; ++i) slab.col(i).setConstant(s0);
  sim->scalar("smoke")->read().upload(slab);
  const std::vector<float> rgba = drawn(*sim, m, m);  // one pixel a cell: its centre
  const int j = m / 2, far = m / 4 + 1, near = 3 * m / 4 - 2;  // a cell in from either edge
  const double xFar = (far + 0.5) / m, xNear = (near + 0.5) / m;
  const double measured = std::log(luminance(rgba, m, far, j) / luminance(rgba, m, near, j));
  const double expected = -20.0 * s0 * (xNear - xFar);
  EXPECT_NEAR(measured / expected, 1.0, 0.03) << "ln(far / near) " << measured << ", Beer-Lambert " << expected;
  EXPECT_NEAR(luminance(rgba, m, near, j), std::exp(-20.0 * s0 * (0.75 - xNear)), 0.02) << "the near side";
  // Outside the slab on the light's side the light arrives whole; on the far side, what is left.
  EXPECT_NEAR(luminance(rgba, m, 3 * m / 4 + 4, j), 0.0, 1e-3) << "no smoke there: the black background";
}
