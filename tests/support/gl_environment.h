// One headless OpenGL context for a whole test binary: creating one costs ~0.1 s and the first
// use of each shader tens of ms, so the tests share it (a GoogleTest global environment).
#pragma once

#include <gtest/gtest.h>

#include "gl/context.h"

namespace sf::test {

// The shared context (created before the first test, current for all of them).
gl::Context& context();

}  // namespace sf::test
