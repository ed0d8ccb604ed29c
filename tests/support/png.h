// A PNG decoded for the tests (stb_image), so that a test can look at the pixels a program wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sf::test {

struct Png {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;  // rows top-down, as the file stores them; empty if undecodable
  std::string failure;              // why it could not be decoded ("" when it was)
  // The RGBA of pixel x of row `rowFromTop` (row 0 is the top of the picture).
  const unsigned char* at(int x, int rowFromTop) const { return &rgba[(size_t(rowFromTop) * width + x) * 4]; }
};

// The file decoded to RGBA; rgba is empty when it cannot be, and `failure` says why.
Png loadPng(const std::filesystem::path& path);

}  // namespace sf::test
