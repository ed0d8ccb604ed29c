// Helpers shared by the exercise tests.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "gl/paths.h"
#include "check.h"
#include "gl/shader.h"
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

// The course's own shaders pass `check`, and its report has no failed case.
inline void expectReferencePasses(const std::string& check) {
  const auto r = exercises::runCheck(check, gl::ShaderLibrary::reference());
  EXPECT_TRUE(r.passed) << r.report;
  EXPECT_EQ(r.report.find("FAIL"), std::string::npos) << r.report;
}

// A wrong answer that an exercise's check must reject: a name for the test, the learner's whole
// file, and what the report must say about the mistake (nullptr: no guess required).
struct WrongAnswer {
  const char* name;
  std::string file;
  const char* mustSay;
};
inline void PrintTo(const WrongAnswer& w, std::ostream* os) { *os << w.name; }

// `check` run on `library` (the wrong answer's file in front of shaders/) fails, for the
// answer's sake and not because the file does not build, says what it expected, and names the
// mistake when the answer says it must.
inline void expectRejected(const WrongAnswer& w, const std::string& check, const gl::ShaderLibrary& library) {
  const auto r = exercises::runCheck(check, library);
  ASSERT_FALSE(r.passed) << w.name << " passed the check:\n" << r.report;
  EXPECT_EQ(r.report.find("does not build"), std::string::npos) << "the variant must compile:\n" << r.report;
  EXPECT_NE(r.report.find("expected"), std::string::npos) << r.report;
  if (w.mustSay) {
    EXPECT_NE(r.report.find(w.mustSay), std::string::npos) << "the report should say '" << w.mustSay << "':\n" << r.report;
  }
}

// The stub as shipped fails `check` (run with the learner's files, as ./course check does) and
// its report says each of `mustSay`; skipped when the learner has edited `stub` since the last
// commit (their solution is there, not the stub).
inline void expectShippedStubFails(const std::string& check, const std::string& stub, const std::vector<std::string>& mustSay) {
  if (editedSinceCommit(stub)) GTEST_SKIP() << stub << " differs from the committed stub (your solution)";
  const auto r = exercises::runCheck(check, gl::ShaderLibrary::learner());
  EXPECT_FALSE(r.passed) << r.report;
  for (const std::string& text : mustSay) EXPECT_NE(r.report.find(text), std::string::npos) << "'" << text << "' in:\n" << r.report;
}

}  // namespace sf::test
