// Chapter 01's exercises, 01.1 (the backtrace and the bilinear sample) and 01.2 (MacCormack's
// correction and its limiter), as data for the exercise suite (support.h): the reference passes
// each check, the shipped stub fails it, and so does every trivial or nearly-right answer, each
// named where the check can name the mistake. Below them, what is 01's own: a build error's
// line, 01.2 solved beside an unsolved 01.1, and ./course check 01 as a learner runs it.
#include "support.h"

namespace fs = std::filesystem;
using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kAdvect = "01_advection/advect.glsl";
const std::string kMacCormack = "01_advection/maccormack.glsl";

// advect.glsl with the given bodies of sampleField() and backtrace(); advect() as the chapter's.
std::string advectFile(const std::string& sample, const std::string& trace) {
  return "#include \"lib/sampling.glsl\"\n"
         "vec4 sampleField(sampler2D field, vec2 p) {\n" + sample + "}\n"
         "vec2 backtrace(sampler2D velocity, vec2 p, vec2 uP, float h) {\n" + trace + "}\n"
         "vec4 advect(sampler2D field, sampler2D velocity, ivec2 cell, float h) {\n"
         "    vec2 p = vec2(cell) + 0.5;\n"
         "    return sampleField(field, backtrace(velocity, p, texelFetch(velocity, cell, 0).xy, h));\n}\n";
}

const std::string kSample =
    "#ifdef SF_HARDWARE_FILTER\n    return sampleHardware(field, p);\n#else\n    return sampleBilinear(field, p);\n#endif\n";
// Bilinear written out, with the cell reads `get` and weights `w` (for wrong variants).
std::string bilinear(const std::string& get, const std::string& w = "f") {
  return "#define get(c) " + get + "\n"
         "    vec2 q = p - 0.5;\n    vec2 f = q - floor(q);\n    ivec2 c = ivec2(floor(q));\n"
         "    vec2 w = " + w + ";\n"
         "    return mix(mix(get(c), get(c + ivec2(1, 0)), w.x), mix(get(c + ivec2(0, 1)), get(c + ivec2(1, 1)), w.x), w.y);\n"
         "#undef get\n";
}
// Bilinear with the cell reads clamped, from q = `shifted`, cell `cell` and weights `weights`.
std::string bilinearFrom(const std::string& shifted, const std::string& cell, const std::string& weights) {
  return "    vec2 q = " + shifted + ";\n    ivec2 c = ivec2(" + cell + ");\n    vec2 f = " + weights + ";\n"
         "    return mix(mix(fetchClamped(field, c), fetchClamped(field, c + ivec2(1, 0)), f.x),\n"
         "               mix(fetchClamped(field, c + ivec2(0, 1)), fetchClamped(field, c + ivec2(1, 1)), f.x), f.y);\n";
}
const std::string kClamped = "fetchClamped(field, c)";
const std::string kZeroOutside =
    "(all(greaterThanEqual(c, ivec2(0))) && all(lessThan(c, textureSize(field, 0))) ? texelFetch(field, c, 0) : vec4(0.0))";

// The midpoint rule with the velocity read by `u(x)`.
std::string midpoint(const std::string& u = "sampleField(velocity, x).xy") {
  return "#define u(x) " + u + "\n    vec2 mid = p - 0.5 * h * u(p);\n    return p - h * u(mid);\n#undef u\n";
}

// maccormack.glsl returning `result`, with `corrected` = the right correction available.
std::string macCormackFile(const std::string& result) {
  return "vec4 maccormack(vec4 phiN, vec4 phiHat, vec4 phiBack, vec4 lo, vec4 hi, bool limit) {\n"
         "    vec4 corrected = phiHat + 0.5 * (phiN - phiBack);\n"
         "    return " + result + ";\n}\n";
}

// What an answer that returns its input is told, and no other.
const std::string kUnchanged = "unchanged input?";

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise backtrace() {
  // Bilinear written out, the midpoint in one expression: other rounding, the same answer.
  const std::string sample = "#ifdef SF_HARDWARE_FILTER\n    return sampleHardware(field, p);\n#else\n" + bilinear(kClamped) + "#endif\n";
  const std::string trace = "    return p - h * sampleField(velocity, p - sampleField(velocity, p).xy * (h / 2.0)).xy;\n";
  return {"01.1", "backtrace-bilinear", kAdvect, {kUnchanged, "the dye did not move"}, advectFile(sample, trace),
          {Wrong{"NoMotion", advectFile(kSample, "    return p;\n"), {"the dye did not move", "unchanged input?"}},
           // The chapter's reference is the midpoint rule; an Euler step is a different scheme and
           // must fail, with a report that says so.
           Wrong{"Euler", advectFile(kSample, "    return p - h * sampleField(velocity, p).xy;\n"), {"single Euler step"}},
           Wrong{"WrongSignOfH", advectFile(kSample, midpoint("-sampleField(velocity, x).xy")), {"the wrong way"}},
           Wrong{"AbsoluteH", advectFile(kSample, "    float k = abs(h);\n    vec2 mid = p - 0.5 * k * sampleField(velocity, p).xy;\n"
                                                  "    return p - k * sampleField(velocity, mid).xy;\n"), {}},
           Wrong{"FixedH", advectFile(kSample, "    float k = 2.5;\n    vec2 mid = p - 0.5 * k * sampleField(velocity, p).xy;\n"
                                               "    return p - k * sampleField(velocity, mid).xy;\n"), {}},
           Wrong{"SwappedComponents", advectFile(kSample, midpoint("sampleField(velocity, x).yx")), {"u and v swapped"}},
           // The full step taken instead of the half step to the midpoint.
           Wrong{"MidpointAWholeStepBack", advectFile(kSample, "    vec2 mid = p - h * sampleField(velocity, p).xy;\n"
                                                               "    return p - h * sampleField(velocity, mid).xy;\n"),
                 {"the whole step taken to find the midpoint"}},
           // Heun's rule: second order too, but not the chapter's rule; the check says why it asks
           // for the midpoint rule (the two part where the path leaves the grid).
           Wrong{"Heun", advectFile(kSample, "    vec2 u0 = sampleField(velocity, p).xy;\n"
                                             "    vec2 u1 = sampleField(velocity, p - h * u0).xy;\n"
                                             "    return p - h * 0.5 * (u0 + u1);\n"),
                 {"Heun's rule"}},
           Wrong{"NearestCell", advectFile("    return fetchClamped(field, ivec2(floor(p)));\n", midpoint()), {"nearest-cell"}},
           // Always the texture unit, whatever SF_HARDWARE_FILTER says: the check's textures do not
           // filter, so this reads the nearest cell.
           Wrong{"HardwareOnly", advectFile("    return sampleHardware(field, p);\n", midpoint()), {"nearest-cell"}},
           Wrong{"VelocityByTexelFetch", advectFile(kSample, midpoint("texelFetch(velocity, ivec2(x), 0).xy")), {}},
           Wrong{"BilinearZeroOutside", advectFile(bilinear(kZeroOutside), midpoint()), {"beyond the walls read as 0"}},
           Wrong{"BilinearWeightsFlipped", advectFile(bilinear(kClamped, "1.0 - f"), midpoint()), {"bilinear weights swapped"}},
           // Cell centres taken at whole numbers: every read half a cell off.
           Wrong{"BilinearOffByHalfACell", advectFile(bilinearFrom("p", "floor(q)", "q - floor(q)"), midpoint()), {"off by half a cell"}},
           // int() truncates towards zero: right for positive positions, wrong beyond the west and
           // south walls, where departure points are negative. Two ways to write the weights.
           Wrong{"BilinearIntNotFloor", advectFile(bilinearFrom("p - 0.5", "vec2(ivec2(q))", "q - vec2(ivec2(q))"), midpoint()),
                 {"int() in place of floor()"}},
           Wrong{"BilinearIntNotFloorFract", advectFile(bilinearFrom("p - 0.5", "vec2(ivec2(q))", "fract(q)"), midpoint()),
                 {"int() in place of floor()"}}},
          kUnchanged};
}

sf::test::Exercise macCormack() {
  return {"01.2", "maccormack-correction", kMacCormack, {"no correction"},
          "vec4 maccormack(vec4 phiN, vec4 phiHat, vec4 phiBack, vec4 lo, vec4 hi, bool limit) {\n"
          "    vec4 v = phiHat + (phiN - phiBack) * 0.5;\n"
          "    if (limit) v = max(lo, min(hi, v));\n"
          "    return v;\n}\n",
          {Wrong{"NoCorrection", macCormackFile("phiHat"), {"no correction"}},
           Wrong{"WrongSign", macCormackFile("limit ? clamp(phiHat - 0.5 * (phiN - phiBack), lo, hi) : phiHat - 0.5 * (phiN - phiBack)"),
                 {"wrong sign"}},
           Wrong{"FullCorrection", macCormackFile("limit ? clamp(phiHat + (phiN - phiBack), lo, hi) : phiHat + (phiN - phiBack)"),
                 {"the whole of"}},
           // Fails on the sharp-edged case with the limiter on, where the correction overshoots.
           Wrong{"LimiterMissing", macCormackFile("corrected"), {"the limiter is missing"}},
           Wrong{"LimiterAlwaysOn", macCormackFile("clamp(corrected, lo, hi)"), {"clamped although limit is false"}},
           Wrong{"ClampToZeroOne", macCormackFile("limit ? clamp(corrected, 0.0, 1.0) : corrected"), {"a fixed range [0, 1]"}},
           Wrong{"BfeccCompensationInstead", macCormackFile("phiN + 0.5 * (phiN - phiBack)"), {}}},
          kUnchanged};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter01, backtrace(), macCormack());

TEST(Exercise01_1, ShaderThatDoesNotCompileFailsWithItsLine) {
  sf::test::expectBuildErrorAt("backtrace-bilinear", kAdvect, advectFile(kSample, "    return oops;\n"), "advect.glsl:10:");
}

TEST(Exercise01_2, ShaderThatDoesNotCompileFailsWithItsLine) {
  sf::test::expectBuildErrorAt("maccormack-correction", kMacCormack, macCormackFile("oops"), "maccormack.glsl:3:");
}

TEST(Exercise01_2, UnsolvedBacktraceDoesNotMatter) {
  // The learner's advect.glsl still the stub, maccormack.glsl solved: 01.2 is solved.
  const fs::path root = sf::test::scratchDir();
  fs::create_directories(root / "01_advection");
  fs::copy_file(sf::sourceRoot() / "exercises" / kAdvect, root / kAdvect);
  const auto r = runCheck("maccormack-correction", ShaderLibrary({root, sf::sourceRoot() / "shaders"}));
  EXPECT_TRUE(r.passed) << r.report;
}

// ---- ./course check 01 as a learner runs it -----------------------------------------------

namespace {
const std::string kProgram = sf::test::program("exercises");
}

TEST(Exercises01Cli, StubsFailWithWhatWasExpected) {
  if (sf::test::editedSinceCommit("exercises/" + kAdvect) || sf::test::editedSinceCommit("exercises/" + kMacCormack))
    GTEST_SKIP() << "a chapter 01 stub differs from the committed one (your solution): nothing to test here";
  const auto r = sf::test::runCommand(kProgram + " check 01");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("(the CPU reference), your shader gave"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the dye did not move"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no correction"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 of 2 exercises solved"), std::string::npos) << r.output;
}

TEST(Exercises01Cli, ReferenceSolutionsInPlacePass) {
  const fs::path tree = sf::test::scratchDir();
  fs::copy(sf::sourceRoot() / "shaders", tree / "shaders", fs::copy_options::recursive);
  fs::copy(sf::sourceRoot() / "exercises", tree / "exercises", fs::copy_options::recursive);
  for (const char* file : {"01_advection/advect.glsl", "01_advection/maccormack.glsl"})
    fs::copy_file(tree / "shaders" / file, tree / "exercises" / file, fs::copy_options::overwrite_existing);
  const auto r = sf::test::runCommand("cd / && SF_ROOT='" + tree.string() + "' " + kProgram + " check 01");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("2 of 2 exercises solved"), std::string::npos) << r.output;
}
