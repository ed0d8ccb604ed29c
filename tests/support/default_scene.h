// The run without --scene as a learner meets it, for the chapters that have a small variant of
// their default scene (app::Chapter::smallScene): run from a scratch folder, so that the scene is
// found through the course folder and not the current one.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "support/gl_environment.h"
#include "support/run_command.h"

namespace sf::test {

// `program` run for one step without --scene: where the context is a software renderer, it says
// "<chapter>: no GPU (" and `smallLine` (the small scene, and the way back to the full one) and
// its output holds `smallSays`; on a GPU, or with --full anywhere, it says no such thing and holds
// `fullSays`.
inline void expectTheDefaultSceneFitsTheRenderer(const std::string& program, const std::string& chapter, const std::string& smallLine,
                                                 const std::string& smallSays, const std::string& fullSays) {
  const bool software = context().info().softwareRenderer();
  const auto r = runCommand("cd '" + scratchDir() + "' && " + program + " --headless --steps 1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  if (software) {
    EXPECT_NE(r.output.find(chapter + ": no GPU ("), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(smallLine), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(smallSays), std::string::npos) << r.output;
  } else {
    EXPECT_EQ(r.output.find("no GPU"), std::string::npos) << "a GPU runs the default: " << r.output;
    EXPECT_NE(r.output.find(fullSays), std::string::npos) << r.output;
  }
  const auto full = runCommand("cd '" + scratchDir() + "' && " + program + " --headless --steps 1 --full");
  ASSERT_EQ(full.exitCode, 0) << full.output;
  EXPECT_NE(full.output.find(fullSays), std::string::npos) << full.output;
  EXPECT_EQ(full.output.find("no GPU"), std::string::npos) << full.output;
}

}  // namespace sf::test
