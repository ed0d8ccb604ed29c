#include "wake.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace wake {

Signal afterStart(const Signal& s, double tStart) {
  Signal out;
  for (size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= tStart) out.add(s.t[k], s.value[k]);
  double mean = 0;
  for (double v : out.value) mean += v;
  if (!out.value.empty()) mean /= double(out.value.size());
  for (double& v : out.value) v -= mean;
  return out;
}

std::vector<double> zeroCrossings(const Signal& s) {
  std::vector<double> at;
  for (size_t k = 1; k < s.t.size(); ++k) {
    const double a = s.value[k - 1], b = s.value[k];
    if ((a < 0 && b >= 0) || (a >= 0 && b < 0)) at.push_back(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * a / (a - b));
  }
  return at;
}

double crossingFrequency(const Signal& s) {
  const std::vector<double> at = zeroCrossings(s);
  if (at.size() < 3) return 0;
  return double(at.size() - 1) / (2 * (at.back() - at.front()));  // n crossings: n - 1 half periods
}

double spectralPeak(const Signal& s, double fMin, double fMax, int points) {
  const size_t m = s.t.size();
  if (m < 2) return 0;
  const double pi = std::acos(-1.0), t0 = s.t.front(), span = s.t.back() - t0;
  double best = 0, bestPower = -1;
  for (int q = 0; q < points; ++q) {
    const double f = fMin + (fMax - fMin) * q / (points - 1);
    std::complex<double> sum = 0;
    for (size_t k = 0; k < m; ++k) {
      const double w = 0.5 - 0.5 * std::cos(2 * pi * (s.t[k] - t0) / span);  // Hann: the record's ends do not ring
      sum += w * s.value[k] * std::polar(1.0, -2 * pi * f * s.t[k]);
    }
    if (std::norm(sum) > bestPower) {
      bestPower = std::norm(sum);
      best = f;
    }
  }
  return best;
}

Reynolds reynolds(double speed, double diameter, double nu, double dx, double dt, bool cubicFetch) {
  const double courant = std::min(1.0, speed * dt / dx);
  const double numerical = cubicFetch ? 0 : speed * dx * (1 - courant) / 2;
  return {speed * diameter / nu, speed * diameter / (nu + numerical)};
}

Vec2 probePoint(Vec2 centre, Vec2 velocity, double distance) {
  const double speed = std::hypot(velocity.x, velocity.y);
  if (speed == 0) return centre;
  return {float(centre.x - distance * velocity.x / speed), float(centre.y - distance * velocity.y / speed)};
}

double transverseVelocity(const advection::Velocity& u, Vec2 p, Vec2 velocity) {
  const double speed = std::hypot(velocity.x, velocity.y);
  if (speed == 0) return 0;
  const float n = float(u.u.cols());
  const Vec2 cells = {p.x * n, p.y * n};  // sampleBilinear takes cell units
  const double across[2] = {-velocity.y / speed, velocity.x / speed};
  return across[0] * advection::sampleBilinear(u.u, cells) + across[1] * advection::sampleBilinear(u.v, cells);
}

}  // namespace wake
