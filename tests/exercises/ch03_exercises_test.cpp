// Chapter 03's exercises, 03.1 (the continuity and pressure lines of the one pass), 03.2 (the
// vorticity confinement force) and 03.3 (how fast the centred transport blows up): the reference passes each check, the shipped stub fails it, and
// so does every trivial or nearly-right answer, written into a temporary root that stands in
// front of shaders/ as exercises/ does for a learner. Where the check can name the mistake, the
// test asks that it does.
#include <gtest/gtest.h>

#include "check.h"
#include "support.h"
#include "support/gl_environment.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kUpdate = "one-pass-update";
const std::string kConfinement = "confinement-force";
const std::string kUpdateStub = "exercises/03_one_pass_smoke/one_pass_update.glsl";
const std::string kConfinementStub = "exercises/03_one_pass_smoke/confinement_force.glsl";

ShaderLibrary with(const std::string& file, const std::string& text) { return sf::test::libraryWith("03_one_pass_smoke/" + file, text); }

const std::string kRightDensity = "    return rho - dt * (dot(u, gradRho) + rho * divU);\n";
const std::string kRightPush = "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0);\n";

std::string updateFile(const std::string& density, const std::string& push) {
  return "float densityStep(float rho, vec2 u, vec2 gradRho, float divU, float dt) {\n" + density + "}\n"
         "vec2 pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx) {\n" + push + "}\n";
}

const std::string kRightForce = "    vec2 n = gradient / (length(gradient) + 1e-5);\n    return epsilon * dx * curl * vec2(n.y, -n.x);\n";

std::string forceFile(const std::string& body) {
  return "vec2 confinementForce(vec2 gradient, float curl, float epsilon, float dx) {\n" + body + "}\n";
}

using Wrong = sf::test::WrongAnswer;

class WrongUpdate : public ::testing::TestWithParam<Wrong> {};
class WrongForce : public ::testing::TestWithParam<Wrong> {};

}  // namespace

// ---- 03.1 ---------------------------------------------------------------------------------

TEST(Exercise03_1, ReferencePasses) { sf::test::expectReferencePasses(kUpdate); }

TEST(Exercise03_1, ShippedStubFails) { sf::test::expectShippedStubFails(kUpdate, kUpdateStub, {"unchanged input?"}); }

// The check must not depend on chapters 01 and 02's exercises: the stubs of advect.glsl and
// equation_of_state.glsl (learner roots) with a right 03.1 still pass.
TEST(Exercise03_1, RightAnswerPassesWithTheOtherChaptersStubs) {
  const std::filesystem::path root = sf::test::scratchDir();
  sf::test::writeText(root / "03_one_pass_smoke/one_pass_update.glsl", updateFile(kRightDensity, kRightPush));
  const ShaderLibrary learner = ShaderLibrary::learner();
  std::vector<std::filesystem::path> roots{root};
  roots.insert(roots.end(), learner.roots().begin(), learner.roots().end());
  const auto r = runCheck(kUpdate, ShaderLibrary(roots));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST(Exercise03_1, AnotherCorrectWritingPasses) {
  // The terms subtracted one by one, the push as a gradient times 1/rho.
  const std::string density = "    float transport = u.x * gradRho.x + u.y * gradRho.y;\n"
                              "    return rho - dt * transport - dt * rho * divU;\n";
  const std::string push = "    vec2 g = vec2(pe - pw, pn - ps) * (0.5 / dx);\n    return -g * (1.0 / max(rho, 1e-6 * rho0));\n";
  const auto r = runCheck(kUpdate, with("one_pass_update.glsl", updateFile(density, push)));
  EXPECT_TRUE(r.passed) << r.report;
}

// A trivial answer: the density right, no push at all.
TEST(Exercise03_1, NoPushFails) {
  const auto r = runCheck(kUpdate, with("one_pass_update.glsl", updateFile(kRightDensity, "    return vec2(0.0);\n")));
  EXPECT_FALSE(r.passed) << r.report;
}

TEST_P(WrongUpdate, IsRejected) { sf::test::expectRejected(GetParam(), kUpdate, with("one_pass_update.glsl", GetParam().file)); }

INSTANTIATE_TEST_SUITE_P(
    Exercise03_1, WrongUpdate,
    ::testing::Values(
        Wrong{"CompressionSign", updateFile("    return rho - dt * (dot(u, gradRho) - rho * divU);\n", kRightPush), "compression term"},
        Wrong{"TransportSign", updateFile("    return rho - dt * (-dot(u, gradRho) + rho * divU);\n", kRightPush), "transport term"},
        Wrong{"BothSigns", updateFile("    return rho + dt * (dot(u, gradRho) + rho * divU);\n", kRightPush), "both terms"},
        Wrong{"NoCompression", updateFile("    return rho - dt * dot(u, gradRho);\n", kRightPush), "compression term rho div(u) missing"},
        Wrong{"NoTransport", updateFile("    return rho - dt * rho * divU;\n", kRightPush), "transport term u . grad(rho) missing"},
        Wrong{"DivergenceNotTimesRho", updateFile("    return rho - dt * (dot(u, gradRho) + divU);\n", kRightPush), "not multiplied by rho"},
        Wrong{"NoDt", updateFile("    return rho - (dot(u, gradRho) + rho * divU);\n", kRightPush), "dt missing"},
        Wrong{"PushWrongSign", updateFile(kRightDensity, "    return vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0);\n"),
              "wrong sign"},
        Wrong{"PushWithoutOneOverRho", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx);\n"), "1/rho missing"},
        Wrong{"PushOverRho0", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / rho0;\n"), "divided by rho0"},
        Wrong{"PushOverDx", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / dx / max(rho, 1e-6 * rho0);\n"), "2 dx apart"},
        Wrong{"PushUnguarded", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / rho;\n"), "not a number"}),
    [](const auto& info) { return std::string(info.param.name); });

// ---- 03.2 ---------------------------------------------------------------------------------

TEST(Exercise03_2, ReferencePasses) { sf::test::expectReferencePasses(kConfinement); }

TEST(Exercise03_2, ShippedStubFails) { sf::test::expectShippedStubFails(kConfinement, kConfinementStub, {"unchanged input?"}); }

TEST(Exercise03_2, AnotherCorrectWritingPasses) {
  // N x w written as the cross product of 3D vectors.
  const std::string body = "    vec2 n = gradient / (length(gradient) + 1e-5);\n"
                           "    return (epsilon * dx) * cross(vec3(n, 0.0), vec3(0.0, 0.0, curl)).xy;\n";
  const auto r = runCheck(kConfinement, with("confinement_force.glsl", forceFile(body)));
  EXPECT_TRUE(r.passed) << r.report;
}

// A trivial answer: a force of the right size that always points the same way.
TEST(Exercise03_2, FixedDirectionFails) {
  const auto r = runCheck(kConfinement, with("confinement_force.glsl", forceFile("    return epsilon * dx * curl * vec2(1.0, 0.0);\n")));
  EXPECT_FALSE(r.passed) << r.report;
}

TEST_P(WrongForce, IsRejected) { sf::test::expectRejected(GetParam(), kConfinement, with("confinement_force.glsl", GetParam().file)); }

INSTANTIATE_TEST_SUITE_P(
    Exercise03_2, WrongForce,
    ::testing::Values(
        Wrong{"NotNormalised", forceFile("    return epsilon * dx * curl * vec2(gradient.y, -gradient.x);\n"), "N not normalised"},
        Wrong{"AlongN", forceFile("    vec2 n = gradient / (length(gradient) + 1e-5);\n    return epsilon * dx * curl * n;\n"), "along N"},
        Wrong{"AgainstTheVortex", forceFile("    vec2 n = gradient / (length(gradient) + 1e-5);\n    return epsilon * dx * curl * vec2(-n.y, n.x);\n"),
              "against the vortex"},
        Wrong{"AbsoluteCurl", forceFile("    vec2 n = gradient / (length(gradient) + 1e-5);\n    return epsilon * dx * abs(curl) * vec2(n.y, -n.x);\n"),
              "|w| in place of w"},
        Wrong{"NoDx", forceFile("    vec2 n = gradient / (length(gradient) + 1e-5);\n    return epsilon * curl * vec2(n.y, -n.x);\n"), "dx missing"},
        Wrong{"Unguarded", forceFile("    vec2 n = gradient / length(gradient);\n    return epsilon * dx * curl * vec2(n.y, -n.x);\n"),
              "not a number"}),
    [](const auto& info) { return std::string(info.param.name); });

// ---- 03.3 ---------------------------------------------------------------------------------

namespace {
const std::string kGrowth = "centred-growth";
const std::string kGrowthStub = "exercises/03_one_pass_smoke/centred_growth.glsl";
std::string growthFile(const std::string& body) {
  return "float stepsToDouble(float courant) {\n    float c = courant;\n" + body + "}\n";
}
class WrongGrowth : public ::testing::TestWithParam<Wrong> {};
}  // namespace

TEST(Exercise03_3, ReferencePasses) { sf::test::expectReferencePasses(kGrowth); }

TEST(Exercise03_3, ShippedStubFails) { sf::test::expectShippedStubFails(kGrowth, kGrowthStub, {"the wave never doubles"}); }

TEST(Exercise03_3, AnotherCorrectWritingPasses) {
  const auto r = runCheck(kGrowth, with("centred_growth.glsl", growthFile("    return log2(4.0) / log2(1.0 + c * c);\n")));
  EXPECT_TRUE(r.passed) << r.report;
}

// The report's measurement, made with the chapter's own continuity line, agrees with the answer:
// the first whole step at or past it.
TEST(Exercise03_3, ReportMeasuresTheDoubling) {
  const auto r = runCheck(kGrowth, ShaderLibrary::reference());
  EXPECT_NE(r.report.find("C = 0.1: 140, C = 0.25: 23, C = 0.5: 7, C = 1: 2, C = 2: 1"), std::string::npos) << r.report;
}

TEST_P(WrongGrowth, IsRejected) { sf::test::expectRejected(GetParam(), kGrowth, with("centred_growth.glsl", GetParam().file)); }

INSTANTIATE_TEST_SUITE_P(
    Exercise03_3, WrongGrowth,
    ::testing::Values(Wrong{"Never", growthFile("    return 1e9;\n"), "never doubles"},
                      Wrong{"EnergyDoubling", growthFile("    return log(2.0) / log(1.0 + c * c);\n"), "doubling of the wave's energy"},
                      Wrong{"SmallCourant", growthFile("    return 2.0 * log(2.0) / (c * c);\n"), "small-C approximation ln"},
                      Wrong{"SmallCourantEnergy", growthFile("    return log(2.0) / (c * c);\n"), "ln 2 / C^2"},
                      Wrong{"InPhase", growthFile("    return log(2.0) / log(1.0 + c);\n"), "at right angles"},
                      Wrong{"OverDx", growthFile("    return 2.0 * log(2.0) / log(1.0 + 4.0 * c * c);\n"), "2 dx apart"},
                      Wrong{"NearMiss", growthFile("    return 2.0 * log(2.0) / log(1.0 + c * c) + 0.01;\n"), nullptr},
                      Wrong{"Constant", growthFile("    return 2.0;\n"), "same whatever the input"}),
    [](const auto& info) { return std::string(info.param.name); });
