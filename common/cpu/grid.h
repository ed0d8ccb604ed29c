// CPU grids: the reference side of every GPU pass.
//
// A 2D scalar field is an Eigen array in row-major order, indexed grid(j, i) for cell (i, j):
// row j is y (j = 0 at the bottom, as in OpenGL textures), column i is x. That is also the
// memory order of a texture, so uploads, read-backs and .npy dumps need no transposition.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sf::cpu {

using Grid = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Any field as it is dumped: a name, a shape (slowest axis first) and float32 values.
struct NamedArray {
  std::string name;
  std::vector<size_t> shape;
  std::vector<float> data;
  std::string axes;  // e.g. "y,x" or "z,y,x,c": what each axis of `shape` is

  static NamedArray fromGrid(std::string name, const Grid& g) {
    return {std::move(name), {size_t(g.rows()), size_t(g.cols())},
            std::vector<float>(g.data(), g.data() + g.size()), "y,x"};
  }
};

// Splits interleaved channels (RGBA texels, as read back) into one grid per channel.
std::vector<Grid> splitChannels(const std::vector<float>& texels, int width, int height, int channels);
// The inverse: interleaves equally sized grids into texels.
std::vector<float> interleave(const std::vector<const Grid*>& channels);

}  // namespace sf::cpu
