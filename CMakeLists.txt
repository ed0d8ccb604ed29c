cmake_minimum_required(VERSION 3.16)
project(SimpleFluids LANGUAGES C CXX)

# Release by default: the chapters are real-time programs and the tests run many steps.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# ccache, where installed (tools/setup-debian.sh installs it), keeps every object it compiled:
# another folder built from the same sources (a fresh clone, a worktree) compiles only what
# differs. Paths are hashed relative to this folder. -DSF_CCACHE=OFF compiles without it.
option(SF_CCACHE "compile through ccache when it is installed" ON)
find_program(SF_CCACHE_PROGRAM ccache)
if(SF_CCACHE AND SF_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  foreach(lang C CXX)
    set(CMAKE_${lang}_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=true ${SF_CCACHE_PROGRAM})
  endforeach()
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# AddressSanitizer and UndefinedBehaviorSanitizer over everything built here (./course test
# --sanitize builds into build-sanitize/ with it). Kept to its own build folder: its objects are
# slower and larger, and mixing them with plain ones would not link. The run-time options and
# the suppressions of the GL driver's own leaks are in tools/sanitizers/.
option(SF_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(SF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The run-time options and the suppression file, built into every program and test binary.
  add_library(sf_sanitizer_defaults OBJECT tools/sanitizers/defaults.cpp)
  target_compile_definitions(sf_sanitizer_defaults PRIVATE SF_LSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tools/sanitizers/lsan.supp")
  link_libraries(sf_sanitizer_defaults)
endif()

# Every dependency comes from Debian's packages (tools/setup-debian.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(glfw3 3.3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)   # 1.86, GLFW + OpenGL3 backends inside
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

enable_testing()

add_subdirectory(common)
add_subdirectory(chapters)
add_subdirectory(exercises)
add_subdirectory(tests)
add_subdirectory(book)
