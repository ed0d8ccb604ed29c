// The manifest: every exercise names files that exist, a check that is registered and a hint;
// the learner's file mirrors the reference path so that the --learner roots find it.
#include <gtest/gtest.h>

#include "app/errors.h"
#include "check.h"
#include "support.h"

namespace fs = std::filesystem;
using sf::exercises::loadManifest;
using sf::exercises::manifestPath;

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
    EXPECT_GT(x.hint.size(), 20u) << "a hint that helps";
    EXPECT_FALSE(x.title.empty());
    // exercises/P stands in for shaders/P: ShaderLibrary::learner() puts exercises/ first.
    ASSERT_EQ(x.file.rfind("exercises/", 0), 0u) << x.file;
    ASSERT_EQ(x.reference.rfind("shaders/", 0), 0u) << x.reference;
    EXPECT_EQ(x.file.substr(std::string("exercises/").size()), x.reference.substr(std::string("shaders/").size()));
    EXPECT_EQ(x.file.substr(10, 2), x.chapter) << "the file lies in its chapter's folder";
  }
}

TEST(Manifest, MissingKeyIsReportedAtItsEntry) {
  const fs::path file = fs::path(sf::test::scratchDir()) / "exercises.toml";
  sf::test::writeText(file,
                      "[[exercise]]\nid = \"00.1\"\nchapter = \"00\"\ntitle = \"t\"\nfile = \"f\"\nreference = \"r\"\n"
                      "check = \"c\"\nhint = \"h\"\nexpected = \"e\"\n\n"
                      "[[exercise]]\nid = \"00.2\"\nchapter = \"00\"\n");
  try {
    loadManifest(file);
    FAIL() << "a manifest entry without its keys was accepted";
  } catch (const sf::app::UsageError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exercises.toml:11:"), std::string::npos) << what;  // the second [[exercise]]
    EXPECT_NE(what.find("'file'"), std::string::npos) << what;  // the first key it lacks that --learner needs
  }
}

TEST(Manifest, IdMustStartWithItsChapter) {
  const fs::path file = fs::path(sf::test::scratchDir()) / "exercises.toml";
  sf::test::writeText(file,
                      "[[exercise]]\nid = \"01.1\"\nchapter = \"00\"\ntitle = \"t\"\nfile = \"f\"\nreference = \"r\"\n"
                      "check = \"c\"\nhint = \"h\"\nexpected = \"e\"\n");
  EXPECT_THROW(loadManifest(file), sf::app::UsageError);
}
