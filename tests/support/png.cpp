#include "support/png.h"

#include <stb_image.h>

namespace sf::test {

Png loadPng(const std::filesystem::path& path) {
  Png p;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &p.width, &p.height, &channels, 4);
  if (!data) {
    p.failure = stbi_failure_reason();
    return p;
  }
  p.rgba.assign(data, data + size_t(p.width) * p.height * 4);
  stbi_image_free(data);
  return p;
}

}  // namespace sf::test
