// The main of a test binary that drives the program's real window (tests/window/*_test.cpp): the
// tests run in one GLFW window of 1280 x 800, made once for the whole binary (a window and its GL
// context take a second or more on llvmpipe) and held in `window` while they run. Without an X
// display it says how to run the binary (under xvfb-run, as `ctest -L window` does) and fails;
// `--gtest_list_tests` needs no display, so that CMake and ctest can list the cases anywhere.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

#include "gl/context.h"

namespace sf::test {

inline int runInWindow(int argc, char** argv, const char* binary, std::unique_ptr<gl::Context>& window) {
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    std::fprintf(stderr, "%s needs an X display: run it as `xvfb-run -a %s` (ctest -L window does)\n", binary, argv[0]);
    return 1;
  }
  try {
    window = gl::Context::window(1280, 800, binary);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", binary, e.what());
    return 1;
  }
  const int result = RUN_ALL_TESTS();
  window.reset();
  return result;
}

}  // namespace sf::test
