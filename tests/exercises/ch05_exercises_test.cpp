// Chapter 05's exercises, 05.1 (the PIC/FLIP blend), 05.2 (the RK2 move and its domain clamp)
// and 05.3 (the PIC share for a half-life of the noise), as data for the exercise suite
// (support.h): the reference passes each check, the shipped stub fails it, and so does every
// trivial or nearly-right answer, each named where the check can name the mistake. Below them,
// what is 05's own: 05.2 stands without chapter 01 solved, and the report of 05.3 measures the
// half-life.
#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kMove = "05_pic_flip_liquid/move_particle.glsl";

std::string blendFile(const std::string& body) { return "vec2 picFlipBlend(vec2 up, vec2 oldGrid, vec2 newGrid, float r) {\n" + body + "}\n"; }
std::string shareFile(const std::string& body) { return "float picShareForHalfLife(float steps) {\n" + body + "}\n"; }

// The move file with a given clamp and a given moveParticle body (velocityAtPoint as shipped).
const std::string kRightClamp = "    float gap = WALL_GAP / cells;\n    return clamp(x, vec2(gap), vec2(1.0 - gap));\n";
// Euler's step when integrator is 1, and the midpoint of the RK2 step, both kept in the domain.
const std::string kEulerBranch = "    if (integrator == 1) return clampToDomain(x + dt * velocityAtPoint(velocity, x, cells), cells);\n";
const std::string kClampedMidpoint = "    vec2 mid = clampToDomain(x + 0.5 * dt * velocityAtPoint(velocity, x, cells), cells);\n";
const std::string kRightMove = kEulerBranch + kClampedMidpoint + "    return clampToDomain(x + dt * velocityAtPoint(velocity, mid, cells), cells);\n";
std::string moveFile(const std::string& clampBody, const std::string& moveBody) {
  return "#include \"01_advection/advect.glsl\"\n"
         "vec2 clampToDomain(vec2 x, float cells) {\n" + clampBody + "}\n"
         "vec2 velocityAtPoint(sampler2D velocity, vec2 x, float cells) {\n    return sampleField(velocity, x * cells).xy;\n}\n"
         "vec2 moveParticle(sampler2D velocity, vec2 x, float dt, float cells, int integrator) {\n" + moveBody + "}\n";
}

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise picFlipBlend() {
  // FLIP plus r times the gap between PIC and FLIP, through mix(): the same numbers to rounding.
  return {"05.1", "pic-flip-blend", "05_pic_flip_liquid/pic_flip_blend.glsl", {"keeps its own velocity"},
          blendFile("    return mix(up + newGrid - oldGrid, newGrid, r);\n"),
          {Wrong{"Zero", blendFile("    return vec2(0.0);\n"), {}},
           Wrong{"OwnVelocity", blendFile("    return up;\n"), {"keeps its own velocity"}},
           Wrong{"GridVelocity", blendFile("    return newGrid;\n"), {"pure PIC"}},
           Wrong{"PureFlip", blendFile("    return up + (newGrid - oldGrid);\n"), {"pure FLIP"}},
           Wrong{"SharesExchanged", blendFile("    return (1.0 - r) * newGrid + r * (up + newGrid - oldGrid);\n"), {"exchanged"}},
           Wrong{"ChangeSubtracted", blendFile("    return r * newGrid + (1.0 - r) * (up - (newGrid - oldGrid));\n"), {"subtracts"}},
           Wrong{"NewNotChange", blendFile("    return r * newGrid + (1.0 - r) * (up + newGrid);\n"), {"not its change"}},
           Wrong{"PicFromOld", blendFile("    return r * oldGrid + (1.0 - r) * (up + newGrid - oldGrid);\n"), {"old velocity"}},
           Wrong{"ComponentsSwapped", blendFile("    return (r * newGrid + (1.0 - r) * (up + newGrid - oldGrid)).yx;\n"), {}}}};
}

sf::test::Exercise moveParticle() {
  // min/max for the clamp, the midpoint's velocity in a variable, Euler in the else branch.
  const std::string another = moveFile("    float gap = WALL_GAP / cells;\n    return max(vec2(gap), min(x, vec2(1.0 - gap)));\n",
                                       "    vec2 u0 = velocityAtPoint(velocity, x, cells);\n"
                                       "    if (integrator != 0) return clampToDomain(x + dt * u0, cells);\n"
                                       "    vec2 u1 = velocityAtPoint(velocity, clampToDomain(x + (0.5 * dt) * u0, cells), cells);\n"
                                       "    return clampToDomain(x + dt * u1, cells);\n");
  return {"05.2", "rk2-move-clamp", kMove, {"do not move"}, another,
          {Wrong{"Still", moveFile(kRightClamp, "    return x;\n"), {"do not move"}},
           Wrong{"EulerForRk2", moveFile(kRightClamp, "    return clampToDomain(x + dt * velocityAtPoint(velocity, x, cells), cells);\n"),
                 {"one Euler step"}},
           Wrong{"Rk2ForEuler",
                 moveFile(kRightClamp, kClampedMidpoint + "    return clampToDomain(x + dt * velocityAtPoint(velocity, mid, cells), cells);\n"),
                 {"integrator 1 runs the midpoint rule"}},
           Wrong{"MidpointNotClamped",
                 moveFile(kRightClamp, kEulerBranch + "    vec2 mid = x + 0.5 * dt * velocityAtPoint(velocity, x, cells);\n"
                                                      "    return clampToDomain(x + dt * velocityAtPoint(velocity, mid, cells), cells);\n"),
                 {"midpoint is not clamped"}},
           Wrong{"EndNotClamped",
                 moveFile(kRightClamp, "    if (integrator == 1) return x + dt * velocityAtPoint(velocity, x, cells);\n" + kClampedMidpoint +
                                           "    return x + dt * velocityAtPoint(velocity, mid, cells);\n"),
                 {"end of the step is not clamped"}},
           Wrong{"NoClampAtAll", moveFile("    return x;\n", kRightMove), {"nothing is clamped"}},
           Wrong{"ClampOnTheWalls", moveFile("    return clamp(x, vec2(0.0), vec2(1.0));\n", kRightMove), {"in [0, 1], on the walls"}},
           Wrong{"GapInDomainUnits", moveFile("    return clamp(x, vec2(WALL_GAP), vec2(1.0 - WALL_GAP));\n", kRightMove),
                 {"WALL_GAP in domain units"}},
           Wrong{"StepFromMidpoint",
                 moveFile(kRightClamp, kEulerBranch + kClampedMidpoint + "    return clampToDomain(mid + dt * velocityAtPoint(velocity, mid, cells), cells);\n"),
                 {"from the midpoint"}},
           Wrong{"HalfStepTwice",
                 moveFile(kRightClamp, kEulerBranch + kClampedMidpoint + "    return clampToDomain(mid + 0.5 * dt * velocityAtPoint(velocity, mid, cells), cells);\n"),
                 {}}}};
}

sf::test::Exercise picShare() {
  return {"05.3", "pic-share", "05_pic_flip_liquid/pic_share.glsl", {"the paper's r = 0.05 whatever the half-life"},
          shareFile("    return 1.0 - pow(0.5, 1.0 / steps);\n"),
          {Wrong{"PapersShare", shareFile("    return 0.05;\n"), {"whatever the half-life"}},
           Wrong{"SmallShareApproximation", shareFile("    return log(2.0) / steps;\n"), {"small-r approximation"}},
           Wrong{"StraightLine", shareFile("    return 0.5 / steps;\n"), {"geometrically"}},
           Wrong{"WholeOverSteps", shareFile("    return 1.0 / steps;\n"), {"1 / steps"}},
           Wrong{"FlipShare", shareFile("    return pow(0.5, 1.0 / steps);\n"), {"the FLIP share"}},
           Wrong{"ExponentUpsideDown", shareFile("    return 1.0 - pow(0.5, steps);\n"), {"upside down"}},
           Wrong{"OverE", shareFile("    return 1.0 - exp(-1.0 / steps);\n"), {"1/e"}},
           Wrong{"NearMiss", shareFile("    return 1.0 - pow(0.5, 1.0 / (steps + 0.05));\n"), {}},
           Wrong{"Zero", shareFile("    return 0.0;\n"), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter05, picFlipBlend(), moveParticle(), picShare());

// Chapter 01's exercise file (advect.glsl) as shipped must not make a right 05.2 fail.
TEST(Exercise05_2, RightAnswerPassesWithChapter01sStub) {
  const std::filesystem::path root = sf::test::scratchDir();
  sf::test::writeText(root / kMove, moveFile(kRightClamp, kRightMove));
  const ShaderLibrary library({root, sf::sourceRoot() / "exercises", sf::sourceRoot() / "shaders"});
  const auto r = runCheck("rk2-move-clamp", library);
  EXPECT_TRUE(r.passed) << r.report;
}

// The report measures the learner's shares through the chapter's blend: half is left each time
// when they are right.
TEST(Exercise05_3, ReportMeasuresTheHalfLife) {
  const auto r = runCheck("pic-share", ShaderLibrary::reference());
  EXPECT_NE(r.report.find("5 steps 0.500, 14 steps 0.500, 40 steps 0.500, 200 steps 0.500"), std::string::npos) << r.report;
}
