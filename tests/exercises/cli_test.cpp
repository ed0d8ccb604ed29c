// build/bin/exercises as a learner runs it: exit codes, and messages that say what was expected.
#include <gtest/gtest.h>

#include "check.h"
#include "support.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("exercises");
const std::string kStub = "exercises/00_hello_grid/diffusion_stencil.glsl";

// A private source tree with shaders/ and exercises/ copies, for SF_ROOT.
fs::path copyOfTree() {
  const fs::path dir = sf::test::scratchDir();
  fs::copy(sf::sourceRoot() / "shaders", dir / "shaders", fs::copy_options::recursive);
  fs::copy(sf::sourceRoot() / "exercises", dir / "exercises", fs::copy_options::recursive);
  return dir;
}
}  // namespace

TEST(ExercisesCli, StubFailsWithWhatWasExpected) {
  if (sf::test::editedSinceCommit(kStub))
    GTEST_SKIP() << kStub << " differs from the committed stub (your solution): nothing to test here";
  const auto r = runCommand(kProgram + " check 00");
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("expected 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(the CPU reference), your shader gave"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 of 1 exercise solved"), std::string::npos) << r.output;
}

TEST(ExercisesCli, ReferenceSolutionInPlacePasses) {
  const fs::path tree = copyOfTree();
  fs::copy_file(tree / "shaders/00_hello_grid/diffusion_stencil.glsl", tree / kStub,
                fs::copy_options::overwrite_existing);
  const std::string env = "SF_ROOT='" + tree.string() + "' ";
  const auto r = runCommand("cd / && " + env + kProgram + " check 00");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("=> solved"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 of 1 exercise solved"), std::string::npos) << r.output;

  const auto list = runCommand(env + kProgram + " list");
  EXPECT_EQ(list.exitCode, 0) << list.output;
  EXPECT_NE(list.output.find("00.1  solved"), std::string::npos) << list.output;
}

// A learner who starts at chapter 10: its wind (10.1) solved, every earlier exercise still the
// shipped stub. The wind's check runs chapter 03's smoke, whose passes #include the stubs of
// 01.1, 02.1 and 03.1; ./course check judges 10.1 by its own file alone, so it is solved.
TEST(ExercisesCli, AnExerciseIsJudgedByItsOwnFileAlone) {
  const fs::path tree = copyOfTree();
  const std::string wind = "10_scenes/wind_push.glsl";
  fs::copy_file(tree / "shaders" / wind, tree / "exercises" / wind, fs::copy_options::overwrite_existing);
  for (const char* earlier : {"01_advection/advect.glsl", "02_density_pressure/equation_of_state.glsl",
                              "03_one_pass_smoke/one_pass_update.glsl"})
    ASSERT_NE(sf::test::readText(tree / "exercises" / earlier), sf::test::readText(tree / "shaders" / earlier))
        << earlier << " should be the shipped stub in the copy";
  const std::string env = "SF_ROOT='" + tree.string() + "' ";
  const auto r = runCommand(env + kProgram + " check 10");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 1 exercise solved"), std::string::npos) << r.output;

  // Halfway through 03.1, its file does not even compile: chapter 03's one pass, which the wind's
  // check builds the smoke with, includes it. 10.1 is judged with the course's own 03.1 and is
  // still solved; a check run with every learner file would fail to build the smoke.
  sf::test::writeText(tree / "exercises" / "03_one_pass_smoke/one_pass_update.glsl", "this is not GLSL yet\n");
  const auto halfway = runCommand(env + kProgram + " check 10");
  EXPECT_EQ(halfway.exitCode, 0) << halfway.output;
  EXPECT_NE(halfway.output.find("1 of 1 exercise solved"), std::string::npos) << halfway.output;
}

TEST(ExercisesCli, ListShowsAnUnsolvedExercise) {
  const fs::path tree = copyOfTree();
  sf::test::writeText(tree / kStub, "float diffuse(sampler2D field, ivec2 c, float alpha) { return 0.0; }\n");
  const auto r = runCommand("SF_ROOT='" + tree.string() + "' " + kProgram + " list");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("00.1  unsolved"), std::string::npos) << r.output;
}

// The first line of a hint tier: enough to tell which tier was printed.
std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

TEST(ExercisesCli, HintGivesTheNextTierEachTime) {
  const fs::path tree = copyOfTree();
  fs::remove(tree / "exercises/.hints-seen");  // the copy starts with no hint seen
  const auto all = sf::exercises::loadManifest(tree / "exercises/exercises.toml");
  ASSERT_FALSE(all.empty());
  const auto& x = all.front();
  ASSERT_GE(x.hints.size(), 3u);
  const std::string hint = "SF_ROOT='" + tree.string() + "' " + kProgram + " hint ";
  // Tier k is shown on the k-th request, and no later tier with it.
  for (size_t k = 0; k < x.hints.size(); ++k) {
    SCOPED_TRACE("request " + std::to_string(k + 1));
    const auto r = runCommand(hint + x.id);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("hint " + std::to_string(k + 1) + " of "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(firstLine(x.hints[k])), std::string::npos) << r.output;
    if (k + 1 < x.hints.size()) {
      EXPECT_EQ(r.output.find(firstLine(x.hints[k + 1])), std::string::npos) << "gave away the next tier:\n" << r.output;
    }
  }
  // Past the last tier it stays on the last one and says so.
  const auto after = runCommand(hint + x.id);
  EXPECT_NE(after.output.find(firstLine(x.hints.back())), std::string::npos) << after.output;
  EXPECT_NE(after.output.find("that was the last hint"), std::string::npos) << after.output;
  // The other exercises have their own count: another one still starts at its first tier.
  if (all.size() > 1) {
    const auto other = runCommand(hint + all[1].id);
    EXPECT_NE(other.output.find("hint 1 of "), std::string::npos) << other.output;
  }
  // --all prints every tier and does not move the count; --reset starts again.
  const auto every = runCommand(hint + x.id + " --all");
  EXPECT_EQ(every.exitCode, 0) << every.output;
  for (const auto& tier : x.hints) EXPECT_NE(every.output.find(firstLine(tier)), std::string::npos) << every.output;
  const auto reset = runCommand(hint + "--reset " + x.id);
  EXPECT_EQ(reset.exitCode, 0) << reset.output;
  const auto again = runCommand(hint + x.id);
  EXPECT_NE(again.output.find("hint 1 of "), std::string::npos) << again.output;
  EXPECT_NE(again.output.find(firstLine(x.hints[0])), std::string::npos) << again.output;
  EXPECT_EQ(runCommand(hint + x.id + " --all --reset").exitCode, 2);
}

TEST(ExercisesCli, UnknownChapterOrIdIsAUsageError) {
  for (const std::string arg : {"check 99", "check 00.99", "hint 99", "frobnicate", "check"}) {
    const auto r = runCommand(kProgram + " " + arg);
    EXPECT_EQ(r.exitCode, 2) << arg << ":\n" << r.output;
  }
  const auto r = runCommand(kProgram + " check 99");
  EXPECT_NE(r.output.find("no chapter or exercise '99'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("00.1"), std::string::npos) << "lists the valid ones: " << r.output;
}

TEST(ExercisesCli, ACopiedCourseGradesItsOwnFiles) {
  // A course folder copied elsewhere with its build/: the program must find the copy from where
  // it lies (COPY/build/bin/), not from the path compiled in or from SF_ROOT.
  const fs::path copy = copyOfTree();
  fs::copy_file(sf::sourceRoot() / "course", copy / "course");
  fs::create_directories(copy / "build/bin");
  fs::copy_file(kProgram, copy / "build/bin/exercises");
  const std::string run = "cd / && env -u SF_ROOT '" + (copy / "build/bin/exercises").string() + "' check 00";

  // Solved in the copy, and unsolved: whatever the source tree's file holds, the two runs
  // disagree only if the copy's file is the one graded.
  fs::copy_file(copy / "shaders/00_hello_grid/diffusion_stencil.glsl", copy / kStub, fs::copy_options::overwrite_existing);
  const auto solved = runCommand(run);
  EXPECT_EQ(solved.exitCode, 0) << solved.output;
  EXPECT_NE(solved.output.find("1 of 1 exercise solved"), std::string::npos) << solved.output;

  sf::test::writeText(copy / kStub, "float diffuse(sampler2D field, ivec2 c, float alpha) { return 0.0; }\n");
  const auto unsolved = runCommand(run);
  EXPECT_EQ(unsolved.exitCode, 1) << unsolved.output;
  EXPECT_NE(unsolved.output.find("0 of 1 exercise solved"), std::string::npos) << unsolved.output;
}

TEST(ExercisesCli, MissingLearnerFileIsReportedNotSolvedByTheReference) {
  // The learner roots fall back to shaders/, so a deleted stub would pass with the reference.
  const fs::path tree = copyOfTree();
  fs::remove(tree / kStub);
  const std::string env = "SF_ROOT='" + tree.string() + "' ";
  const auto check = runCommand(env + kProgram + " check 00");
  EXPECT_EQ(check.exitCode, 2) << check.output;
  EXPECT_NE(check.output.find("is missing"), std::string::npos) << check.output;
  const auto list = runCommand(env + kProgram + " list");
  EXPECT_NE(list.output.find("00.1  missing"), std::string::npos) << list.output;
}
