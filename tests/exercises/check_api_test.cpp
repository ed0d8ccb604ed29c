// compareGrids: the report a learner reads. It must count NaN as wrong, name the worst cell
// with both values, and say when only the walls are wrong.
#include <gtest/gtest.h>

#include "check.h"
#include "gl/paths.h"
#include "support/run_command.h"

using sf::cpu::Grid;
using sf::exercises::compareGrids;

TEST(CompareGrids, EqualGridsPass) {
  const Grid a = Grid::Constant(4, 5, 0.5f);
  const auto r = compareGrids("same", a, a, 1e-5f);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.report.rfind("ok", 0), 0u) << r.report;
}

TEST(CompareGrids, ReportNamesTheWorstCellAndBothValues) {
  const Grid expected = Grid::Constant(4, 5, 0.5f);
  Grid got = expected;
  got(2, 3) = 0.25f;  // cell (i = 3, j = 2), inside
  got(1, 1) = 0.45f;
  const auto r = compareGrids("case", got, expected, 1e-5f);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.report.find("2 of 20 cells"), std::string::npos) << r.report;
  EXPECT_NE(r.report.find("cell (3, 2): expected 0.5000 (the CPU reference), your shader gave 0.2500"), std::string::npos)
      << r.report;
  EXPECT_EQ(r.report.find("edge"), std::string::npos) << "an inside cell is wrong: " << r.report;
}

TEST(CompareGrids, NanIsWrong) {
  const Grid expected = Grid::Zero(3, 3);
  Grid got = expected;
  got(1, 1) = std::nanf("");
  const auto r = compareGrids("nan", got, expected, 1e-5f, &expected);
  EXPECT_FALSE(r.passed) << r.report;
  EXPECT_NE(r.report.find("not a number"), std::string::npos) << r.report;
}

TEST(CompareGrids, GuessesUnchangedInputAndWrongSign) {
  const Grid input = Grid::Constant(3, 3, 0.5f);
  const Grid expected = Grid::Constant(3, 3, 0.6f);
  const auto unchanged = compareGrids("u", input, expected, 1e-5f, &input);
  EXPECT_NE(unchanged.report.find("unchanged input?"), std::string::npos) << unchanged.report;
  const auto flipped = compareGrids("s", Grid::Constant(3, 3, 0.4f), expected, 1e-5f, &input);
  EXPECT_NE(flipped.report.find("wrong sign?"), std::string::npos) << flipped.report;
}

TEST(CompareGrids, SaysWhenOnlyTheEdgeIsWrong) {
  const Grid expected = Grid::Constant(5, 6, 1.0f);
  Grid got = expected;
  got.col(0) = 0.9f;
  got.row(4) = 0.9f;
  const auto r = compareGrids("walls", got, expected, 1e-5f);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.report.find("all of them on the edge"), std::string::npos) << r.report;
}

TEST(CompareGrids, NoUnchangedInputGuessWhenOnlyTheWorstCellKeptItsValue) {
  // Every cell changes but the worst one, which happens to keep its input: the input was not
  // returned unchanged, and the report must not say so.
  Grid input(3, 4), expected(3, 4);
  for (Eigen::Index k = 0; k < input.size(); ++k) input.data()[k] = 0.1f * float(k), expected.data()[k] = 0.1f * float(k) + 0.05f;
  expected(1, 2) = input(1, 2) + 0.5f;  // the worst cell: expected to change most
  Grid got = expected;
  got(1, 2) = input(1, 2);  // ... and left as it was
  got(0, 0) = expected(0, 0) + 0.01f;
  const auto r = compareGrids("one cell kept", got, expected, 1e-5f, &input);
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.report.find("cell (2, 1)"), std::string::npos) << r.report;
  EXPECT_EQ(r.report.find("unchanged input?"), std::string::npos) << r.report;
}

TEST(NameMistake, NamesTheFirstMistakeThatGivesTheResult) {
  const Grid before = Grid::Constant(4, 4, 0.5f);
  const std::vector<sf::exercises::Mistake> mistakes = {
      {"doubled", [](const Grid& g) { return Grid(2.0f * g); }},
      {"halved", [](const Grid& g) { return Grid(0.5f * g); }},
  };
  EXPECT_EQ(sf::exercises::nameMistake(Grid::Constant(4, 4, 0.25f), before, mistakes, 1e-5f), "\n      it looks like halved");
  EXPECT_EQ(sf::exercises::nameMistake(Grid::Constant(4, 4, 0.3f), before, mistakes, 1e-5f), "");
  // One cell in 16 off: recognised only when the share allows it.
  Grid almost = Grid::Constant(4, 4, 1.0f);
  almost(0, 0) = 0.9f;
  EXPECT_EQ(sf::exercises::nameMistake(almost, before, mistakes, 1e-5f), "");
  EXPECT_EQ(sf::exercises::nameMistake(almost, before, mistakes, 1e-5f, 0.9), "\n      it looks like doubled");
}

// ./course check judges an exercise by its own file alone: in the library it runs the check
// with, every other exercise's file is the course's own, and the exercise's own file is the
// learner's (an unsolved stub of chapter 04 must not fail a solved exercise of chapter 08 that
// #includes it, nor may the course's answer stand in for the learner's own file).
TEST(JudgedAlone, OtherExercisesFilesAreTheCoursesOwnAndItsOwnIsTheLearners) {
  const std::filesystem::path mine = sf::test::scratchDir();
  for (const char* name : {"04_splatting/kernel.glsl", "08_going_3d/splat3d_layer.glsl"})
    sf::test::writeText(mine / name, "// the learner's unsolved stub\n");
  const sf::gl::ShaderLibrary learner({mine, sf::sourceRoot() / "shaders"});
  sf::exercises::Exercise kernel, layer;
  kernel.id = "04.1", kernel.reference = "shaders/04_splatting/kernel.glsl";
  layer.id = "08.3", layer.reference = "shaders/08_going_3d/splat3d_layer.glsl";

  const auto alone = sf::exercises::judgedAlone(layer, {kernel, layer}, learner);
  const sf::gl::ShaderLibrary reference = sf::gl::ShaderLibrary::reference();
  EXPECT_EQ(sf::test::readText(alone.library().find("04_splatting/kernel.glsl")),
            sf::test::readText(reference.find("04_splatting/kernel.glsl")));
  EXPECT_EQ(sf::test::readText(alone.library().find("08_going_3d/splat3d_layer.glsl")), "// the learner's unsolved stub\n");
}
