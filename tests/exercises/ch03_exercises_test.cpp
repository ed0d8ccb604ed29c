// Chapter 03's exercises, 03.1 (the continuity and pressure lines of the one pass), 03.2 (the
// vorticity confinement force) and 03.3 (how fast the centred transport blows up), as data for
// the exercise suite (support.h): the reference passes each check, the shipped stub fails it, and
// so does every trivial or nearly-right answer, each named where the check can name the mistake.
// Below them, what is 03's own: 03.1 stands without chapters 01 and 02 solved, and the report of
// 03.3 measures the doubling.
#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kUpdate = "03_one_pass_smoke/one_pass_update.glsl";

const std::string kRightDensity = "    return rho - dt * (dot(u, gradRho) + rho * divU);\n";
const std::string kRightPush = "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0);\n";

std::string updateFile(const std::string& density, const std::string& push) {
  return "float densityStep(float rho, vec2 u, vec2 gradRho, float divU, float dt) {\n" + density + "}\n"
         "vec2 pressureForce(float pe, float pw, float pn, float ps, float rho, float rho0, float dx) {\n" + push + "}\n";
}

// N, the unit vector along the gradient of |w|, guarded where the gradient vanishes.
const std::string kUnitN = "    vec2 n = gradient / (length(gradient) + 1e-5);\n";
std::string forceFile(const std::string& body) {
  return "vec2 confinementForce(vec2 gradient, float curl, float epsilon, float dx) {\n" + body + "}\n";
}

std::string growthFile(const std::string& body) { return "float stepsToDouble(float courant) {\n    float c = courant;\n" + body + "}\n"; }

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise onePassUpdate() {
  // The terms subtracted one by one, the push as a gradient times 1/rho.
  const std::string density = "    float transport = u.x * gradRho.x + u.y * gradRho.y;\n"
                              "    return rho - dt * transport - dt * rho * divU;\n";
  const std::string push = "    vec2 g = vec2(pe - pw, pn - ps) * (0.5 / dx);\n    return -g * (1.0 / max(rho, 1e-6 * rho0));\n";
  return {"03.1", "one-pass-update", kUpdate, {"unchanged input?"}, updateFile(density, push),
          {// A trivial answer: the density right, no push at all.
           Wrong{"NoPush", updateFile(kRightDensity, "    return vec2(0.0);\n"), {}},
           Wrong{"CompressionSign", updateFile("    return rho - dt * (dot(u, gradRho) - rho * divU);\n", kRightPush), {"compression term"}},
           Wrong{"TransportSign", updateFile("    return rho - dt * (-dot(u, gradRho) + rho * divU);\n", kRightPush), {"transport term"}},
           Wrong{"BothSigns", updateFile("    return rho + dt * (dot(u, gradRho) + rho * divU);\n", kRightPush), {"both terms"}},
           Wrong{"NoCompression", updateFile("    return rho - dt * dot(u, gradRho);\n", kRightPush), {"compression term rho div(u) missing"}},
           Wrong{"NoTransport", updateFile("    return rho - dt * rho * divU;\n", kRightPush), {"transport term u . grad(rho) missing"}},
           Wrong{"DivergenceNotTimesRho", updateFile("    return rho - dt * (dot(u, gradRho) + divU);\n", kRightPush), {"not multiplied by rho"}},
           Wrong{"NoDt", updateFile("    return rho - (dot(u, gradRho) + rho * divU);\n", kRightPush), {"dt missing"}},
           Wrong{"PushWrongSign", updateFile(kRightDensity, "    return vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0);\n"),
                 {"wrong sign"}},
           Wrong{"PushWithoutOneOverRho", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx);\n"), {"1/rho missing"}},
           Wrong{"PushOverRho0", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / rho0;\n"), {"divided by rho0"}},
           Wrong{"PushOverDx", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / dx / max(rho, 1e-6 * rho0);\n"), {"2 dx apart"}},
           Wrong{"PushUnguarded", updateFile(kRightDensity, "    return -vec2(pe - pw, pn - ps) / (2.0 * dx) / rho;\n"), {"not a number"}}}};
}

sf::test::Exercise confinementForce() {
  // N x w written as the cross product of 3D vectors.
  const std::string body = kUnitN + "    return (epsilon * dx) * cross(vec3(n, 0.0), vec3(0.0, 0.0, curl)).xy;\n";
  return {"03.2", "confinement-force", "03_one_pass_smoke/confinement_force.glsl", {"unchanged input?"}, forceFile(body),
          {// A trivial answer: a force of the right size that always points the same way.
           Wrong{"FixedDirection", forceFile("    return epsilon * dx * curl * vec2(1.0, 0.0);\n"), {}},
           Wrong{"NotNormalised", forceFile("    return epsilon * dx * curl * vec2(gradient.y, -gradient.x);\n"), {"N not normalised"}},
           Wrong{"AlongN", forceFile(kUnitN + "    return epsilon * dx * curl * n;\n"), {"along N"}},
           Wrong{"AgainstTheVortex", forceFile(kUnitN + "    return epsilon * dx * curl * vec2(-n.y, n.x);\n"),
                 {"against the vortex"}},
           Wrong{"AbsoluteCurl", forceFile(kUnitN + "    return epsilon * dx * abs(curl) * vec2(n.y, -n.x);\n"),
                 {"|w| in place of w"}},
           Wrong{"NoDx", forceFile(kUnitN + "    return epsilon * curl * vec2(n.y, -n.x);\n"), {"dx missing"}},
           Wrong{"Unguarded", forceFile("    vec2 n = gradient / length(gradient);\n    return epsilon * dx * curl * vec2(n.y, -n.x);\n"),
                 {"not a number"}}}};
}

sf::test::Exercise centredGrowth() {
  return {"03.3", "centred-growth", "03_one_pass_smoke/centred_growth.glsl", {"the wave never doubles"},
          growthFile("    return log2(4.0) / log2(1.0 + c * c);\n"),
          {Wrong{"Never", growthFile("    return 1e9;\n"), {"never doubles"}},
           Wrong{"EnergyDoubling", growthFile("    return log(2.0) / log(1.0 + c * c);\n"), {"doubling of the wave's energy"}},
           Wrong{"SmallCourant", growthFile("    return 2.0 * log(2.0) / (c * c);\n"), {"small-C approximation ln"}},
           Wrong{"SmallCourantEnergy", growthFile("    return log(2.0) / (c * c);\n"), {"ln 2 / C^2"}},
           Wrong{"InPhase", growthFile("    return log(2.0) / log(1.0 + c);\n"), {"at right angles"}},
           Wrong{"OverDx", growthFile("    return 2.0 * log(2.0) / log(1.0 + 4.0 * c * c);\n"), {"2 dx apart"}},
           Wrong{"NearMiss", growthFile("    return 2.0 * log(2.0) / log(1.0 + c * c) + 0.01;\n"), {}},
           Wrong{"Constant", growthFile("    return 2.0;\n"), {"same whatever the input"}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter03, onePassUpdate(), confinementForce(), centredGrowth());

// The check must not depend on chapters 01 and 02's exercises: the stubs of advect.glsl and
// equation_of_state.glsl (learner roots) with a right 03.1 still pass.
TEST(Exercise03_1, RightAnswerPassesWithTheOtherChaptersStubs) {
  const std::filesystem::path root = sf::test::scratchDir();
  sf::test::writeText(root / kUpdate, updateFile(kRightDensity, kRightPush));
  const ShaderLibrary learner = ShaderLibrary::learner();
  std::vector<std::filesystem::path> roots{root};
  roots.insert(roots.end(), learner.roots().begin(), learner.roots().end());
  const auto r = runCheck("one-pass-update", ShaderLibrary(roots));
  EXPECT_TRUE(r.passed) << r.report;
}

// The report's measurement, made with the chapter's own continuity line, agrees with the answer:
// the first whole step at or past it.
TEST(Exercise03_3, ReportMeasuresTheDoubling) {
  const auto r = runCheck("centred-growth", ShaderLibrary::reference());
  EXPECT_NE(r.report.find("C = 0.1: 140, C = 0.25: 23, C = 0.5: 7, C = 1: 2, C = 2: 1"), std::string::npos) << r.report;
}
