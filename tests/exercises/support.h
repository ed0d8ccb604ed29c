// The exercise tests' table: each chapter's test file describes its exercises as data (an
// `Exercise`: the check, the learner's file, what the shipped stub's report says, another right
// writing, the wrong answers and what each must be told) and SF_EXERCISE_TESTS turns that data
// into the same tests for every exercise (exercise_suite.cpp): the reference passes, the shipped
// stub fails, the other writing passes, every wrong answer is rejected and named. A chapter file
// then holds only its exercises' data and the tests that are truly its own. Each answer is a
// whole file written into a scratch root that stands in front of shaders/, as exercises/ does
// for a learner.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "check.h"
#include "gl/paths.h"
#include "gl/shader.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

namespace sf::test {

// True when the learner has edited `file` (relative to the source root) since the last commit:
// then the shipped stub is gone, and tests that expect the stub to fail must skip, not go red.
// Only a git checkout can tell; elsewhere the file counts as the shipped stub.
inline bool editedSinceCommit(const std::string& file) {
  const std::string git = "git -C '" + sourceRoot().string() + "' ";
  if (runCommand(git + "rev-parse --is-inside-work-tree").exitCode != 0) return false;
  return runCommand(git + "diff --quiet HEAD -- '" + file + "'").exitCode != 0;
}

// The shader library a learner's checks see: `file` (relative to shaders/, such as
// "01_advection/advect.glsl") reads `text` from a fresh scratch root standing in front of
// shaders/, as exercises/ does; every other file comes from shaders/.
inline gl::ShaderLibrary libraryWith(const std::string& file, const std::string& text) {
  const std::filesystem::path root = scratchDir();
  writeText(root / file, text);
  return gl::ShaderLibrary({root, sourceRoot() / "shaders"});
}

// A wrong answer that an exercise's check must reject: a name for the test, the learner's whole
// file, and what the report must say about the mistake (each of `mustSay`; none: no guess required).
struct WrongAnswer {
  const char* name;
  std::string file;
  std::vector<std::string> mustSay;
};
inline void PrintTo(const WrongAnswer& w, std::ostream* os) { *os << w.name; }

// One exercise as its tests see it.
struct Exercise {
  std::string id;                      // as the manifest numbers it, "01.2"
  std::string check;                   // the check's name, "maccormack-correction"
  std::string file;                    // the learner's file below shaders/; its stub is exercises/<file>
  std::vector<std::string> stubSays;   // what the shipped stub's report must say
  std::string anotherWriting;          // a right answer written otherwise (other rounding): it must pass
  std::vector<WrongAnswer> wrong;      // answers the check must reject
  // A diagnosis that only some wrong answers earn: a wrong answer's report gives it only where
  // the answer lists it in mustSay ("unchanged input?" for an answer that returns its input).
  std::string saidOnlyWhereListed = "";
};
inline void PrintTo(const Exercise& e, std::ostream* os) { *os << e.id; }

// A wrong answer with the exercise it answers.
struct WrongAnswerCase {
  Exercise exercise;
  WrongAnswer answer;
};
inline void PrintTo(const WrongAnswerCase& c, std::ostream* os) { *os << c.exercise.id << ' ' << c.answer.name; }

// Every exercise's wrong answers, one case each, in the table's order.
inline std::vector<WrongAnswerCase> wrongAnswersOf(const std::vector<Exercise>& exercises) {
  std::vector<WrongAnswerCase> cases;
  for (const Exercise& e : exercises)
    for (const WrongAnswer& w : e.wrong) cases.push_back({e, w});
  return cases;
}

// Test names: "Exercise01_2" for an exercise, "Exercise01_2_WrongSign" for one of its wrong answers.
inline std::string exerciseTestName(const std::string& id) {
  std::string name = "Exercise" + id;
  for (char& c : name)
    if (c == '.') c = '_';
  return name;
}
inline std::string exerciseName(const ::testing::TestParamInfo<Exercise>& info) { return exerciseTestName(info.param.id); }
inline std::string wrongAnswerName(const ::testing::TestParamInfo<WrongAnswerCase>& info) {
  return exerciseTestName(info.param.exercise.id) + "_" + info.param.answer.name;
}

// The course's own shaders pass `check`, and its report has no failed case.
inline void expectReferencePasses(const std::string& check) {
  const auto r = exercises::runCheck(check, gl::ShaderLibrary::reference());
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_EQ(r.report.find("FAIL"), std::string::npos) << r.report;
}

// `check` run with the learner's `file` (below shaders/) reading `text` fails because the file
// does not build, and its report gives the error at `where` ("advect.glsl:10:"), the line of
// the learner's own file.
inline void expectBuildErrorAt(const std::string& check, const std::string& file, const std::string& text, const std::string& where) {
  const auto r = exercises::runCheck(check, libraryWith(file, text));
  EXPECT_FALSE(r.passed);
  EXPECT_NE(r.report.find(where), std::string::npos) << r.report;
}

}  // namespace sf::test

// The tests every exercise gets (exercise_suite.cpp), over the exercises a chapter lists.
class ExerciseCheck : public ::testing::TestWithParam<sf::test::Exercise> {};
class ExerciseWrongAnswer : public ::testing::TestWithParam<sf::test::WrongAnswerCase> {};

// A chapter's exercises, each `sf::test::Exercise`, as tests named after `chapter`:
// SF_EXERCISE_TESTS(Chapter01, backtrace(), macCormack()).
#define SF_EXERCISE_TESTS(chapter, ...)                                                                                  \
  INSTANTIATE_TEST_SUITE_P(chapter, ExerciseCheck, ::testing::ValuesIn(std::vector<sf::test::Exercise>{__VA_ARGS__}), \
                           sf::test::exerciseName);                                                                      \
  INSTANTIATE_TEST_SUITE_P(chapter, ExerciseWrongAnswer, ::testing::ValuesIn(sf::test::wrongAnswersOf({__VA_ARGS__})),  \
                           sf::test::wrongAnswerName)
