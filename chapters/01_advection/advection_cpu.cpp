#include "advection_cpu.h"

#include <cmath>

namespace advection {

void cellRange(const Grid& g, Vec2 p, float& lo, float& hi) {
  const int i = int(std::floor(p.x - 0.5f)), j = int(std::floor(p.y - 0.5f));
  const float a = fetchClamped(g, i, j), b = fetchClamped(g, i + 1, j);
  const float d = fetchClamped(g, i, j + 1), e = fetchClamped(g, i + 1, j + 1);
  lo = std::min(std::min(a, b), std::min(d, e));
  hi = std::max(std::max(a, b), std::max(d, e));
}

// The weights in GLSL's order of operations (catmullRomWeights), then each row summed left to
// right and the rows bottom to top, as sampleCatmullRom does.
float sampleCatmullRom(const Grid& g, Vec2 p) {
  const float qx = p.x - 0.5f, qy = p.y - 0.5f;
  const float bx = std::floor(qx), by = std::floor(qy);
  const int i = int(bx), j = int(by);
  auto weights = [](float f, float w[4]) {
    const float f2 = f * f, f3 = f2 * f;
    w[0] = 0.5f * (-f + 2.0f * f2 - f3);
    w[1] = 0.5f * (2.0f - 5.0f * f2 + 3.0f * f3);
    w[2] = 0.5f * (f + 4.0f * f2 - 3.0f * f3);
    w[3] = 0.5f * (f3 - f2);
  };
  float wx[4], wy[4];
  weights(qx - bx, wx);
  weights(qy - by, wy);
  float sum = 0.0f;
  for (int r = 0; r < 4; ++r) {
    const int row = j + r - 1;
    const float value = wx[0] * fetchClamped(g, i - 1, row) + wx[1] * fetchClamped(g, i, row) +
                        wx[2] * fetchClamped(g, i + 1, row) + wx[3] * fetchClamped(g, i + 2, row);
    sum += wy[r] * value;
  }
  return sum;
}

namespace {
Vec2 centre(Eigen::Index i, Eigen::Index j) { return {float(i) + 0.5f, float(j) + 0.5f}; }
}  // namespace

// [listing schemes-cpu]
Grid semiLagrangian(const Grid& phi, const Velocity& vel, float h) {
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) out(j, i) = sampleBilinear(phi, backtrace(vel, centre(i, j), h));
  return out;
}

Grid macCormack(const Grid& phi, const Velocity& vel, float h, bool limiter) {
  const Grid forward = semiLagrangian(phi, vel, h);        // phi_hat
  const Grid backward = semiLagrangian(forward, vel, -h);  // phi_hat carried back: phi_n + 2 x error
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) {
      float value = forward(j, i) + 0.5f * (phi(j, i) - backward(j, i));
      if (limiter) {
        float lo, hi;
        cellRange(phi, backtrace(vel, centre(i, j), h), lo, hi);
        value = std::clamp(value, lo, hi);
      }
      out(j, i) = value;
    }
  return out;
}

Grid bfecc(const Grid& phi, const Velocity& vel, float h, bool limiter) {
  const Grid forward = semiLagrangian(phi, vel, h);
  const Grid backward = semiLagrangian(forward, vel, -h);
  const Grid compensated = phi + 0.5f * (phi - backward);  // phi_n minus half the round-trip error
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) {
      const Vec2 from = backtrace(vel, centre(i, j), h);
      float value = sampleBilinear(compensated, from);
      if (limiter) {
        float lo, hi;
        cellRange(phi, from, lo, hi);
        value = std::clamp(value, lo, hi);
      }
      out(j, i) = value;
    }
  return out;
}
// [/listing]

}  // namespace advection
