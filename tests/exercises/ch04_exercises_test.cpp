// Chapter 04's exercises, 04.1 (the kernel), 04.2 (the velocity normalisation) and 04.3 (the
// guard's reach), as data for the exercise suite (support.h): the reference passes each check,
// the shipped stub fails it, and so does every trivial or nearly-right answer, each named where
// the check can name the mistake. Below them, what is 04's own: the report of 04.3 measures the
// chapter's kernel.
#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

std::string kernel(const std::string& body) { return "float exponentialW(float r, float l) {\n    const float e = 2.718281828459045;\n" + body + "\n}\n"; }
std::string normalise(const std::string& body) { return "vec2 normalisedVelocity(vec4 sums) {\n" + body + "\n}\n"; }
std::string reachFile(const std::string& body) {
  return "float guardReach(float guard) {\n    const float e = 2.718281828459045;\n" + body + "}\n";
}

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise splatKernel() {
  // exp(1 - q) - 1 written as e * exp(-q) - 1, and the cut-off as a step(): the same numbers.
  return {"04.1", "splat-kernel", "04_splatting/kernel.glsl", {},
          kernel("    float q = r / l;\n    return (1.0 - step(1.0, q)) * (e * exp(-q) - 1.0) / (e - 1.0);"),
          {Wrong{"One", kernel("    return 1.0;"), {}},
           Wrong{"Zero", kernel("    return 0.0;"), {}},
           Wrong{"NoCutOff", kernel("    return (exp(1.0 - r / l) - 1.0) / (e - 1.0);"), {"negative there"}},
           Wrong{"NoMinusOne", kernel("    return r < l ? exp(1.0 - r / l) / (e - 1.0) : 0.0;"), {"'- 1' is missing"}},
           Wrong{"NotNormalised", kernel("    return r < l ? exp(1.0 - r / l) - 1.0 : 0.0;"), {"division by (e - 1) is missing"}},
           Wrong{"Swapped", kernel("    return r < l && r > 0.0 ? (exp(1.0 - l / r) - 1.0) / (e - 1.0) : 0.0;"), {"exchanged"}},
           Wrong{"Unshifted", kernel("    return r < l ? exp(-r / l) : 0.0;"), {"not shifted"}},
           Wrong{"UnshiftedUncut", kernel("    return exp(-r / l);"), {"not shifted, and not cut"}},
           Wrong{"Hat", kernel("    return r < l ? 1.0 - r / l : 0.0;"), {"straight hat"}},
           Wrong{"CutAtHalf", kernel("    return r < 0.5 * l ? (exp(1.0 - r / l) - 1.0) / (e - 1.0) : 0.0;"), {}}}};
}

sf::test::Exercise velocityNormalisation() {
  return {"04.2", "velocity-normalisation", "04_splatting/normalise.glsl", {},
          normalise("    return sums.x >= WEIGHT_GUARD ? sums.yz * (1.0 / sums.x) : vec2(0.0);"),
          {Wrong{"Zero", normalise("    return vec2(0.0);"), {}},
           Wrong{"Momentum", normalise("    return sums.yz;"), {}},
           Wrong{"NoGuard", normalise("    return sums.yz / sums.x;"), {"no guard"}},
           Wrong{"GuardAtZero", normalise("    return sums.x > 0.0 ? sums.yz / sums.x : vec2(0.0);"), {"tests sums.x > 0.0"}},
           Wrong{"MomentumBelowGuard", normalise("    return sums.x >= WEIGHT_GUARD ? sums.yz / sums.x : sums.yz;"), {"momentum comes out"}},
           Wrong{"ByDensity", normalise("    return sums.x >= WEIGHT_GUARD ? sums.yz / sums.w : vec2(0.0);"), {"divided by the density"}},
           Wrong{"Padded", normalise("    return sums.yz / (sums.x + WEIGHT_GUARD);"), {"padded"}},
           Wrong{"SwappedComponents", normalise("    return sums.x >= WEIGHT_GUARD ? sums.zy / sums.x : vec2(0.0);"), {}}}};
}

sf::test::Exercise guardReach() {
  return {"04.3", "guard-reach", "04_splatting/guard_reach.glsl", {"the whole radius whatever the guard"},
          reachFile("    return log(e / (1.0 + guard * (e - 1.0)));\n"),
          {Wrong{"WholeRadius", reachFile("    return 1.0;\n"), {"the whole radius"}},
           Wrong{"Hat", reachFile("    return 1.0 - guard;\n"), {"straight hat"}},
           Wrong{"FirstOrder", reachFile("    return 1.0 - guard * (e - 1.0);\n"), {"first-order"}},
           Wrong{"MinusOneLost", reachFile("    return 1.0 - log(guard * (e - 1.0));\n"), {"'- 1' lost"}},
           Wrong{"Unshifted", reachFile("    return -log(guard);\n"), {"unshifted kernel"}},
           Wrong{"InsideTheEdge", reachFile("    return log(1.0 + guard * (e - 1.0));\n"), {"1 minus that"}},
           Wrong{"NearMiss", reachFile("    return 1.0 - log(1.0 + guard * 1.7);\n"), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter04, splatKernel(), velocityNormalisation(), guardReach());

// At the right reach the chapter's own kernel gives back each guard.
TEST(Exercise04_3, ReportMeasuresTheKernel) {
  const auto r = runCheck("guard-reach", ShaderLibrary::reference());
  EXPECT_NE(r.report.find("guard 0.001: W = 0.001, guard 0.01: W = 0.01, guard 0.1: W = 0.1, guard 0.5: W = 0.5, guard 0.9: W = 0.9"),
            std::string::npos) << r.report;
}
