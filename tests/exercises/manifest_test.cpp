// The manifest: every exercise names files that exist, a check that is registered and a hint;
// the learner's file mirrors the reference path so that the --learner roots find it.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "app/errors.h"
#include "check.h"
#include "support.h"
#include "support/error_message.h"

namespace fs = std::filesystem;
using sf::exercises::loadManifest;
using sf::exercises::manifestPath;

namespace {

// Why loading the manifest `file` was refused; `ifAccepted` when it was not.
std::string refusal(const fs::path& file, const std::string& ifAccepted) {
  return sf::test::messageOf<sf::app::UsageError>([&] { loadManifest(file); }, ifAccepted);
}

}  // namespace

TEST(Manifest, EveryExerciseIsComplete) {
  const auto all = loadManifest(manifestPath());
  ASSERT_FALSE(all.empty());
  const fs::path root = sf::sourceRoot();
  for (const auto& x : all) {
    SCOPED_TRACE("exercise " + x.id);
    EXPECT_TRUE(fs::is_regular_file(root / x.file)) << x.file;
    EXPECT_TRUE(fs::is_regular_file(root / x.reference)) << x.reference;
    EXPECT_TRUE(fs::is_regular_file((root / x.file).parent_path() / "README.md")) << "a README next to " << x.file;
    EXPECT_TRUE(sf::exercises::isRegistered(x.check)) << "check '" << x.check << "'";
    // Tiers that give away more and more: the idea, the formula, the code (./course hint).
    EXPECT_GE(x.hints.size(), 3u) << "hints in at least three tiers";
    for (const auto& tier : x.hints) EXPECT_GT(tier.size(), 20u) << "a hint that helps: " << tier;
    EXPECT_FALSE(x.title.empty());
    // exercises/P stands in for shaders/P: ShaderLibrary::learner() puts exercises/ first.
    ASSERT_EQ(x.file.rfind("exercises/", 0), 0u) << x.file;
    ASSERT_EQ(x.reference.rfind("shaders/", 0), 0u) << x.reference;
    EXPECT_EQ(x.file.substr(std::string("exercises/").size()), x.reference.substr(std::string("shaders/").size()));
    EXPECT_EQ(x.file.substr(10, 2), x.chapter) << "the file lies in its chapter's folder";
  }
}

namespace {
// The names of the `// [listing NAME]` regions of a file (book/filters/book.lua reads them).
std::vector<std::string> listingRegions(const fs::path& file) {
  std::vector<std::string> names;
  std::istringstream text(sf::test::readText(file));
  const std::string start = "[listing ";
  for (std::string line; std::getline(text, line);) {
    const auto at = line.find(start);
    if (at == std::string::npos) continue;
    const auto end = line.find(']', at);
    names.push_back(line.substr(at + start.size(), end - at - start.size()));
  }
  return names;
}
}  // namespace

TEST(Manifest, StubsMarkTheReferencesListingRegions) {
  // The book shows the stub's region in place of the reference's: each must be there.
  const fs::path root = sf::sourceRoot();
  for (const auto& x : loadManifest(manifestPath())) {
    SCOPED_TRACE("exercise " + x.id);
    const auto reference = listingRegions(root / x.reference);
    EXPECT_FALSE(reference.empty()) << x.reference << " has no listing region for the book";
    EXPECT_EQ(listingRegions(root / x.file), reference) << x.file << " must mark the same regions as " << x.reference;
    for (const auto& covered : x.covers) {
      const auto hash = covered.find('#');
      const fs::path file = root / covered.substr(0, hash);
      ASSERT_TRUE(fs::is_regular_file(file)) << covered;
      const auto regions = listingRegions(file);
      EXPECT_NE(std::find(regions.begin(), regions.end(), covered.substr(hash + 1)), regions.end()) << covered;
    }
  }
}

TEST(Manifest, MissingKeyIsReportedAtItsEntry) {
  const fs::path file = fs::path(sf::test::scratchDir()) / "exercises.toml";
  sf::test::writeText(file,
                      "[[exercise]]\nid = \"00.1\"\nchapter = \"00\"\ntitle = \"t\"\nfile = \"f\"\nreference = \"r\"\n"
                      "check = \"c\"\nhints = [\"h\"]\nexpected = \"e\"\n\n"
                      "[[exercise]]\nid = \"00.2\"\nchapter = \"00\"\n");
  const std::string what = refusal(file, "a manifest entry without its keys was accepted");
  EXPECT_NE(what.find("exercises.toml:11:"), std::string::npos) << what;  // the second [[exercise]]
  EXPECT_NE(what.find("'file'"), std::string::npos) << what;  // the first key it lacks that --learner needs
}

TEST(Manifest, IdMustStartWithItsChapter) {
  const fs::path file = fs::path(sf::test::scratchDir()) / "exercises.toml";
  sf::test::writeText(file,
                      "[[exercise]]\nid = \"01.1\"\nchapter = \"00\"\ntitle = \"t\"\nfile = \"f\"\nreference = \"r\"\n"
                      "check = \"c\"\nhints = [\"h\"]\nexpected = \"e\"\n");
  EXPECT_THROW(loadManifest(file), sf::app::UsageError);
}

TEST(Manifest, HintsMustBeAListOfStrings) {
  const fs::path file = fs::path(sf::test::scratchDir()) / "exercises.toml";
  sf::test::writeText(file,
                      "[[exercise]]\nid = \"00.1\"\nchapter = \"00\"\ntitle = \"t\"\nfile = \"f\"\nreference = \"r\"\n"
                      "check = \"c\"\nhints = \"one string\"\nexpected = \"e\"\n");
  const std::string what = refusal(file, "hints given as one string were accepted");
  EXPECT_NE(what.find("exercises.toml:8:"), std::string::npos) << what;  // the hints line
  EXPECT_NE(what.find("'hints', a list of strings"), std::string::npos) << what;
}
