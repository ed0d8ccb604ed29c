// The one OpenGL header of the course. libepoxy loads GL (and EGL) entry points for both the
// headless EGL context and the GLFW window; GLFW is told not to include any GL header itself.
// No other file includes EGL/, GL/ or GLFW/ headers directly.
#pragma once

#include <epoxy/gl.h>
#include <epoxy/egl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
