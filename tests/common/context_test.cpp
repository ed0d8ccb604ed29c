// Headless contexts on both EGL platforms, and what the course needs from them.
#include <cstdlib>
#include <gtest/gtest.h>

#include "gl/context.h"
#include "support/gl_environment.h"

using sf::gl::Context;

namespace {
// Makes a context with SF_EGL_PLATFORM forced, then gives the shared one back.
sf::gl::ContextInfo headlessOn(const char* platform) {
  setenv("SF_EGL_PLATFORM", platform, 1);
  sf::gl::ContextInfo info;
  {
    auto c = Context::headless();
    info = c->info();
  }
  unsetenv("SF_EGL_PLATFORM");
  sf::test::context().makeCurrent();
  return info;
}
}  // namespace

TEST(Context, SharedContextIsCoreProfileFourOneOrNewer) {
  const auto& info = sf::test::context().info();
  EXPECT_TRUE(info.atLeast(4, 1)) << info.version;
  EXPECT_EQ(Context::current(), &sf::test::context());
}

TEST(Context, SurfacelessPlatformWorks) {
  const auto info = headlessOn("surfaceless");
  EXPECT_EQ(info.platform, "egl-surfaceless");
  EXPECT_TRUE(info.atLeast(4, 1)) << info.version;
}

TEST(Context, DevicePlatformWorksWhereEglHasDevices) {
  try {
    const auto info = headlessOn("device");
    EXPECT_EQ(info.platform, "egl-device");
  } catch (const std::runtime_error& e) {
    unsetenv("SF_EGL_PLATFORM");
    sf::test::context().makeCurrent();
    GTEST_SKIP() << "no EGL device platform here: " << e.what();
  }
}
