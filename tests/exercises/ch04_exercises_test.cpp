// Chapter 04's exercises (04.1 the kernel, 04.2 the velocity normalisation, 04.3 the guard's
// reach): the references pass their checks, the shipped stubs fail them, and so does every
// trivial or nearly-right answer, each written into a temporary root in front of shaders/ as
// exercises/ stands for a learner.
#include <gtest/gtest.h>

#include "check.h"
#include "support.h"
#include "support/gl_environment.h"

namespace fs = std::filesystem;
using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

// A library whose `file` (below shaders/) is `body`, everything else from shaders/.
ShaderLibrary with(const std::string& file, const std::string& body) { return sf::test::libraryWith(file, body); }

struct Wrong {
  const char* name;
  std::string body;
  const char* mustSay;  // what the report must say; nullptr: no diagnosis required
};
void PrintTo(const Wrong& w, std::ostream* os) { *os << w.name; }

std::string kernel(const std::string& body) { return "float exponentialW(float r, float l) {\n    const float e = 2.718281828459045;\n" + body + "\n}\n"; }
std::string normalise(const std::string& body) { return "vec2 normalisedVelocity(vec4 sums) {\n" + body + "\n}\n"; }

class WrongKernel : public ::testing::TestWithParam<Wrong> {};
class WrongNormalise : public ::testing::TestWithParam<Wrong> {};

}  // namespace

// ---- 04.1 ---------------------------------------------------------------------------------

TEST(Exercise04_1, ReferencePasses) {
  const auto r = runCheck("splat-kernel", ShaderLibrary::reference());
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_EQ(r.report.find("FAIL"), std::string::npos) << r.report;
}

TEST(Exercise04_1, ShippedStubFails) { sf::test::expectShippedStubFails("splat-kernel", "exercises/04_splatting/kernel.glsl", {}); }

TEST(Exercise04_1, AnotherCorrectWritingPasses) {
  // exp(1 - q) - 1 written as e * exp(-q) - 1, and the cut-off as a step(): the same numbers.
  const auto r = runCheck("splat-kernel", with("04_splatting/kernel.glsl",
                                               kernel("    float q = r / l;\n    return (1.0 - step(1.0, q)) * (e * exp(-q) - 1.0) / (e - 1.0);")));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST_P(WrongKernel, IsRejected) {
  const Wrong& w = GetParam();
  const auto r = runCheck("splat-kernel", with("04_splatting/kernel.glsl", kernel(w.body)));
  ASSERT_FALSE(r.passed) << w.name << " passed:\n" << r.report;
  EXPECT_EQ(r.report.find("does not build"), std::string::npos) << r.report;
  if (w.mustSay) {
    EXPECT_NE(r.report.find(w.mustSay), std::string::npos) << "should say '" << w.mustSay << "':\n" << r.report;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Exercise04_1, WrongKernel,
    ::testing::Values(Wrong{"One", "    return 1.0;", nullptr}, Wrong{"Zero", "    return 0.0;", nullptr},
                      Wrong{"NoCutOff", "    return (exp(1.0 - r / l) - 1.0) / (e - 1.0);", "negative there"},
                      Wrong{"NoMinusOne", "    return r < l ? exp(1.0 - r / l) / (e - 1.0) : 0.0;", "'- 1' is missing"},
                      Wrong{"NotNormalised", "    return r < l ? exp(1.0 - r / l) - 1.0 : 0.0;", "division by (e - 1) is missing"},
                      Wrong{"Swapped", "    return r < l && r > 0.0 ? (exp(1.0 - l / r) - 1.0) / (e - 1.0) : 0.0;", "exchanged"},
                      Wrong{"Unshifted", "    return r < l ? exp(-r / l) : 0.0;", "not shifted"},
                      Wrong{"UnshiftedUncut", "    return exp(-r / l);", "not shifted, and not cut"},
                      Wrong{"Hat", "    return r < l ? 1.0 - r / l : 0.0;", "straight hat"},
                      Wrong{"CutAtHalf", "    return r < 0.5 * l ? (exp(1.0 - r / l) - 1.0) / (e - 1.0) : 0.0;", nullptr}),
    [](const auto& info) { return std::string(info.param.name); });

// ---- 04.2 ---------------------------------------------------------------------------------

TEST(Exercise04_2, ReferencePasses) {
  const auto r = runCheck("velocity-normalisation", ShaderLibrary::reference());
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_EQ(r.report.find("FAIL"), std::string::npos) << r.report;
}

TEST(Exercise04_2, ShippedStubFails) { sf::test::expectShippedStubFails("velocity-normalisation", "exercises/04_splatting/normalise.glsl", {}); }

TEST(Exercise04_2, AnotherCorrectWritingPasses) {
  const auto r = runCheck("velocity-normalisation",
                          with("04_splatting/normalise.glsl", normalise("    return sums.x >= WEIGHT_GUARD ? sums.yz * (1.0 / sums.x) : vec2(0.0);")));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST_P(WrongNormalise, IsRejected) {
  const Wrong& w = GetParam();
  const auto r = runCheck("velocity-normalisation", with("04_splatting/normalise.glsl", normalise(w.body)));
  ASSERT_FALSE(r.passed) << w.name << " passed:\n" << r.report;
  EXPECT_EQ(r.report.find("does not build"), std::string::npos) << r.report;
  if (w.mustSay) {
    EXPECT_NE(r.report.find(w.mustSay), std::string::npos) << "should say '" << w.mustSay << "':\n" << r.report;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Exercise04_2, WrongNormalise,
    ::testing::Values(Wrong{"Zero", "    return vec2(0.0);", nullptr}, Wrong{"Momentum", "    return sums.yz;", nullptr},
                      Wrong{"NoGuard", "    return sums.yz / sums.x;", "no guard"},
                      Wrong{"GuardAtZero", "    return sums.x > 0.0 ? sums.yz / sums.x : vec2(0.0);", "tests sums.x > 0.0"},
                      Wrong{"MomentumBelowGuard", "    return sums.x >= WEIGHT_GUARD ? sums.yz / sums.x : sums.yz;", "momentum comes out"},
                      Wrong{"ByDensity", "    return sums.x >= WEIGHT_GUARD ? sums.yz / sums.w : vec2(0.0);", "divided by the density"},
                      Wrong{"Padded", "    return sums.yz / (sums.x + WEIGHT_GUARD);", "padded"},
                      Wrong{"SwappedComponents", "    return sums.x >= WEIGHT_GUARD ? sums.zy / sums.x : vec2(0.0);", nullptr}),
    [](const auto& info) { return std::string(info.param.name); });

// ---- 04.3 ---------------------------------------------------------------------------------

namespace {
const std::string kReach = "guard-reach";
const std::string kReachStub = "exercises/04_splatting/guard_reach.glsl";
std::string reachFile(const std::string& body) {
  return "float guardReach(float guard) {\n    const float e = 2.718281828459045;\n" + body + "}\n";
}
using Answer = sf::test::WrongAnswer;  // the whole file, as support.h's expectRejected takes it
class WrongReach : public ::testing::TestWithParam<Answer> {};
}  // namespace

TEST(Exercise04_3, ReferencePasses) { sf::test::expectReferencePasses(kReach); }

TEST(Exercise04_3, ShippedStubFails) { sf::test::expectShippedStubFails(kReach, kReachStub, {"the whole radius whatever the guard"}); }

TEST(Exercise04_3, AnotherCorrectWritingPasses) {
  const auto r = runCheck(kReach, with("04_splatting/guard_reach.glsl", reachFile("    return log(e / (1.0 + guard * (e - 1.0)));\n")));
  EXPECT_TRUE(r.passed) << r.report;
}

// At the right reach the chapter's own kernel gives back each guard.
TEST(Exercise04_3, ReportMeasuresTheKernel) {
  const auto r = runCheck(kReach, ShaderLibrary::reference());
  EXPECT_NE(r.report.find("guard 0.001: W = 0.001, guard 0.01: W = 0.01, guard 0.1: W = 0.1, guard 0.5: W = 0.5, guard 0.9: W = 0.9"),
            std::string::npos) << r.report;
}

TEST_P(WrongReach, IsRejected) { sf::test::expectRejected(GetParam(), kReach, with("04_splatting/guard_reach.glsl", GetParam().file)); }

INSTANTIATE_TEST_SUITE_P(
    Exercise04_3, WrongReach,
    ::testing::Values(Answer{"WholeRadius", reachFile("    return 1.0;\n"), "the whole radius"},
                      Answer{"Hat", reachFile("    return 1.0 - guard;\n"), "straight hat"},
                      Answer{"FirstOrder", reachFile("    return 1.0 - guard * (e - 1.0);\n"), "first-order"},
                      Answer{"MinusOneLost", reachFile("    return 1.0 - log(guard * (e - 1.0));\n"), "'- 1' lost"},
                      Answer{"Unshifted", reachFile("    return -log(guard);\n"), "unshifted kernel"},
                      Answer{"InsideTheEdge", reachFile("    return log(1.0 + guard * (e - 1.0));\n"), "1 minus that"},
                      Answer{"NearMiss", reachFile("    return 1.0 - log(1.0 + guard * 1.7);\n"), nullptr}),
    [](const auto& info) { return std::string(info.param.name); });
