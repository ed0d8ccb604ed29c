// Chapter 00's exercise 00.1 (the diffusion stencil): the reference passes its check, the shipped
// stub fails it, and so does every trivial or nearly-right answer, each written into a temporary
// root that stands in front of shaders/ exactly as exercises/ does for a learner.
#include <gtest/gtest.h>

#include "check.h"
#include "support.h"
#include "support/gl_environment.h"

namespace fs = std::filesystem;
using sf::exercises::runCheck;
using sf::gl::ShaderLibrary;

namespace {

const std::string kCheck = "diffusion-stencil";
const std::string kStub = "exercises/00_hello_grid/diffusion_stencil.glsl";

// A library whose 00_hello_grid/diffusion_stencil.glsl is `body`, everything else from shaders/.
ShaderLibrary withStencil(const std::string& body) { return sf::test::libraryWith("00_hello_grid/diffusion_stencil.glsl", body); }

// The function around a body that computes `result` from u, east, west, north, south.
std::string stencil(const std::string& fetch, const std::string& result) {
  return "float diffuse(sampler2D field, ivec2 c, float alpha) {\n" + fetch +
         "    float u = get(field, c);\n"
         "    float east = get(field, c + ivec2(1, 0)), west = get(field, c + ivec2(-1, 0));\n"
         "    float north = get(field, c + ivec2(0, 1)), south = get(field, c + ivec2(0, -1));\n"
         "    return " + result + ";\n}\n";
}

// How a neighbour is read; the reference clamps to the edge cell.
const std::string kClamped = "#define get(f, p) fetchClamped(f, p).r\n";
const std::string kWrapped =
    "#define get(f, p) texelFetch(f, (p + textureSize(f, 0)) % textureSize(f, 0), 0).r\n";
const std::string kZeroOutside =
    "#define get(f, p) (all(greaterThanEqual(p, ivec2(0))) && all(lessThan(p, textureSize(f, 0))) ? texelFetch(f, p, 0).r : 0.0)\n";
// Mirror about the edge cell's far side: the cell beyond the wall is the one next to the edge.
const std::string kReflected =
    "#define get(f, p) texelFetch(f, (textureSize(f, 0) - 1) - abs((textureSize(f, 0) - 1) - abs(p)), 0).r\n";
const std::string kLaplacian = "(east + west + north + south - 4.0 * u)";

struct Wrong {
  const char* name;
  std::string body;
  bool onlyWalls;  // the answer is right inside and wrong only along the walls
  const char* mustSay = nullptr;  // what the report must say about the mistake; nullptr: no diagnosis required
};

// Test names and failure messages show the variant's name, not its bytes.
void PrintTo(const Wrong& w, std::ostream* os) { *os << w.name; }

class TrivialAnswer : public ::testing::TestWithParam<Wrong> {};

}  // namespace

TEST(Exercise00_1, ReferencePasses) { sf::test::expectReferencePasses(kCheck); }

TEST(Exercise00_1, ShippedStubFails) { sf::test::expectShippedStubFails(kCheck, kStub, {"unchanged input?"}); }

TEST(Exercise00_1, AnotherCorrectWritingPasses) {
  // Weights instead of the Laplacian, another rounding: the tolerance must accept it.
  const auto r = runCheck(kCheck, withStencil(stencil(kClamped, "(1.0 - 4.0 * alpha) * u + alpha * (south + north + west + east)")));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST(Exercise00_1, ShaderThatDoesNotCompileFailsWithItsLine) {
  const auto r = runCheck(kCheck, withStencil("float diffuse(sampler2D field, ivec2 c, float alpha) {\n  return oops;\n}\n"));
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.report.find("diffusion_stencil.glsl:2:"), std::string::npos) << r.report;
}

TEST_P(TrivialAnswer, IsRejected) {
  const Wrong& w = GetParam();
  const auto r = runCheck(kCheck, withStencil(w.body));
  ASSERT_FALSE(r.passed) << w.name << " passed the check:\n" << r.report;
  EXPECT_NE(r.report.find("expected"), std::string::npos) << r.report;
  EXPECT_EQ(r.report.find("does not build"), std::string::npos) << "the variant must compile:\n" << r.report;
  if (w.onlyWalls) {
    EXPECT_NE(r.report.find("on the edge of the grid"), std::string::npos) << r.report;
  }
  if (w.mustSay) {
    EXPECT_NE(r.report.find(w.mustSay), std::string::npos) << "the report should say '" << w.mustSay << "':\n" << r.report;
  }
  // "unchanged input?" only when the answer really returns its input.
  if (std::string(w.name) != "InputUnchanged") {
    EXPECT_EQ(r.report.find("unchanged input?"), std::string::npos) << r.report;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Exercise00_1, TrivialAnswer,
    ::testing::Values(
        Wrong{"InputUnchanged", stencil(kClamped, "u"), false, "unchanged input?"},
        Wrong{"Zero", stencil(kClamped, "0.0"), false},
        Wrong{"WrongSign", stencil(kClamped, "u - alpha * " + kLaplacian), false, "wrong sign?"},
        Wrong{"WrapAround", stencil(kWrapped, "u + alpha * " + kLaplacian), true, "wrap around to the opposite wall"},
        Wrong{"ZeroOutside", stencil(kZeroOutside, "u + alpha * " + kLaplacian), true, "beyond the walls read as 0"},
        // texelFetch itself, as a learner writes it: outside the texture its result is undefined;
        // llvmpipe (and most GPUs) give 0, which the check names, but any value fails it.
        Wrong{"PlainTexelFetch", stencil("#define get(f, p) texelFetch(f, p, 0).r\n", "u + alpha * " + kLaplacian), true},
        Wrong{"ReflectingWalls", stencil(kReflected, "u + alpha * " + kLaplacian), true},
        Wrong{"FixedAlpha", stencil(kClamped, "u + 0.23 * " + kLaplacian), false},
        // x and y exchanged: the check's grids are not square, so this shows.
        Wrong{"SwappedAxes", stencil("#define get(f, p) fetchClamped(f, (p).yx).r\n", "u + alpha * " + kLaplacian), false},
        Wrong{"OnlyX", stencil(kClamped, "u + alpha * (east + west - 2.0 * u)"), false},
        Wrong{"Laplacian", stencil(kClamped, "alpha * " + kLaplacian), false}),
    [](const auto& info) { return std::string(info.param.name); });
