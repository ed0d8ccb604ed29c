// Headless contexts on both EGL platforms, and what the course needs from them.
#include <cstdlib>
#include <gtest/gtest.h>

#include "gl/context.h"
#include "gl/gl.h"
#include "support/gl_environment.h"

using sf::gl::Context;

namespace {
// Makes a context with SF_EGL_PLATFORM forced, then gives the shared one back (also when making
// it throws, so that a failure here does not leave the later tests without their context).
sf::gl::ContextInfo headlessOn(const char* platform) {
  struct Restore {
    ~Restore() {
      unsetenv("SF_EGL_PLATFORM");
      sf::test::context().makeCurrent();
    }
  } restore;
  setenv("SF_EGL_PLATFORM", platform, 1);
  return Context::headless()->info();
}

// Why this EGL has no device platform, or "" when it has one: the client extensions that
// enumerate devices and make displays on them, and at least one device.
std::string whyNoDevicePlatform() {
  for (const char* ext : {"EGL_EXT_device_enumeration", "EGL_EXT_platform_device"})
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, ext)) return std::string(ext) + " is not advertised";
  EGLint n = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &n) || n == 0) return "EGL lists no device";
  return "";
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
  // Only the absence of the platform is a reason to skip; where it is there, any error making a
  // context on it is a failure (headlessOn's exception fails the test).
  if (const std::string why = whyNoDevicePlatform(); !why.empty()) GTEST_SKIP() << "no EGL device platform here: " << why;
  const auto info = headlessOn("device");
  EXPECT_EQ(info.platform, "egl-device");
}
