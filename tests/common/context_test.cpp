// Headless contexts on both EGL platforms, and what the course needs from them.
#include <cstdlib>
#include <stdexcept>
#include <string>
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

// What Context::headless says when no display it tried made a context (context.cpp): EGL could
// not initialise the device's display or make an OpenGL 4.1+ core context on it.
constexpr const char* kNoContext = "no headless OpenGL 4.1+ core context";

TEST(Context, DevicePlatformWorksWhereEglHasDevices) {
  // Skipped, with the reason, where EGL has no device platform, or lists a device on which no
  // context can be made (a GPU this process may not open, a device without desktop OpenGL).
  // A context that is made but is not what was asked for is a failure, and so is any other error.
  if (const std::string why = whyNoDevicePlatform(); !why.empty()) GTEST_SKIP() << "no EGL device platform here: " << why;
  sf::gl::ContextInfo info;
  try {
    info = headlessOn("device");
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    if (what.rfind(kNoContext, 0) != 0) throw;
    while (!what.empty() && what.back() == ' ') what.pop_back();
    EGLint devices = 0;
    eglQueryDevicesEXT(0, nullptr, &devices);
    GTEST_SKIP() << "EGL lists " << devices << " device(s), but the first makes no context: " << what;
  }
  EXPECT_EQ(info.platform, "egl-device");
  EXPECT_TRUE(info.atLeast(4, 1)) << info.version;
}
