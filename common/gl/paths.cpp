#include "gl/paths.h"

#include <cstdlib>

namespace sf {
std::filesystem::path sourceRoot() {
  if (const char* env = std::getenv("SF_ROOT"); env && *env) return env;
  return SF_SOURCE_DIR;
}
}  // namespace sf
