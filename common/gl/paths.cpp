#include "gl/paths.h"

#include <cstdlib>
#include <system_error>

namespace fs = std::filesystem;

namespace sf {

namespace {

bool isCourseRoot(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "course", ec) && fs::is_directory(dir / "shaders" / "lib", ec) &&
         fs::is_regular_file(dir / "exercises" / "exercises.toml", ec);
}

// The nearest folder above the executable that is a course (empty when there is none, or when
// the system cannot say where the executable is: /proc/self/exe is Linux's).
fs::path courseAboveExecutable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (isCourseRoot(dir)) return dir;
    if (dir == dir.root_path()) break;
  }
  return {};
}
}  // namespace

fs::path sourceRoot() {
  if (const char* env = std::getenv("SF_ROOT"); env && *env) return env;
  // A copied or moved course folder grades its own files, not those of the folder it was built in.
  static const fs::path found = courseAboveExecutable();
  return found.empty() ? fs::path(SF_SOURCE_DIR) : found;
}

}  // namespace sf
