// Chapter 07's exercises, 07.1 (the box's signed distance and gradient), 07.2 (the velocity at a
// moving wall) and 07.3 (the stiffness that stops a falling drop), as data for the exercise suite
// (support.h): the reference passes each check, the shipped stub fails it, and so does every
// trivial or nearly-right answer, each named where the check can name the mistake. Below them,
// what is 07's own: the report of 07.3 measures how deep the drop goes.
#include <regex>

#include "support.h"

using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kStiffness = "07_obstacles/stopping_stiffness.glsl";

std::string boxFile(const std::string& body) { return "vec3 boxDistance(vec2 p, vec2 halfSize) {\n" + body + "}\n"; }
std::string wallFile(const std::string& body) {
  return "vec2 boundaryVelocity(vec2 u, vec2 obstacleVelocity, vec2 normal) {\n" + body + "}\n";
}

// The pieces most answers start from: how far beyond each face, p's quadrant, the part outside.
const std::string kQ =
    "    vec2 q = abs(p) - halfSize;\n"
    "    vec2 s = vec2(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0);\n"
    "    vec2 beyond = max(q, 0.0);\n"
    "    float outside = length(beyond);\n"
    "    float inside = max(q.x, q.y);\n"
    "    vec2 face = q.x > q.y ? vec2(s.x, 0.0) : vec2(0.0, s.y);\n";
// A body that is right everywhere but for the outside's phi/gradient or the inside's.
std::string boxWith(const std::string& outsideReturn, const std::string& insideReturn) {
  return boxFile(kQ + "    if (q.x > 0.0 || q.y > 0.0) return " + outsideReturn + ";\n    return " + insideReturn + ";\n");
}
const std::string kRightOutside = "vec3(outside, s * beyond / outside)";
const std::string kRightInside = "vec3(inside, face)";

const std::string kApproach = "    float approach = dot(u - obstacleVelocity, normal);\n";
std::string stiffnessFile(const std::string& body) {
  return "const float SPLAT_RADIUS = 3.0;\nconst float CELL = 1.0 / 128.0;\nconst float REST_DENSITY = 1.0;\n"
         "const float GRAVITY = 9.81;\nfloat stiffnessToStop(float speed) {\n    float ramp = SPLAT_RADIUS * CELL;\n" +
         body + "}\n";
}

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise boxDistance() {
  // Inigo Quilez's one-line distance, the outside and inside parts added, and the gradient from
  // normalize() and step(): the same numbers to rounding.
  return {"07.1", "box-distance", "07_obstacles/box_sdf.glsl", {"the box is nowhere"},
          boxFile("    vec2 q = abs(p) - halfSize;\n"
                  "    float phi = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0);\n"
                  "    vec2 g = phi > 0.0 ? normalize(max(q, 0.0)) : (q.x > q.y ? vec2(1.0, 0.0) : vec2(0.0, 1.0));\n"
                  "    return vec3(phi, g * vec2(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0));\n"),
          {Wrong{"Nowhere", boxFile("    return vec3(1.0, 0.0, 0.0);\n"), {"the box is nowhere"}},
           Wrong{"Zero", boxFile("    return vec3(0.0);\n"), {}},
           Wrong{"Circle", boxFile("    return vec3(length(p) - min(halfSize.x, halfSize.y), normalize(p));\n"), {}},
           Wrong{"ClampedPointOnly", boxWith(kRightOutside, "vec3(length(p - clamp(p, -halfSize, halfSize)), face)"), {"phi is 0 inside"}},
           Wrong{"PositiveInside", boxWith(kRightOutside, "vec3(-inside, face)"), {"phi is positive inside"}},
           Wrong{"FartherFace", boxWith(kRightOutside, "vec3(min(q.x, q.y), face)"), {"farther face"}},
           Wrong{"ChebyshevBeyondCorners", boxWith("vec3(inside, s * beyond / outside)", kRightInside), {"Chebyshev"}},
           Wrong{"HalfSizesSwapped",
                 boxFile("    halfSize = halfSize.yx;\n" + kQ +
                         "    if (q.x > 0.0 || q.y > 0.0) return vec3(outside, s * beyond / outside);\n    return vec3(inside, face);\n"),
                 {"half sizes are swapped"}},
           Wrong{"NotNormalised", boxWith("vec3(outside, s * beyond)", kRightInside), {"not normalised"}},
           Wrong{"CornerSigns", boxWith("vec3(outside, s * step(0.0, q))", kRightInside), {"(+-1, +-1)"}},
           Wrong{"CornerFaceNormal", boxWith("vec3(outside, q.x > 0.0 && q.y > 0.0 ? face : s * beyond / outside)", kRightInside),
                 {"a face's normal"}},
           Wrong{"InwardInside", boxWith(kRightOutside, "vec3(inside, -face)"), {"points into the box"}},
           Wrong{"NoQuadrant", boxWith("vec3(outside, beyond / outside)", "vec3(inside, abs(face))"), {"quadrant"}}}};
}

sf::test::Exercise boundaryVelocity() {
  // The fluid's own normal part taken out and the obstacle's put in: the same vector.
  return {"07.2", "boundary-velocity", "07_obstacles/boundary_velocity.glsl", {"flows into the obstacle"},
          wallFile("    return u - dot(u, normal) * normal + dot(obstacleVelocity, normal) * normal;\n"),
          {Wrong{"Unchanged", wallFile("    return u;\n"), {"flows into the obstacle"}},
           Wrong{"Zero", wallFile("    return vec2(0.0);\n"), {}},
           Wrong{"ObstacleVelocity", wallFile("    return obstacleVelocity;\n"), {"no slip"}},
           Wrong{"AbsoluteNormal", wallFile("    return u - dot(u, normal) * normal;\n"), {"not the normal velocity relative"}},
           Wrong{"TangentialRemoved", wallFile("    return dot(obstacleVelocity, normal) * normal;\n"), {"tangential part is gone"}},
           Wrong{"WrongSign", wallFile(kApproach + "    return u + approach * normal;\n"), {"wrong sign"}},
           Wrong{"ObstacleFrame", wallFile(kApproach + "    return u - obstacleVelocity - approach * normal;\n"), {"relative to the obstacle"}},
           Wrong{"OnlyApproaching", wallFile(kApproach + "    return approach < 0.0 ? u - approach * normal : u;\n"), {"only fluid approaching"}},
           Wrong{"AlongTheSurface",
                 wallFile("    vec2 t = vec2(-normal.y, normal.x);\n    return u - dot(u - obstacleVelocity, t) * t;\n"), {"along the surface"}},
           Wrong{"HalfRemoved", wallFile(kApproach + "    return u - 0.5 * approach * normal;\n"), {}}}};
}

sf::test::Exercise stoppingStiffness() {
  // Through the braking acceleration: the push k rho0 / (2 l dx) minus g must stop v over l dx.
  return {"07.3", "stopping-stiffness", kStiffness, {"the chapter's default k whatever the speed", "never stops"},
          stiffnessFile("    float braking = speed * speed / (2.0 * ramp) + GRAVITY;\n"
                        "    return braking * 2.0 * ramp / REST_DENSITY;\n"),
          {Wrong{"DefaultK", stiffnessFile("    return 0.1;\n"), {"default k whatever the speed"}},
           Wrong{"NoGravity", stiffnessFile("    return speed * speed / REST_DENSITY;\n"), {"gravity left out"}},
           Wrong{"GravityHelps", stiffnessFile("    return (speed * speed - 2.0 * GRAVITY * ramp) / REST_DENSITY;\n"),
                 {"wrong side"}},
           Wrong{"SteepRamp", stiffnessFile("    return (speed * speed + 2.0 * GRAVITY * ramp) / (2.0 * REST_DENSITY);\n"),
                 {"twice as steep"}},
           Wrong{"StoppedTooDeep", stiffnessFile("    return (speed * speed + 4.0 * GRAVITY * ramp) / (2.0 * REST_DENSITY);\n"),
                 {"a splat radius inside"}},
           Wrong{"NoHalf", stiffnessFile("    return (2.0 * speed * speed + 2.0 * GRAVITY * ramp) / REST_DENSITY;\n"),
                 {"without its 1/2"}},
           Wrong{"NearMiss", stiffnessFile("    return (speed * speed + 2.0 * 9.8 * ramp) / REST_DENSITY;\n"), {}}}};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter07, boxDistance(), boundaryVelocity(), stoppingStiffness());

// The drop the report measures stops on the surface with the right k, and inside the obstacle
// with a softer one.
TEST(Exercise07_3, ReportMeasuresTheDepth) {
  const auto right = runCheck("stopping-stiffness", ShaderLibrary::reference());
  EXPECT_EQ(right.report.find("never stops"), std::string::npos) << right.report;
  EXPECT_FALSE(std::regex_search(right.report, std::regex(": -(0\\.0[1-9]|0\\.[1-9]|[1-9])")))
      << "a drop went a hundredth of a cell or more inside with the right k:\n" << right.report;
  const auto soft = runCheck("stopping-stiffness", sf::test::libraryWith(kStiffness, stiffnessFile("    return speed * speed / REST_DENSITY;\n")));
  EXPECT_NE(soft.report.find("1 domain/s: -"), std::string::npos) << "without gravity the drop goes in:\n" << soft.report;
}
