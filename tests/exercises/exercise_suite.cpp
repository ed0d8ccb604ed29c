// The tests every exercise gets, over the table each chapter's test file gives SF_EXERCISE_TESTS
// (support.h): the reference passes the check, the shipped stub fails it, another right writing
// passes it, and every wrong answer is rejected for the answer's sake, told what was expected and
// named where the table says how.
#include <algorithm>

#include "support.h"

using sf::exercises::runCheck;
using sf::test::Exercise;

TEST_P(ExerciseCheck, ReferencePasses) { sf::test::expectReferencePasses(GetParam().check); }

// Run with the learner's files, as ./course check does; skipped when the learner has edited the
// stub since the last commit (their solution is there, not the stub).
TEST_P(ExerciseCheck, ShippedStubFails) {
  const Exercise& e = GetParam();
  const std::string stub = "exercises/" + e.file;
  if (sf::test::editedSinceCommit(stub)) GTEST_SKIP() << stub << " differs from the committed stub (your solution)";
  const auto r = runCheck(e.check, sf::gl::ShaderLibrary::learner());
  EXPECT_FALSE(r.passed) << r.report;
  for (const std::string& text : e.stubSays) EXPECT_NE(r.report.find(text), std::string::npos) << "'" << text << "' in:\n" << r.report;
}

// The tolerance accepts a right answer that rounds otherwise.
TEST_P(ExerciseCheck, AnotherCorrectWritingPasses) {
  const Exercise& e = GetParam();
  const auto r = runCheck(e.check, sf::test::libraryWith(e.file, e.anotherWriting));
  EXPECT_TRUE(r.passed) << r.report;
}

TEST_P(ExerciseWrongAnswer, IsRejected) {
  const Exercise& e = GetParam().exercise;
  const sf::test::WrongAnswer& w = GetParam().answer;
  const auto r = runCheck(e.check, sf::test::libraryWith(e.file, w.file));
  ASSERT_FALSE(r.passed) << w.name << " passed the check:\n" << r.report;
  EXPECT_EQ(r.report.find("does not build"), std::string::npos) << "the variant must compile:\n" << r.report;
  EXPECT_NE(r.report.find("expected"), std::string::npos) << r.report;
  for (const std::string& text : w.mustSay)
    EXPECT_NE(r.report.find(text), std::string::npos) << "the report should say '" << text << "':\n" << r.report;
  const std::string& reserved = e.saidOnlyWhereListed;
  if (!reserved.empty() && std::find(w.mustSay.begin(), w.mustSay.end(), reserved) == w.mustSay.end()) {
    EXPECT_EQ(r.report.find(reserved), std::string::npos) << "only an answer that earns it is told '" << reserved << "':\n" << r.report;
  }
}
