// A .npy file read the way NumPy reads it, written here from the format's description (magic,
// version, header length, a Python dict literal, the data) and not from the course's writer
// (common/app/files.cpp), so that the two cannot share a mistake.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sf::test {

struct Npy {
  std::string descr;          // "<f4": little-endian float32
  bool fortranOrder = true;   // false: C order, the last axis fastest
  std::vector<size_t> shape;  // as the header's 'shape' tuple says
  std::vector<float> data;    // the values in file order (float32 files only)

  // The value at a 2D index [row, column] of a C-order array: for a field, [y, x].
  float at(size_t row, size_t column) const { return data.at(row * shape.at(1) + column); }
};

// Throws naming the file and what is wrong with it.
Npy loadNpy(const std::filesystem::path& path);

}  // namespace sf::test
