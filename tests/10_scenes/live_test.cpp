// Live changes to a running scene, at the Session the window drives: unticking an effect (its
// Bool parameter rebuilds the solver) frees its fields, which the panel's memory line counts;
// the scene file's hot reload rebuilds from the file when it changes, and a file that does not
// read, or a scene its solver refuses, leaves the last good scene running with the error kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/session.h"
#include "scenes.h"
#include "support/gl_environment.h"
#include "support/live_scene.h"
#include "support/run_command.h"

namespace fs = std::filesystem;

namespace {

size_t totalBytes(const sf::app::Session& s) {
  size_t total = 0;
  for (const auto& f : s.solverFields()) total += f.bytes;
  return total;
}

bool hasField(const sf::app::Session& s, const std::string& name) {
  const auto fields = s.solverFields();
  return std::any_of(fields.begin(), fields.end(), [&](const sf::gl::LiveField& f) { return f.name == name; });
}



}  // namespace

TEST(Live, UntickingAnEffectFreesItsFields) {
  scenes::Configured c = scenes::configure(scenes::galleryScene("smoke_dye", true));
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  const size_t with = totalBytes(session);
  ASSERT_TRUE(hasField(session, "curl"));
  c.params.set("vorticity", "false");  // the panel's checkbox: a parameter that rebuilds
  session.rebuild();
  EXPECT_FALSE(hasField(session, "curl"));
  EXPECT_EQ(with - totalBytes(session), size_t(64 * 64 * 4)) << "the curl, 64^2 R32F, and nothing else";
}

TEST(Live, AChangedSceneFileRebuildsTheSolverFromIt) {
  const fs::path file = sf::test::scratchFile("live.toml", sf::test::kLiveSmokeScene);
  scenes::Configured c = scenes::configure(file);
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  session.step();
  EXPECT_FALSE(session.sceneFileChanged());
  std::string text = sf::test::kLiveSmokeScene;
  text.replace(text.find(", \"vorticity\""), 13, "");
  sf::test::saveAsAnEditorDoes(file, text);
  ASSERT_TRUE(session.sceneFileChanged());
  EXPECT_EQ(session.reloadScene(), "");
  EXPECT_FALSE(session.sceneFileChanged()) << "read once per change";
  EXPECT_EQ(session.steps(), 0) << "a new solver";
  EXPECT_FALSE(hasField(session, "curl")) << "the scene without vorticity";
  EXPECT_FALSE(session.params().b("vorticity"));
  EXPECT_EQ(session.sceneError(), "");
}

TEST(Live, ASceneFileThatDoesNotReadLeavesTheLastGoodSceneRunning) {
  const fs::path file = sf::test::scratchFile("live.toml", sf::test::kLiveSmokeScene);
  scenes::Configured c = scenes::configure(file);
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  session.step();
  session.step();
  sf::test::saveAsAnEditorDoes(file, "solver = \"smoke\"\neffects = [\"smoke\", \"vortex\"]\n");
  const std::string why = session.reloadScene();
  EXPECT_NE(why.find("live.toml:2:21"), std::string::npos) << why;
  EXPECT_NE(why.find("unknown effect 'vortex'"), std::string::npos) << why;
  EXPECT_EQ(session.sceneError(), why) << "kept for the panel";
  EXPECT_EQ(session.steps(), 2) << "the running solver goes on untouched";
  EXPECT_TRUE(hasField(session, "curl"));
  EXPECT_TRUE(session.params().b("vorticity"));
  session.step();
  EXPECT_EQ(session.steps(), 3);

  sf::test::saveAsAnEditorDoes(file, sf::test::kLiveSmokeScene);  // mended
  EXPECT_EQ(session.reloadScene(), "");
  EXPECT_EQ(session.sceneError(), "");
}

TEST(Live, ASceneItsSolverRefusesBuildsTheLastGoodOneAgain) {
  const fs::path file = sf::test::scratchFile("live.toml", sf::test::kLiveSmokeScene);
  scenes::Configured c = scenes::configure(file);
  sf::app::Session session(c.chapter, c.params, c.scene, sf::gl::ShaderLibrary::reference(), 1, sf::test::context());
  std::string text = sf::test::kLiveSmokeScene;
  text.replace(text.find("smoke_resolution = 64"), 21, "smoke_resolution = 16");  // below resolution: refused at build
  sf::test::saveAsAnEditorDoes(file, text);
  const std::string why = session.reloadScene();
  EXPECT_NE(why.find("below resolution"), std::string::npos) << why;
  EXPECT_EQ(session.params().i("smoke_resolution"), 64) << "the last good parameters";
  EXPECT_TRUE(hasField(session, "curl"));
  session.step();
  EXPECT_EQ(session.steps(), 1) << "a solver runs";
}
