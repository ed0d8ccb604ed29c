// Where the course's source tree is, whatever the working directory and wherever the course
// folder was copied or moved: SF_ROOT when it is set (another checkout, a scratch copy in the
// tests), else the nearest course folder above the running program's executable (build/bin/ of
// a course folder: one with the `course` script, shaders/lib and exercises/exercises.toml), else
// the path CMake compiled in.
#pragma once

#include <filesystem>

namespace sf {
std::filesystem::path sourceRoot();
}  // namespace sf
