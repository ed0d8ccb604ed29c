// Chapter 02's exercises, 02.1 (the equation of state and its push), 02.2 (one Jacobi
// iteration) and 02.3 (the edge of the sound step), as data for the exercise suite (support.h):
// the reference passes each check, the shipped stub fails it, and so does every trivial or
// nearly-right answer, each named where the check can name the mistake. Below them, what is
// 02's own: the report of 02.3 measures the edge.
#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

// (rho / rho0)^gamma as `power`, gamma an int.
const std::string kPower = "    float r = rho / rho0, power = r;\n    for (int n = 1; n < gamma; ++n) power *= r;\n";
const std::string kRightPressure = kPower + "    float p = k * (power - 1.0);\n    return clampNegative ? max(p, 0.0) : p;\n";
// The push from the four neighbours' pressures pe, pw, pn, ps, returning `result`.
std::string pushReturning(const std::string& result) {
  return "    float pe = scalarAt(pressure, c + EAST), pw = scalarAt(pressure, c + WEST);\n"
         "    float pn = scalarAt(pressure, c + NORTH), ps = scalarAt(pressure, c + SOUTH);\n"
         "    return " + result + ";\n";
}
const std::string kRightPush = pushReturning("-vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0)");

std::string stateFile(const std::string& pressure, const std::string& push) {
  return "#include \"02_density_pressure/gas.glsl\"\n"
         "float pressureOf(float rho, float k, float rho0, int gamma, bool clampNegative) {\n" + pressure + "}\n"
         "vec2 pressureAcceleration(sampler2D pressure, ivec2 c, float rho, float rho0, float dx) {\n" + push + "}\n";
}

std::string jacobiFile(const std::string& body) {
  return "#include \"02_density_pressure/gas.glsl\"\n"
         "float jacobiStep(sampler2D phi, sampler2D divergence, ivec2 c, float dx) {\n"
         "    float div = texelFetch(divergence, c, 0).r;\n" + body + "}\n";
}
std::string farSum(const std::string& read, int reach) {
  const std::string r = std::to_string(reach);
  return "    float far = " + read + "(phi, c + " + r + " * EAST) + " + read + "(phi, c + " + r + " * WEST) + " + read + "(phi, c + " +
         r + " * NORTH) + " + read + "(phi, c + " + r + " * SOUTH);\n";
}
const std::string kHelpers =
    "float clampedAt(sampler2D f, ivec2 c) { return texelFetch(f, clamp(c, ivec2(0), textureSize(f, 0) - 1), 0).r; }\n"
    "float zeroAt(sampler2D f, ivec2 c) { return all(greaterThanEqual(c, ivec2(0))) && all(lessThan(c, textureSize(f, 0))) ? "
    "texelFetch(f, c, 0).r : 0.0; }\n";
std::string edgeFile(const std::string& body) { return "float acousticEdge(int dims) {\n    float d = float(dims);\n" + body + "}\n"; }

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise equationOfState() {
  // pow() for the power (exact at r = 1 on llvmpipe, within 1e-6 elsewhere), the push written as
  // a gradient times 1/rho.
  const std::string pressure = "    float p = k * (pow(rho / rho0, float(gamma)) - 1.0);\n    if (clampNegative) p = max(0.0, p);\n    return p;\n";
  const std::string push = "    vec2 g = vec2(scalarAt(pressure, c + EAST) - scalarAt(pressure, c + WEST),\n"
                           "                  scalarAt(pressure, c + NORTH) - scalarAt(pressure, c + SOUTH)) * (0.5 / dx);\n"
                           "    return -g * (1.0 / max(rho, 1e-6 * rho0));\n";
  return {"02.1", "equation-of-state", "02_density_pressure/equation_of_state.glsl", {"the pressure is 0 everywhere", "unchanged input?"},
          stateFile(pressure, push),
          {// A trivial answer: a pressure that is the density itself, with the push right.
           Wrong{"TrivialDensityAsPressure", stateFile("    return rho;\n", kRightPush), {}},
           Wrong{"NotNormalised", stateFile("    float p = k * (pow(rho, float(gamma)) - pow(rho0, float(gamma)));\n"
                                            "    return clampNegative ? max(p, 0.0) : p;\n", kRightPush), {"not divided by rho0"}},
           Wrong{"GammaIgnored", stateFile("    float p = k * (rho / rho0 - 1.0);\n    return clampNegative ? max(p, 0.0) : p;\n", kRightPush),
                 {"gamma left out"}},
           Wrong{"MinusOneMissing", stateFile(kPower + "    return clampNegative ? max(k * power, 0.0) : k * power;\n", kRightPush), {"the - 1 missing"}},
           Wrong{"ClampIgnored", stateFile(kPower + "    return k * (power - 1.0);\n", kRightPush), {"clamp max(P, 0) missing"}},
           Wrong{"ClampAlways", stateFile(kPower + "    return max(k * (power - 1.0), 0.0);\n", kRightPush), {"applied although"}},
           Wrong{"PushWrongSign", stateFile(kRightPressure, pushReturning("vec2(pe - pw, pn - ps) / (2.0 * dx) / max(rho, 1e-6 * rho0)")), {"wrong sign"}},
           Wrong{"PushNotDividedByRho", stateFile(kRightPressure, pushReturning("-vec2(pe - pw, pn - ps) / (2.0 * dx)")), {"not divided by rho"}},
           Wrong{"PushByRestDensity", stateFile(kRightPressure, pushReturning("-vec2(pe - pw, pn - ps) / (2.0 * dx) / rho0")), {"divided by rho0, the rest density"}},
           Wrong{"PushOneSided", stateFile(kRightPressure,
                                           "    float p = scalarAt(pressure, c);\n"
                                           "    return -vec2(scalarAt(pressure, c + EAST) - p, scalarAt(pressure, c + NORTH) - p) / dx / max(rho, 1e-6 * rho0);\n"),
                 {"one-sided"}},
           Wrong{"PushOverDx", stateFile(kRightPressure, pushReturning("-vec2(pe - pw, pn - ps) / dx / max(rho, 1e-6 * rho0)")), {"2 dx apart"}},
           Wrong{"PushZeroBeyondWalls", stateFile(kRightPressure,
                                                  "    ivec2 n = textureSize(pressure, 0);\n"
                                                  "#define at(q) (all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, n)) ? texelFetch(pressure, q, 0).r : 0.0)\n"
                                                  "    return -vec2(at(c + EAST) - at(c + WEST), at(c + NORTH) - at(c + SOUTH)) / (2.0 * dx) / max(rho, 1e-6 * rho0);\n"
                                                  "#undef at\n"), {"beyond the walls read as 0"}},
           Wrong{"PushUnguarded", stateFile(kRightPressure, pushReturning("-vec2(pe - pw, pn - ps) / (2.0 * dx) / rho")), {"not a number"}}}};
}

sf::test::Exercise jacobiIteration() {
  return {"02.2", "jacobi-iteration", "02_density_pressure/jacobi.glsl", {"unchanged input?"},
          jacobiFile(farSum("scalarAt", 2) + "    return (far - 4.0 * dx * dx * div) / 4.0;\n"),
          {// A trivial answer: phi = -dx^2 div, the first iteration from phi = 0, right only there.
           Wrong{"TrivialFirstIteration", jacobiFile("    return -dx * dx * div;\n"), {}},
           Wrong{"CompactNeighbours", jacobiFile(farSum("scalarAt", 1) + "    return 0.25 * far - dx * dx * div;\n"), {"one cell apart"}},
           Wrong{"CompactStencil", jacobiFile(farSum("scalarAt", 1) + "    return 0.25 * (far - dx * dx * div);\n"), {"compact five-point"}},
           Wrong{"WrongSign", jacobiFile(farSum("scalarAt", 2) + "    return 0.25 * far + dx * dx * div;\n"), {"wrong sign"}},
           Wrong{"QuarterDivergence", jacobiFile(farSum("scalarAt", 2) + "    return 0.25 * (far - dx * dx * div);\n"), {"divided by 4 as well"}},
           Wrong{"NoDx", jacobiFile(farSum("scalarAt", 2) + "    return 0.25 * far - div;\n"), {"dx^2 missing"}},
           Wrong{"ClampedWalls", kHelpers + jacobiFile(farSum("clampedAt", 2) + "    return 0.25 * far - dx * dx * div;\n"), {"clamped to the edge"}},
           Wrong{"ZeroWalls", kHelpers + jacobiFile(farSum("zeroAt", 2) + "    return 0.25 * far - dx * dx * div;\n"), {"read as 0"}}}};
}

const std::string kEdgeFile = "02_density_pressure/acoustic_edge.glsl";

sf::test::Exercise acousticEdge() {
  return {"02.3", "acoustic-edge", kEdgeFile, {"rule of thumb"}, edgeFile("    return sqrt(4.0 / d);\n"),
          {Wrong{"RuleOfThumb", edgeFile("    return 1.0;\n"), {"rule of thumb"}},
           Wrong{"PagesValueEverywhere", edgeFile("    return sqrt(2.0);\n"), {"two-dimensional edge for every grid"}},
           Wrong{"OneDimensionalEverywhere", edgeFile("    return 2.0;\n"), {"one-dimensional edge for every grid"}},
           Wrong{"OverDims", edgeFile("    return 2.0 / d;\n"), {"2 / dims"}},
           Wrong{"NoSquareRoot", edgeFile("    return 4.0 / d;\n"), {"square root not taken"}},
           Wrong{"HalfTheEdge", edgeFile("    return 1.0 / sqrt(d);\n"), {"not 1"}},
           Wrong{"UpsideDown", edgeFile("    return sqrt(d) / 2.0;\n"), {"upside down"}},
           Wrong{"NearMiss", edgeFile("    return 1.41 / sqrt(d / 2.0);\n"), {}},
           Wrong{"Unstable", edgeFile("    return 2.05 / sqrt(d);\n"), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter02, equationOfState(), jacobiIteration(), acousticEdge());

// The learner's edge is measured: the right one keeps the sound bounded just below it and lets
// it explode just above it; the rule of thumb is stable on both sides.
TEST(Exercise02_3, ReportMeasuresTheEdge) {
  const auto r = runCheck("acoustic-edge", ShaderLibrary::reference());
  EXPECT_NE(r.report.find("measured, 3D periodic grid"), std::string::npos) << r.report;
  EXPECT_NE(r.report.find("e+"), std::string::npos) << "above the edge the sound must explode:\n" << r.report;
  const auto stub = runCheck("acoustic-edge", sf::test::libraryWith(kEdgeFile, edgeFile("    return 1.0;\n")));
  EXPECT_EQ(stub.report.find("e+"), std::string::npos) << "the rule of thumb is stable on both sides:\n" << stub.report;
}
