// An 8-bit RGBA render target for pictures (PNG frames, figures): what the window would show.
// With `depth`, it has a depth buffer too, for a picture of something 3D (chapter 06's mesh) that
// is drawn offscreen and then copied into a framebuffer without one (the window's).
#pragma once

#include <cstdint>
#include <vector>

#include "gl/handle.h"

namespace sf::gl {

class Canvas {
 public:
  Canvas(int width, int height, bool depth = false);

  void bind();  // as the draw framebuffer, viewport covering it, cleared to black (depth to 1)
  std::vector<std::uint8_t> read();  // rows bottom-up
  int width() const { return width_; }
  int height() const { return height_; }
  GLuint framebuffer() const { return framebuffer_.id(); }
  GLuint texture() const { return texture_.id(); }  // the colour attachment (the window's panel shows one)

 private:
  int width_, height_;
  Texture texture_;
  Renderbuffer depth_;  // only with depth
  Framebuffer framebuffer_;
};

}  // namespace sf::gl
