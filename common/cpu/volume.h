// CPU volumes: the reference side of chapter 08's 3D passes.
//
// A 3D scalar field of nx x ny x nz cells, cell (i, j, k) at x = i, y = j, z = k, stored with x
// fastest, then y, then z: the memory order of a 3D texture (gl::Field::download), so uploads,
// read-backs and .npy dumps (axes "z,y,x") need no transposition. Cell (i, j, k)'s centre is at
// (i + 0.5, j + 0.5, k + 0.5) in cells, as in 2D (cpu/grid.h, shaders/lib/sampling.glsl).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cpu/grid.h"

namespace sf::cpu {

struct Volume {
  Volume() = default;
  Volume(int nx, int ny, int nz, float fill = 0.0f)
      : nx(nx), ny(ny), nz(nz), values(Eigen::ArrayXf::Constant(Eigen::Index(nx) * ny * nz, fill)) {}

  int nx = 0, ny = 0, nz = 0;
  Eigen::ArrayXf values;  // nx * ny * nz, x fastest

  Eigen::Index index(int i, int j, int k) const { return (Eigen::Index(k) * ny + j) * nx + i; }
  float& operator()(int i, int j, int k) { return values[index(i, j, k)]; }
  float operator()(int i, int j, int k) const { return values[index(i, j, k)]; }
  // The cell's value with cells outside the volume clamped to the nearest edge cell (a wall
  // across which the field does not change), as fetchClamped does in 2D.
  float clamped(int i, int j, int k) const;
  size_t size() const { return size_t(values.size()); }

  // The array --dump writes: shape (nz, ny, nx), axes "z,y,x".
  NamedArray named(std::string name) const;
};

// An n^3 volume of f(x, y, z) at each cell centre, x, y and z in domain units ([0, 1]^3).
template <class F>
Volume sampledAtCentres(int n, F f) {
  Volume v(n, n, n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) v(i, j, k) = f((i + 0.5f) / n, (j + 0.5f) / n, (k + 0.5f) / n);
  return v;
}

// Trilinear interpolation between the eight cell centres around (x, y, z) (in cells), cells
// beyond the walls clamped to the edge cell: the CPU side of sampleTrilinear in
// shaders/lib/volume_sampling.glsl, the same float steps (GLSL's mix) in the same order.
float sampleTrilinear(const Volume& f, float x, float y, float z);

// Splits interleaved channels (RGBA texels of a 3D texture, as read back) into one volume each.
std::vector<Volume> splitVolumeChannels(const std::vector<float>& texels, int nx, int ny, int nz, int channels);
// The inverse: interleaves equally sized volumes into texels.
std::vector<float> interleaveVolumes(const std::vector<const Volume*>& channels);

}  // namespace sf::cpu
