// An OpenGL context, either headless (EGL, no display needed) or a GLFW window.
// Both give the same thing to the rest of the course: a current core-profile context.
#pragma once

#include <memory>
#include <string>

struct GLFWwindow;

namespace sf::gl {

struct ContextInfo {
  std::string vendor, renderer, version;
  std::string platform;  // "egl-device", "egl-surfaceless" or "glfw"
  int major = 0, minor = 0;

  bool atLeast(int maj, int min) const { return major > maj || (major == maj && minor >= min); }
  // Compute shaders, SSBOs and image atomics: the optional, measured variants of the course.
  bool hasCompute() const { return atLeast(4, 3); }
  // Mesa's CPU renderers (llvmpipe, softpipe, swrast): the GPU's work done by the processor,
  // some hundred times slower, so that a run of the paper's sizes barely moves in a minute.
  // The chapter programs then pick a smaller default scene (Chapter::smallScene).
  bool softwareRenderer() const;
};

class Context {
 public:
  // EGL without a window: the device platform (a real GPU on a headless server) and, when that
  // is missing, Mesa's surfaceless platform. SF_EGL_PLATFORM=device|surfaceless forces one.
  static std::unique_ptr<Context> headless();
  // A GLFW window with its own core-profile context; needs a display (X11, or Xvfb).
  static std::unique_ptr<Context> window(int width, int height, const std::string& title);

  virtual ~Context() = default;
  virtual void makeCurrent() = 0;
  virtual GLFWwindow* glfwWindow() const { return nullptr; }

  const ContextInfo& info() const { return info_; }

  // The context made current last (nullptr before any).
  static Context* current();
  // Core profile needs a vertex array object bound even when the vertex shader makes its
  // vertices from gl_VertexID; one empty VAO per context serves every full-screen pass.
  unsigned emptyVertexArray();

 protected:
  void markCurrent();
  static void markNoneCurrent();
  void readInfo(const std::string& platform);  // fills info_ from the current context
  ContextInfo info_;
  unsigned emptyVao_ = 0;
};

// Throws std::runtime_error with the GL error name if glGetError reports one.
void checkError(const char* where);

}  // namespace sf::gl
