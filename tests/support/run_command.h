// Runs a shell command and captures what it printed (stdout and stderr together) and its exit
// code: for testing programs the way a user runs them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sf::test {

struct CommandResult {
  int exitCode = -1;
  std::string output;
};

CommandResult runCommand(const std::string& command);

// Runs `command` expecting a usage error: exit 2, and every one of `reasons` in what it printed
// (the test fails naming the command and showing the output otherwise).
void expectRefused(const std::string& command, const std::vector<std::string>& reasons);

// A program of the build, e.g. program("ch00_hello_grid").
std::string program(const std::string& name);

// A fresh, empty folder under the system temp dir, named after the running test.
std::string scratchDir();

// The whole text of a file ("" when it cannot be read).
std::string readText(const std::filesystem::path& path);
// Writes `text` to `path`, making the folders on the way.
void writeText(const std::filesystem::path& path, const std::string& text);
// Writes `text` to a file of that name in a fresh scratchDir() and returns its path (a scene,
// say, to run a program on).
std::string scratchFile(const std::string& name, const std::string& text);

}  // namespace sf::test
