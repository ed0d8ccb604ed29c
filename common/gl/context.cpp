#include "gl/context.h"

#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

#include "gl/gl.h"

namespace sf::gl {
namespace {

// Core-profile versions to ask for, newest first. 4.1 is the floor of the course's core path
// (it is what macOS offers); 4.3 adds the compute variants.
constexpr int kVersions[][2] = {{4, 6}, {4, 5}, {4, 3}, {4, 1}};

std::string eglErrorText(const char* what) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", what, eglGetError());
  return buf;
}

class EglContext final : public Context {
 public:
  EglContext() {
    const char* forced = std::getenv("SF_EGL_PLATFORM");
    const std::string want = forced ? forced : "";
    std::string why;
    if (want != "surfaceless" && open(deviceDisplay(), &why)) {
      makeCurrent();
      readInfo("egl-device");
      return;
    }
    if (want != "device" &&
        open(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), &why)) {
      makeCurrent();
      readInfo("egl-surfaceless");
      return;
    }
    throw std::runtime_error("no headless OpenGL 4.1+ core context: " + why);
  }

  ~EglContext() override {
    if (current() == this) markNoneCurrent();
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    release(display_);
  }

  void makeCurrent() override {
    // Surfaceless: every chapter renders into its own framebuffer objects.
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(eglErrorText("eglMakeCurrent"));
    markCurrent();
  }

 private:
  // Initialises `display` and creates a context on it; false (with the reason) when it cannot.
  bool open(EGLDisplay display, std::string* why) {
    if (display == EGL_NO_DISPLAY) {
      *why += "[no display] ";
      return false;
    }
    EGLint maj = 0, min = 0;
    if (!eglInitialize(display, &maj, &min)) return fail(why, "eglInitialize");
    ++users()[display];
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(why, "eglBindAPI(OpenGL)");
    // No surface is ever made, so any config will do; without one, EGL_KHR_no_config_context.
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = EGL_NO_CONFIG_KHR;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0) {
      if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context")) return fail(why, "eglChooseConfig");
      config = EGL_NO_CONFIG_KHR;
    }
    for (const auto& v : kVersions) {
      const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, v[0], EGL_CONTEXT_MINOR_VERSION, v[1],
                                EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_NONE};
      context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
      if (context_ != EGL_NO_CONTEXT) break;
    }
    if (context_ == EGL_NO_CONTEXT) {
      fail(why, "eglCreateContext");
      release(display);
      return false;
    }
    display_ = display;
    return true;
  }

  // An EGL display is one per device and process, and eglTerminate ends every context on it:
  // count the contexts that use it and terminate with the last. The count is never destroyed:
  // a context kept in a static elsewhere (the exercise runner keeps one) is destroyed at exit
  // after this function's statics, and its release() must still find the count.
  static std::map<EGLDisplay, int>& users() {
    static auto* count = new std::map<EGLDisplay, int>;
    return *count;
  }
  static void release(EGLDisplay display) {
    if (--users()[display] == 0) eglTerminate(display);
  }

  static bool fail(std::string* why, const char* what) {
    *why += "[" + eglErrorText(what) + "] ";
    return false;
  }

  static EGLDisplay deviceDisplay() {
    if (!epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_device_enumeration") ||
        !epoxy_has_egl_extension(EGL_NO_DISPLAY, "EGL_EXT_platform_device"))
      return EGL_NO_DISPLAY;
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (!eglQueryDevicesEXT(16, devices, &n) || n == 0) return EGL_NO_DISPLAY;
    // The first device: a GPU when the machine has one (Mesa lists its software device last).
    return eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

void printGlfwError(int code, const char* text) { std::fprintf(stderr, "GLFW error 0x%x: %s\n", code, text); }

class GlfwContext final : public Context {
 public:
  GlfwContext(int width, int height, const std::string& title) {
    glfwSetErrorCallback(printGlfwError);
    if (!glfwInit()) throw std::runtime_error("cannot open a window: glfwInit failed (is DISPLAY set?)");
    // Ask for the newest version first; the refusals on the way down are expected, so the
    // error callback stays quiet until a window exists.
    glfwSetErrorCallback(nullptr);
    for (const auto& v : kVersions) {
      glfwDefaultWindowHints();
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v[0]);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v[1]);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
      window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
      if (window_) break;
    }
    glfwSetErrorCallback(printGlfwError);
    if (!window_) {
      glfwTerminate();
      throw std::runtime_error("cannot open a window with an OpenGL 4.1+ core context");
    }
    makeCurrent();
    glfwSwapInterval(1);
    readInfo("glfw");
  }

  ~GlfwContext() override {
    if (current() == this) markNoneCurrent();
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  void makeCurrent() override {
    glfwMakeContextCurrent(window_);
    markCurrent();
  }
  GLFWwindow* glfwWindow() const override { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace

namespace {
Context* g_current = nullptr;
}

Context* Context::current() { return g_current; }
void Context::markCurrent() { g_current = this; }
void Context::markNoneCurrent() { g_current = nullptr; }

unsigned Context::emptyVertexArray() {
  if (!emptyVao_) glGenVertexArrays(1, &emptyVao_);
  return emptyVao_;
}

bool ContextInfo::softwareRenderer() const {
  for (const char* name : {"llvmpipe", "softpipe", "swrast"})
    if (renderer.find(name) != std::string::npos) return true;
  return false;
}

std::unique_ptr<Context> Context::headless() { return std::make_unique<EglContext>(); }

std::unique_ptr<Context> Context::window(int width, int height, const std::string& title) {
  return std::make_unique<GlfwContext>(width, height, title);
}

void Context::readInfo(const std::string& platform) {
  auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  info_.vendor = str(GL_VENDOR);
  info_.renderer = str(GL_RENDERER);
  info_.version = str(GL_VERSION);
  info_.platform = platform;
  glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
  glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
}

void checkError(const char* where) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  const char* name = "unknown";
  switch (e) {
    case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
    case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
    case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
    case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
  }
  throw std::runtime_error(std::string("OpenGL error ") + name + " in " + where);
}

}  // namespace sf::gl
