#include "cpu/grid.h"

#include <stdexcept>

namespace sf::cpu {

std::vector<Grid> splitChannels(const std::vector<float>& texels, int width, int height, int channels) {
  if (texels.size() != size_t(width) * height * channels) throw std::invalid_argument("splitChannels: size mismatch");
  std::vector<Grid> out(channels, Grid(height, width));
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      for (int c = 0; c < channels; ++c) out[c](j, i) = texels[(size_t(j) * width + i) * channels + c];
  return out;
}

std::vector<float> interleave(const std::vector<const Grid*>& channels) {
  if (channels.empty()) return {};
  const auto rows = channels[0]->rows(), cols = channels[0]->cols();
  const size_t n = channels.size();
  std::vector<float> out(size_t(rows) * cols * n);
  for (size_t c = 0; c < n; ++c) {
    if (channels[c]->rows() != rows || channels[c]->cols() != cols) throw std::invalid_argument("interleave: size mismatch");
    for (Eigen::Index j = 0; j < rows; ++j)
      for (Eigen::Index i = 0; i < cols; ++i) out[(size_t(j) * cols + i) * n + c] = (*channels[c])(j, i);
  }
  return out;
}

}  // namespace sf::cpu
