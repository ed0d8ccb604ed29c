// Where the course's source tree is, whatever the working directory: the path CMake compiled
// in, unless SF_ROOT names another checkout.
#pragma once

#include <filesystem>

namespace sf {
std::filesystem::path sourceRoot();
}  // namespace sf
