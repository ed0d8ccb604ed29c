// Chapter 00's exercise 00.1 (the diffusion stencil) as data for the exercise suite (support.h):
// the reference passes its check, the shipped stub fails it, and so does every trivial or
// nearly-right answer; an answer wrong only along the walls is told so.
#include "support.h"

namespace {

const std::string kFile = "00_hello_grid/diffusion_stencil.glsl";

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
// What the report says of an answer right inside and wrong only along the walls.
const std::string kOnlyWalls = "on the edge of the grid";

using Wrong = sf::test::WrongAnswer;

sf::test::Exercise diffusionStencil() {
  return {"00.1", "diffusion-stencil", kFile, {"unchanged input?"},
          // Weights instead of the Laplacian, another rounding.
          stencil(kClamped, "(1.0 - 4.0 * alpha) * u + alpha * (south + north + west + east)"),
          {Wrong{"InputUnchanged", stencil(kClamped, "u"), {"unchanged input?"}},
           Wrong{"Zero", stencil(kClamped, "0.0"), {}},
           Wrong{"WrongSign", stencil(kClamped, "u - alpha * " + kLaplacian), {"wrong sign?"}},
           Wrong{"WrapAround", stencil(kWrapped, "u + alpha * " + kLaplacian), {kOnlyWalls, "wrap around to the opposite wall"}},
           Wrong{"ZeroOutside", stencil(kZeroOutside, "u + alpha * " + kLaplacian), {kOnlyWalls, "beyond the walls read as 0"}},
           // texelFetch itself, as a learner writes it: outside the texture its result is undefined;
           // llvmpipe (and most GPUs) give 0, which the check names, but any value fails it.
           Wrong{"PlainTexelFetch", stencil("#define get(f, p) texelFetch(f, p, 0).r\n", "u + alpha * " + kLaplacian), {kOnlyWalls}},
           Wrong{"ReflectingWalls", stencil(kReflected, "u + alpha * " + kLaplacian), {kOnlyWalls}},
           Wrong{"FixedAlpha", stencil(kClamped, "u + 0.23 * " + kLaplacian), {}},
           // x and y exchanged: the check's grids are not square, so this shows.
           Wrong{"SwappedAxes", stencil("#define get(f, p) fetchClamped(f, (p).yx).r\n", "u + alpha * " + kLaplacian), {}},
           Wrong{"OnlyX", stencil(kClamped, "u + alpha * (east + west - 2.0 * u)"), {}},
           Wrong{"Laplacian", stencil(kClamped, "alpha * " + kLaplacian), {}}},
          "unchanged input?"};
}

}  // namespace

SF_EXERCISE_TESTS(Chapter00, diffusionStencil());

TEST(Exercise00_1, ShaderThatDoesNotCompileFailsWithItsLine) {
  sf::test::expectBuildErrorAt("diffusion-stencil", kFile, "float diffuse(sampler2D field, ivec2 c, float alpha) {\n  return oops;\n}\n",
                               "diffusion_stencil.glsl:2:");
}
