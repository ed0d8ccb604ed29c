// Helpers shared by the exercise tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "gl/paths.h"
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

}  // namespace sf::test
