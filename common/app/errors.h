// Bad input from the user (a flag, a parameter, a scene file): the program prints the message
// and exits with code 2. Messages say what was wrong and what would be right.
#pragma once

#include <functional>
#include <stdexcept>

namespace CLI {
class App;
}

namespace sf::app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kExitUsage = 2;
// A headless run whose state went non-finite (a blow-up), after writing what was asked
// (--allow-nonfinite runs on and exits 0).
constexpr int kExitNonFinite = 3;

// Runs a program's body and turns what it throws into "error: ..." on stderr and an exit code:
// 2 for bad input (UsageError; a shader that is missing or does not compile, which in this
// course is the learner's input too), 1 for anything else.
int exitCodeOf(const std::function<int()>& body);

// Parses the command line: -1 when the program should go on, otherwise the code to exit with
// (0 after --help; 2 for a flag it does not know or a bad value, with the message printed).
int parseCommandLine(CLI::App& cli, int argc, char** argv);

}  // namespace sf::app
