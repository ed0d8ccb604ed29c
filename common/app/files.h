// Output files, each written whole or not at all: the bytes go to a temporary file beside the
// target, which is renamed over it only once complete.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cpu/grid.h"

namespace sf::app {

// Throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& bytes);

// NumPy .npy, version 1.0, little-endian float32, C order.
std::string encodeNpy(const std::vector<size_t>& shape, const std::vector<float>& data);
void writeNpy(const std::filesystem::path& path, const cpu::NamedArray& array);
// Reads back what writeNpy wrote (float32, C order); for tests and tools.
cpu::NamedArray readNpy(const std::filesystem::path& path);

// 8-bit RGBA, rows bottom-up as OpenGL reads them; the file is stored top-down.
void writePng(const std::filesystem::path& path, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace sf::app
