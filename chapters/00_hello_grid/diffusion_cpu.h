// Chapter 00's CPU twin: the same diffusion step and brush as the GPU passes, written as
// plainly as the math, on Eigen grids. It is the reference the GPU is checked against.
#pragma once

#include <cstdint>

#include "app/scene.h"
#include "cpu/grid.h"

namespace hello {

using sf::cpu::Grid;

// How many explicit substeps keep alpha = D dt / dx^2 within the stable 1/4, and the alpha of
// each: a step of alpha 0.6 is taken as 3 substeps of 0.2.
struct Substeps {
  int count;
  float alpha;
};
Substeps substeps(double diffusivity, double dt, double dx);

// [listing diffuse-cpu]
// One step of u' = u + alpha (u_e + u_w + u_n + u_s - 4u), edge neighbours clamped.
inline Grid diffuseStep(const Grid& u, float alpha) {
  const auto ny = u.rows(), nx = u.cols();
  Grid out(ny, nx);
  for (Eigen::Index j = 0; j < ny; ++j)
    for (Eigen::Index i = 0; i < nx; ++i) {
      const float east = u(j, std::min(i + 1, nx - 1)), west = u(j, std::max<Eigen::Index>(i - 1, 0));
      const float north = u(std::min(j + 1, ny - 1), i), south = u(std::max<Eigen::Index>(j - 1, 0), i);
      out(j, i) = u(j, i) + alpha * (east + west + north + south - 4.0f * u(j, i));
    }
  return out;
}
// [/listing]

// The brush of paint.frag: adds sign * amount * (1 - (r/R)^2)^2 within R cells of (cx, cy)
// (positions in cells), never below zero.
void paint(Grid& u, float cx, float cy, float radius, float amount, float sign);

// The initial field of a scene: its [[shape]] entries (disk, box, noise) added up, or the
// default picture (a disk and a box) when the scene has none. Deterministic for a seed.
Grid initialField(const sf::app::Scene& scene, int n, std::uint64_t seed);

}  // namespace hello
