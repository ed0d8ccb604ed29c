// Helpers shared by the exercise tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "gl/paths.h"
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

}  // namespace sf::test
