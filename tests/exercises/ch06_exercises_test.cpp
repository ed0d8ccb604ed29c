// Chapter 06's exercises, 06.1 (the height-gradient force), 06.2 (the mesh normal) and 06.3 (the
// period of a lake's sloshing), as data for the exercise suite (support.h): the reference passes
// each check, the shipped stub fails it, and so does every trivial or nearly-right answer, each
// named where the check can name the mistake. Below them, what is 06's own: the report of 06.3
// measures the period.
#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

std::string forceFile(const std::string& body) {
  return "#include \"02_density_pressure/gas.glsl\"\n"
         "vec2 heightForce(sampler2D surface, ivec2 cell, float gravity, float dx) {\n" + body + "}\n";
}
std::string normalFile(const std::string& body) {
  return "#include \"02_density_pressure/gas.glsl\"\n"
         "vec3 meshNormal(sampler2D surface, ivec2 cell, float dx, float heightScale) {\n" + body + "}\n";
}
// The four neighbours, mirrored (as the reference reads them), or read some wrong way.
const std::string kMirrored =
    "    float e = scalarAt(surface, cell + EAST), w = scalarAt(surface, cell + WEST);\n"
    "    float n = scalarAt(surface, cell + NORTH), s = scalarAt(surface, cell + SOUTH);\n";
const std::string kUnmirrored =
    "    float e = texelFetch(surface, cell + EAST, 0).r, w = texelFetch(surface, cell + WEST, 0).r;\n"
    "    float n = texelFetch(surface, cell + NORTH, 0).r, s = texelFetch(surface, cell + SOUTH, 0).r;\n";
const std::string kCentre = "    float c = scalarAt(surface, cell);\n";
// The slopes of the displayed surface, dz/dx and dz/dy, as most answers start.
const std::string kSlopes = kMirrored +
                            "    float a = heightScale * (e - w) / (2.0 * dx);\n"
                            "    float b = heightScale * (n - s) / (2.0 * dx);\n";
// The two tangents of the displayed surface, along x and along y.
const std::string kTangents =
    "    vec3 tx = vec3(2.0 * dx, 0.0, heightScale * (e - w));\n"
    "    vec3 ty = vec3(0.0, 2.0 * dx, heightScale * (n - s));\n";
std::string periodFile(const std::string& body) {
  return "const float BOX = 1.0;\nconst float GRAVITY = 9.81;\nfloat sloshingPeriod(float depth) {\n"
         "    float c = sqrt(GRAVITY * depth);\n" + body + "}\n";
}

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise heightForce() {
  // The gradient as a vector first, then scaled by -g / (2 dx) in one go: the same to rounding.
  return {"06.1", "height-force", "06_shallow_water/height_force.glsl", {"no force at all"},
          forceFile(kMirrored + "    return (-gravity / (2.0 * dx)) * vec2(e - w, n - s);\n"),
          {Wrong{"Zero", forceFile("    return vec2(0.0);\n"), {"no force at all"}},
           Wrong{"Constant", forceFile("    return vec2(0.0, -gravity);\n"), {}},
           Wrong{"WrongSign", forceFile(kMirrored + "    return gravity * vec2(e - w, n - s) / (2.0 * dx);\n"), {"wrong sign"}},
           Wrong{"GravityMissing", forceFile(kMirrored + "    return -vec2(e - w, n - s) / (2.0 * dx);\n"), {"g is missing"}},
           Wrong{"OneSided", forceFile(kMirrored + kCentre + "    return -gravity * vec2(e - c, n - c) / dx;\n"), {"one-sided"}},
           Wrong{"OverDx", forceFile(kMirrored + "    return -gravity * vec2(e - w, n - s) / dx;\n"), {"2 dx apart"}},
           Wrong{"InCells", forceFile(kMirrored + "    return -gravity * vec2(e - w, n - s) / 2.0;\n"), {"per cell"}},
           Wrong{"AxesSwapped", forceFile(kMirrored + "    return -gravity * vec2(n - s, e - w) / (2.0 * dx);\n"), {"axes are swapped"}},
           Wrong{"NoMirror", forceFile(kUnmirrored + "    return -gravity * vec2(e - w, n - s) / (2.0 * dx);\n"), {}},
           Wrong{"OnlyX", forceFile(kMirrored + "    return -gravity * vec2(e - w, 0.0) / (2.0 * dx);\n"), {}}}};
}

sf::test::Exercise meshNormal() {
  // The cross product of the two tangents, written out with cross(): the same vector.
  return {"06.2", "mesh-normal", "06_shallow_water/mesh_normal.glsl", {"as if it were flat"},
          normalFile(kMirrored + kTangents + "    return normalize(cross(tx, ty));\n"),
          {Wrong{"Flat", normalFile("    return vec3(0.0, 0.0, 1.0);\n"), {"as if it were flat"}},
           Wrong{"Zero", normalFile("    return vec3(0.0);\n"), {}},
           Wrong{"NotNormalised", normalFile(kSlopes + "    return vec3(-a, -b, 1.0);\n"), {"not normalised"}},
           Wrong{"Uphill", normalFile(kSlopes + "    return normalize(vec3(a, b, 1.0));\n"), {"uphill"}},
           Wrong{"Downward", normalFile(kSlopes + "    return normalize(vec3(a, b, -1.0));\n"), {"points down"}},
           Wrong{"CrossReversed",
                 normalFile(kMirrored + kTangents + "    return normalize(cross(ty, tx));\n"),
                 {"points down"}},
           Wrong{"HeightScaleIgnored",
                 normalFile(kMirrored + "    return normalize(vec3(-(e - w) / (2.0 * dx), -(n - s) / (2.0 * dx), 1.0));\n"),
                 {"heightScale is ignored"}},
           Wrong{"OverDx", normalFile(kMirrored + "    return normalize(vec3(-heightScale * (e - w) / dx, -heightScale * (n - s) / dx, 1.0));\n"),
                 {"2 dx apart"}},
           Wrong{"InCells", normalFile(kMirrored + "    return normalize(vec3(-heightScale * (e - w) / 2.0, -heightScale * (n - s) / 2.0, 1.0));\n"),
                 {"per cell"}},
           Wrong{"OneSided",
                 normalFile(kMirrored + kCentre + "    return normalize(vec3(-heightScale * (e - c) / dx, -heightScale * (n - c) / dx, 1.0));\n"),
                 {"one-sided"}},
           Wrong{"AxesSwapped", normalFile(kSlopes + "    return normalize(vec3(-b, -a, 1.0));\n"), {"axes are swapped"}},
           Wrong{"YSign", normalFile(kSlopes + "    return normalize(vec3(-a, b, 1.0));\n"), {"y component has the wrong sign"}},
           Wrong{"NoMirror",
                 normalFile(kUnmirrored +
                            "    return normalize(vec3(-heightScale * (e - w) / (2.0 * dx), -heightScale * (n - s) / (2.0 * dx), 1.0));\n"),
                 {}}}};
}

sf::test::Exercise sloshingPeriod() {
  return {"06.3", "sloshing-period", "06_shallow_water/sloshing_period.glsl", {"the same whatever the input"},
          periodFile("    float wavelength = 2.0 * BOX;\n    return wavelength / c;\n"),
          {Wrong{"OneCrossing", periodFile("    return BOX / c;\n"), {"cross the box once"}},
           Wrong{"QuarterWave", periodFile("    return 4.0 * BOX / c;\n"), {"quarter wavelength"}},
           Wrong{"TwoPi", periodFile("    return 6.2831853 * BOX / c;\n"), {"2 pi L / c"}},
           Wrong{"NoSquareRoot", periodFile("    return 2.0 * BOX / (GRAVITY * depth);\n"), {"square root is missing"}},
           Wrong{"NoGravity", periodFile("    return 2.0 * BOX / sqrt(depth);\n"), {"gravity is missing"}},
           Wrong{"UpsideDown", periodFile("    return c / (2.0 * BOX);\n"), {"upside down"}},
           Wrong{"OneSecond", periodFile("    return 1.0;\n"), {"the same whatever the input"}},
           Wrong{"NearMiss", periodFile("    return 2.0 * BOX / sqrt(9.8 * depth);\n"), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter06, heightForce(), meshNormal(), sloshingPeriod());

// The basin the report measures sloshes with the period the answer gives (to its grid's
// dispersion and the step's rounding, well inside the last digit printed).
TEST(Exercise06_3, ReportMeasuresThePeriod) {
  const auto r = runCheck("sloshing-period", ShaderLibrary::reference());
  EXPECT_NE(r.report.find("depth 0.01: 6.386 s, depth 0.05: 2.856 s, depth 0.1: 2.019 s"), std::string::npos) << r.report;
}
