#include "cpu/volume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sf::cpu {

float Volume::clamped(int i, int j, int k) const {
  return (*this)(std::clamp(i, 0, nx - 1), std::clamp(j, 0, ny - 1), std::clamp(k, 0, nz - 1));
}

float sampleTrilinear(const Volume& f, float x, float y, float z) {
  const float qx = x - 0.5f, qy = y - 0.5f, qz = z - 0.5f;  // cell centres sit at integer q
  const float bx = std::floor(qx), by = std::floor(qy), bz = std::floor(qz);
  const float fx = qx - bx, fy = qy - by, fz = qz - bz;      // weights in [0, 1)
  const int i = int(bx), j = int(by), k = int(bz);
  auto mix = [](float a, float b, float t) { return a * (1.0f - t) + b * t; };  // GLSL's mix
  const float a = mix(f.clamped(i, j, k), f.clamped(i + 1, j, k), fx);
  const float b = mix(f.clamped(i, j + 1, k), f.clamped(i + 1, j + 1, k), fx);
  const float d = mix(f.clamped(i, j, k + 1), f.clamped(i + 1, j, k + 1), fx);
  const float e = mix(f.clamped(i, j + 1, k + 1), f.clamped(i + 1, j + 1, k + 1), fx);
  return mix(mix(a, b, fy), mix(d, e, fy), fz);
}

NamedArray Volume::named(std::string name) const {
  return {std::move(name), {size_t(nz), size_t(ny), size_t(nx)}, std::vector<float>(values.data(), values.data() + values.size()),
          "z,y,x"};
}

std::vector<Volume> splitVolumeChannels(const std::vector<float>& texels, int nx, int ny, int nz, int channels) {
  const size_t cells = size_t(nx) * ny * nz;
  if (texels.size() != cells * channels) throw std::invalid_argument("splitVolumeChannels: size mismatch");
  std::vector<Volume> out(channels, Volume(nx, ny, nz));
  for (size_t cell = 0; cell < cells; ++cell)
    for (int c = 0; c < channels; ++c) out[c].values[Eigen::Index(cell)] = texels[cell * channels + c];
  return out;
}

std::vector<float> interleaveVolumes(const std::vector<const Volume*>& channels) {
  if (channels.empty()) return {};
  const Volume& first = *channels[0];
  const size_t n = channels.size(), cells = first.size();
  std::vector<float> out(cells * n);
  for (size_t c = 0; c < n; ++c) {
    const Volume& v = *channels[c];
    if (v.nx != first.nx || v.ny != first.ny || v.nz != first.nz) throw std::invalid_argument("interleaveVolumes: size mismatch");
    for (size_t cell = 0; cell < cells; ++cell) out[cell * n + c] = v.values[Eigen::Index(cell)];
  }
  return out;
}

}  // namespace sf::cpu
