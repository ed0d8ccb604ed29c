// Bad input from the user (a flag, a parameter, a scene file): the program prints the message
// and exits with code 2. Messages say what was wrong and what would be right.
#pragma once

#include <stdexcept>

namespace sf::app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr int kExitUsage = 2;

}  // namespace sf::app
