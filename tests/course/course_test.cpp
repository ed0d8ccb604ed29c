// ./course build as a learner meets it: a course folder copied or moved with its build/ builds
// itself, not the folder it came from; a configure or compile that fails exits non-zero; the
// compile shows its progress. Each test runs the real script in a scratch course folder whose
// CMakeLists.txt builds one small C program, so that it takes seconds.
#include <gtest/gtest.h>

#include <filesystem>

#include "gl/paths.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;
using sf::test::writeText;

namespace {

const std::string kProject = "cmake_minimum_required(VERSION 3.16)\nproject(scratch C)\nadd_executable(hello hello.c)\n";
// hello.c includes a header of the folder, so that the build folder records a dependency on
// a file of the old folder, which a move takes away.
const std::string kHello = "#include \"hello.h\"\nint main(void) { return 0; }\n";

// A course folder in `dir`: the real ./course, a setup step that installs nothing, and a project.
void makeCourse(const fs::path& dir, const std::string& cmakeLists, const std::string& source) {
  fs::create_directories(dir);
  fs::copy_file(sf::sourceRoot() / "course", dir / "course");
  writeText(dir / "tools/setup-debian.sh", "#!/bin/sh\n# stands in for the package check\nexit 0\n");
  fs::permissions(dir / "tools/setup-debian.sh", fs::perms::owner_exec, fs::perm_options::add);
  writeText(dir / "CMakeLists.txt", cmakeLists);
  writeText(dir / "hello.c", source);
  writeText(dir / "hello.h", "/* a header of the project */\n");
}

sf::test::CommandResult build(const fs::path& dir, const std::string& env = "") {
  return runCommand("cd / && env -u SF_BUILD " + env + " bash '" + (dir / "course").string() + "' build");
}

std::string configuredFor(const fs::path& buildDir) {
  const std::string cache = sf::test::readText(buildDir / "CMakeCache.txt");
  const std::string key = "CMAKE_HOME_DIRECTORY:INTERNAL=";
  const size_t at = cache.find(key);
  if (at == std::string::npos) return "";
  return cache.substr(at + key.size(), cache.find('\n', at) - at - key.size());
}

}  // namespace

TEST(Course, FirstBuildShowsProgressAndAMovedFolderBuildsItself) {
  const fs::path scratch = sf::test::scratchDir(), before = scratch / "before", after = scratch / "after";
  makeCourse(before, kProject, kHello);
  const auto first = build(before);
  ASSERT_EQ(first.exitCode, 0) << first.output;
  EXPECT_NE(first.output.find("course: configuring"), std::string::npos) << first.output;
  EXPECT_NE(first.output.find("%] Building C object"), std::string::npos) << "a line per file compiled:\n" << first.output;
  const auto second = build(before);
  EXPECT_EQ(second.exitCode, 0) << second.output;
  EXPECT_EQ(second.output, "") << "nothing to do, nothing to say";

  fs::rename(before, after);  // the old folder is gone, as after `mv`
  writeText(after / "hello.c", "#include <stdio.h>\n#include \"hello.h\"\nint main(void) { puts(\"moved\"); return 0; }\n");
  const auto moved = build(after);
  ASSERT_EQ(moved.exitCode, 0) << moved.output;
  EXPECT_NE(moved.output.find("was configured for " + before.string() + ", not " + after.string() + ": configuring it again"),
            std::string::npos)
      << moved.output;
  EXPECT_EQ(configuredFor(after / "build"), after.string());
  EXPECT_EQ(runCommand("'" + (after / "build/hello").string() + "'").output, "moved\n") << "built from the moved folder's source";
}

TEST(Course, SfBuildChoosesTheBuildFolderAndAStaleOneIsNoticedThere) {
  const fs::path scratch = sf::test::scratchDir(), dir = scratch / "course", elsewhere = scratch / "elsewhere";
  makeCourse(dir, kProject, kHello);
  // A build folder that another course folder configured: only its cache, which is all it takes.
  writeText(elsewhere / "CMakeCache.txt", "CMAKE_HOME_DIRECTORY:INTERNAL=/another/course\n");
  const auto r = build(dir, "SF_BUILD='" + elsewhere.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("was configured for /another/course, not " + dir.string()), std::string::npos) << r.output;
  EXPECT_EQ(configuredFor(elsewhere), dir.string());
  EXPECT_TRUE(fs::exists(elsewhere / "hello"));
  EXPECT_FALSE(fs::exists(dir / "build")) << "SF_BUILD replaces build/";
}

TEST(Course, AFailingConfigureExitsNonZero) {
  const fs::path dir = sf::test::scratchDir();
  makeCourse(dir, "cmake_minimum_required(VERSION 3.16)\nproject(scratch NONE)\nmessage(FATAL_ERROR \"broken on purpose\")\n", kHello);
  const auto r = build(dir);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("broken on purpose"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("course: configuring failed"), std::string::npos) << r.output;
}

TEST(Course, AFailingCompileExitsNonZero) {
  const fs::path dir = sf::test::scratchDir();
  makeCourse(dir, kProject, "int main(void) { return 0 }\n");  // no ';'

  const auto r = build(dir);
  EXPECT_NE(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("hello.c:1:"), std::string::npos) << "the compiler's message: " << r.output;
  EXPECT_NE(r.output.find("course: the build failed"), std::string::npos) << r.output;
}

// ./course test as CI and a learner read it: ctest names a skipped test and no more, so the script
// prints why each one skipped (the reason GoogleTest wrote after "Skipped"), and keeps ctest's
// exit code. The scratch project's one test prints what a GTEST_SKIP prints.
TEST(Course, TestSaysWhyATestSkipped) {
  const fs::path dir = fs::path(sf::test::scratchDir()) / "course";
  const std::string skipping = kProject +
      "enable_testing()\n"
      "add_test(NAME Gpu.NeedsADevice COMMAND sh -c \"echo 'gpu_test.cpp:12: Skipped'; echo 'no EGL device platform on this machine'; "
      "echo '[  SKIPPED ] Gpu.NeedsADevice (0 ms)'\")\n"
      "set_tests_properties(Gpu.NeedsADevice PROPERTIES SKIP_REGULAR_EXPRESSION \"\\\\[  SKIPPED \\\\]\")\n";
  makeCourse(dir, skipping, kHello);
  const auto r = runCommand("cd / && env -u SF_BUILD bash '" + (dir / "course").string() + "' test");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("Gpu.NeedsADevice (Skipped)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  Gpu.NeedsADevice: no EGL device platform on this machine"), std::string::npos)
      << "the reason of the skip:\n" << r.output;
}
