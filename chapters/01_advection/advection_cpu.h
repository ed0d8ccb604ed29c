// Chapter 01's CPU twins: the sampling, the backtrace and the three schemes of the GPU passes,
// as plain loops on Eigen grids. They do the same float arithmetic in the same order as the
// shaders (shaders/lib/sampling.glsl, shaders/01_advection/*.glsl), so the GPU and the CPU
// agree to rounding. Positions are in cells: cell (i, j) has its centre at (i + 0.5, j + 0.5).
#pragma once

#include <algorithm>

#include "cpu/grid.h"

namespace advection {

using sf::cpu::Grid;

struct Vec2 {
  float x, y;
};

// The value of cell (i, j); cells beyond the grid are the nearest edge cell (fetchClamped).
inline float fetchClamped(const Grid& g, int i, int j) {
  return g(std::clamp(j, 0, int(g.rows()) - 1), std::clamp(i, 0, int(g.cols()) - 1));
}

// [listing bilinear-cpu]
// Bilinear interpolation between the four cell centres around p (sampleBilinear in GLSL).
inline float sampleBilinear(const Grid& g, Vec2 p) {
  const float qx = p.x - 0.5f, qy = p.y - 0.5f;  // cell centres sit at integer q
  const float bx = std::floor(qx), by = std::floor(qy);
  const float fx = qx - bx, fy = qy - by;        // weights in [0, 1)
  const int i = int(bx), j = int(by);
  const float a = fetchClamped(g, i, j), b = fetchClamped(g, i + 1, j);
  const float d = fetchClamped(g, i, j + 1), e = fetchClamped(g, i + 1, j + 1);
  auto mix = [](float x, float y, float t) { return x * (1.0f - t) + y * t; };  // GLSL's mix
  return mix(mix(a, b, fx), mix(d, e, fx), fy);
}
// [/listing]

// The smallest and largest of the four cells sampleBilinear(g, p) blends (cellRange in GLSL).
void cellRange(const Grid& g, Vec2 p, float& lo, float& hi);

// The Catmull-Rom cubic through the 4 x 4 cells around p (sampleCatmullRom in GLSL): exact for a
// quadratic, third order for a smooth field, where bilinear is second order; it can overshoot the
// cells around p (cellRange clamps it back).
float sampleCatmullRom(const Grid& g, Vec2 p);

// A cell-centred velocity field in domain units per second.
struct Velocity {
  Grid u, v;
};

// [listing backtrace-cpu]
// Where the fluid now at p was one step ago, by the midpoint rule (RK2); h = dt / dx turns a
// velocity into cells per step, and h < 0 traces forward in time.
inline Vec2 backtrace(const Velocity& vel, Vec2 p, float h) {
  const Vec2 mid = {p.x - 0.5f * h * sampleBilinear(vel.u, p), p.y - 0.5f * h * sampleBilinear(vel.v, p)};
  return {p.x - h * sampleBilinear(vel.u, mid), p.y - h * sampleBilinear(vel.v, mid)};
}
// [/listing]

// One step of each scheme. `limiter` clamps the corrected value to the range of the cells the
// forward step interpolated at the departure point (Selle et al. 2007).
Grid semiLagrangian(const Grid& phi, const Velocity& vel, float h);
Grid macCormack(const Grid& phi, const Velocity& vel, float h, bool limiter);
Grid bfecc(const Grid& phi, const Velocity& vel, float h, bool limiter);

}  // namespace advection
