// printf-style formatting into a std::string, for status lines and messages: no fixed buffer to
// overflow or truncate.
#pragma once

#include <string>

namespace sf::app {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace sf::app
