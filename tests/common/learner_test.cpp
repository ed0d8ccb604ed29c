// --learner resolved per exercise (app/manifest.h): the running chapter's exercise files are the
// learner's, another chapter's only where the learner changed the shipped stub, --learner=all
// takes every stub; the line that names them; exercises/stubs.sha256 against the committed
// stubs; and chapter 06 run end to end on a course copy where 06.1 is solved and 04.2 is not.
//
// The tests build a scratch copy of exercises/ and shaders/ and write its stubs.sha256 from the
// copy itself, so that they hold whatever the learner has done to the real stubs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/errors.h"
#include "app/manifest.h"
#include "gl/paths.h"
#include "gl/shader.h"
#include "support/error_message.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using namespace sf::app;  // describeLearnerFiles, LearnerScope, learnerShaders
using namespace sf::test;  // readText, runCommand, writeText
using sf::gl::ShaderLibrary;

namespace {

const std::string kNormalise = "04_splatting/normalise.glsl";    // exercise 04.2, included by chapter 06
const std::string kHeightForce = "06_shallow_water/height_force.glsl";  // exercise 06.1

// Writes the stubs.sha256 of a course folder that lists its exercise files as they are now as
// the shipped stubs.
void shipTheStubsAsTheyAre(const fs::path& tree) {
  std::string list;
  const auto manifest = sf::app::Manifest::load(tree / "exercises/exercises.toml");
  for (const auto& x : manifest.entries())
    list += sf::app::sha256Hex(readText(tree / x.file)) + "  " + x.file + "\n";
  writeText(tree / "exercises/stubs.sha256", list);
}

// A course folder with exercises/ and shaders/ copied from the source tree, its copied
// exercise files the shipped stubs.
fs::path courseCopy() {
  const fs::path tree = sf::test::scratchDir();
  fs::copy(sf::sourceRoot() / "shaders", tree / "shaders", fs::copy_options::recursive);
  fs::copy(sf::sourceRoot() / "exercises", tree / "exercises", fs::copy_options::recursive);
  shipTheStubsAsTheyAre(tree);
  return tree;
}

// The library's file for `name` and the line naming the files found so far.
struct Resolved {
  fs::path file;
  std::string line;
};
Resolved resolve(const ShaderLibrary& shaders, const std::string& name) {
  Resolved r;
  r.file = shaders.find(name);
  r.line = describeLearnerFiles(shaders);
  return r;
}

}  // namespace

TEST(Sha256, KnownAnswers) {
  // FIPS 180-4's examples, and lengths on both sides of the 56-byte padding boundary.
  EXPECT_EQ(sf::app::sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sf::app::sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sf::app::sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sf::app::sha256Hex(std::string(55, 'a')), "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
  EXPECT_EQ(sf::app::sha256Hex(std::string(64, 'a')), "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

// The test the lead re-runs after merging new stubs: exercises/stubs.sha256 lists every
// exercise's stub as committed (git show HEAD:path), so that a learner's edits do not break it.
TEST(ExerciseStubs, HashesAreThoseOfTheCommittedStubs) {
  const fs::path root = sf::sourceRoot();
  const std::string git = "git -C '" + root.string() + "' ";
  if (runCommand(git + "rev-parse --is-inside-work-tree").exitCode != 0)
    GTEST_SKIP() << root << " is not a git checkout: the committed stubs cannot be read";
  const auto hashes = sf::app::loadStubHashes(root / "exercises/stubs.sha256");
  const auto manifest = sf::app::Manifest::load(root / "exercises/exercises.toml");
  const auto& entries = manifest.entries();
  EXPECT_EQ(hashes.size(), entries.size()) << "one line per exercise; tools/stub-hashes --write rewrites the list";
  for (const auto& x : entries) {
    SCOPED_TRACE("exercise " + x.id);
    const fs::path committed = fs::path(sf::test::scratchDir()) / "committed";
    ASSERT_EQ(runCommand(git + "show 'HEAD:" + x.file + "' > '" + committed.string() + "'").exitCode, 0) << x.file << " is not committed";
    const auto listed = hashes.find(x.file);
    ASSERT_NE(listed, hashes.end()) << x.file << " has no line in exercises/stubs.sha256: run tools/stub-hashes --write";
    EXPECT_EQ(listed->second, sf::app::sha256Hex(readText(committed)))
        << x.file << " changed since exercises/stubs.sha256 was written: run tools/stub-hashes --write and commit it";
  }
}

TEST(ExerciseStubs, AMalformedLineIsReportedAtItsLine) {
  const fs::path file = sf::test::scratchFile("stubs.sha256", std::string(64, 'a') + "  exercises/a.glsl\nnot a hash\n");
  const std::string msg = messageOf<UsageError>([&] { loadStubHashes(file); }, "a malformed line was accepted");
  EXPECT_NE(msg.find("stubs.sha256:2:"), std::string::npos) << msg;
}

// The case: chapter 06 includes chapter 04's normalise.glsl, which the learner of 06
// never opened: its stub gives way to the reference, and the line says so.
TEST(Learner, AnUntouchedEarlierStubGivesWayToTheReference) {
  const fs::path tree = courseCopy();
  const auto shaders = learnerShaders("06_shallow_water", LearnerScope::Chapter, tree);
  const Resolved r = resolve(shaders, kNormalise);
  EXPECT_EQ(r.file, tree / "shaders" / kNormalise);
  EXPECT_EQ(r.line, "yours: none; reference: 04.2 normalise.glsl (unchanged stub)");
}

TEST(Learner, AChangedEarlierStubIsTheLearnersAndNamed) {
  const fs::path tree = courseCopy();
  std::ofstream(tree / "exercises" / kNormalise, std::ios::app) << "// my answer is coming\n";
  const auto shaders = learnerShaders("06_shallow_water", LearnerScope::Chapter, tree);
  const Resolved r = resolve(shaders, kNormalise);
  EXPECT_EQ(r.file, tree / "exercises" / kNormalise);
  EXPECT_EQ(r.line, "yours: exercises/04_splatting/normalise.glsl (04.2)");
}

namespace {

// Chapter 06 run with `scope` on a fresh course copy, its stubs as shipped: the folder of the copy
// (exercises or shaders) each of 06.1's and 04.2's files comes from, and the line naming them.
void expectStubsTakenFrom(LearnerScope scope, const char* heightForceFrom, const char* normaliseFrom, const std::string& line) {
  const fs::path tree = courseCopy();
  const auto shaders = learnerShaders("06_shallow_water", scope, tree);
  EXPECT_EQ(shaders.find(kHeightForce), tree / heightForceFrom / kHeightForce);
  EXPECT_EQ(shaders.find(kNormalise), tree / normaliseFrom / kNormalise);
  EXPECT_EQ(describeLearnerFiles(shaders), line);
}

}  // namespace

// What --learner is for: the chapter's own exercises are the learner's, stub or not.
TEST(Learner, TheRunningChaptersOwnStubIsTheLearners) {
  expectStubsTakenFrom(LearnerScope::Chapter, "exercises", "shaders",
                       "yours: exercises/06_shallow_water/height_force.glsl (06.1); reference: 04.2 normalise.glsl (unchanged stub)");
}

TEST(Learner, AllTakesEveryStub) {
  expectStubsTakenFrom(LearnerScope::All, "exercises", "exercises",
                       "yours: exercises/06_shallow_water/height_force.glsl (06.1), exercises/04_splatting/normalise.glsl (04.2)");
}

// Gone from exercises/: another chapter's file falls back to the reference, said so; the running
// chapter's (or any, with --learner=all) is an error naming it, not the reference answer.
TEST(Learner, AMissingFileFallsBackOnlyForAnotherChapter) {
  const fs::path tree = courseCopy();
  fs::remove(tree / "exercises" / kNormalise);
  fs::remove(tree / "exercises" / kHeightForce);
  const auto chapter = learnerShaders("06_shallow_water", LearnerScope::Chapter, tree);
  EXPECT_EQ(resolve(chapter, kNormalise).line, "yours: none; reference: 04.2 normalise.glsl (no file)");
  const std::string msg = messageOf<sf::gl::ShaderError>([&] { chapter.find(kHeightForce); },
                                                         "the running chapter's missing file was replaced by the reference");
  EXPECT_NE(msg.find((tree / "exercises" / kHeightForce).string() + " is missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("exercise 06.1"), std::string::npos) << msg;
  EXPECT_THROW(learnerShaders("06_shallow_water", LearnerScope::All, tree).find(kNormalise), sf::gl::ShaderError);
}

// A stub the list does not know (a new exercise whose hash was not written) counts as changed:
// the learner's file, never silently the reference.
TEST(Learner, AStubWithoutAShippedHashCountsAsChanged) {
  const fs::path tree = courseCopy();
  writeText(tree / "exercises/stubs.sha256", "");
  const auto shaders = learnerShaders("06_shallow_water", LearnerScope::Chapter, tree);
  EXPECT_EQ(shaders.find(kNormalise), tree / "exercises" / kNormalise);
}

// End to end through chapter 06's program, in the state of the issue: every exercise solved (the
// reference written into the learner's file) but 04.2, whose stub (here the momentum sums left
// undivided, as the shipped stub does) chapter 06 includes through the splat. --learner runs on
// the reference normalise.glsl and stays finite; --learner=all takes the stub and the dry dam
// break goes non-finite (exit 3), as it did for the learner of the issue.
TEST(Learner, Chapter06WithAnUntouchedChapter04StubRunsFinite) {
  const fs::path tree = courseCopy();
  writeText(tree / "exercises" / kNormalise,
            "// 04.2 unsolved: the momentum sums come out as the velocity.\n"
            "vec2 normalisedVelocity(vec4 sums) { return sums.yz; }\n");
  shipTheStubsAsTheyAre(tree);
  const auto manifest = sf::app::Manifest::load(tree / "exercises/exercises.toml");
  for (const auto& x : manifest.entries())
    if (x.id != "04.2") fs::copy_file(tree / x.reference, tree / x.file, fs::copy_options::overwrite_existing);
  const std::string scene = (sf::sourceRoot() / "chapters/06_shallow_water/scenes/dam_break_dry_small.toml").string();
  const std::string run = "SF_ROOT='" + tree.string() + "' " + sf::test::program("ch06_shallow_water") +
                          " --headless --steps 150 --scene '" + scene + "'";

  const auto chapter = runCommand(run + " --learner");
  EXPECT_EQ(chapter.exitCode, 0) << chapter.output;
  EXPECT_NE(chapter.output.find("06_shallow_water: --learner: yours: "), std::string::npos) << chapter.output;
  EXPECT_NE(chapter.output.find("exercises/06_shallow_water/height_force.glsl (06.1)"), std::string::npos) << chapter.output;
  EXPECT_NE(chapter.output.find("exercises/05_pic_flip_liquid/move_particle.glsl (05.2)"), std::string::npos)
      << "another chapter's file the learner changed is theirs: " << chapter.output;
  EXPECT_NE(chapter.output.find("; reference: 04.2 normalise.glsl (unchanged stub)\n"), std::string::npos) << chapter.output;
  EXPECT_EQ(chapter.output.find("non-finite"), std::string::npos) << chapter.output;

  const auto all = runCommand(run + " --learner=all");
  EXPECT_EQ(all.exitCode, 3) << all.output;
  EXPECT_NE(all.output.find("exercises/04_splatting/normalise.glsl (04.2)"), std::string::npos) << all.output;
  EXPECT_EQ(all.output.find("reference:"), std::string::npos) << all.output;
  EXPECT_NE(all.output.find("non-finite"), std::string::npos) << all.output;
}

TEST(Learner, AnUnknownScopeIsABadInput) {
  const auto r = runCommand(sf::test::program("ch06_shallow_water") + " --headless --steps 1 --learner=some");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("all"), std::string::npos) << "names the choices: " << r.output;
}
