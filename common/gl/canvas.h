// An 8-bit RGBA render target for pictures (PNG frames, figures): what the window would show.
#pragma once

#include <cstdint>
#include <vector>

#include "gl/gl.h"

namespace sf::gl {

class Canvas {
 public:
  Canvas(int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void bind();  // as the draw framebuffer, viewport covering it, cleared to black
  std::vector<std::uint8_t> read();  // rows bottom-up
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  GLuint texture_ = 0, framebuffer_ = 0;
};

}  // namespace sf::gl
