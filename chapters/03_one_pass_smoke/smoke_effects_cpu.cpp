#include "smoke_effects_cpu.h"

#include <algorithm>
#include <cmath>

#include "app/errors.h"

namespace one_pass_smoke {

ScalarScheme parseScalarScheme(const std::string& name) {
  if (name == "semi-lagrangian") return ScalarScheme::SemiLagrangian;
  if (name == "maccormack") return ScalarScheme::MacCormack;
  if (name == "bfecc") return ScalarScheme::Bfecc;
  throw sf::app::UsageError("scalar_scheme: '" + name + "' is none of semi-lagrangian, maccormack, bfecc");
}

namespace {
Vec2 centre(Eigen::Index i, Eigen::Index j) { return {float(i) + 0.5f, float(j) + 0.5f}; }
}  // namespace

float emitterCoverage(Vec2 p, Vec2 c, float radius) {
  const float dx = p.x - c.x, dy = p.y - c.y;
  return std::clamp(radius - std::sqrt(dx * dx + dy * dy) + 0.5f, 0.0f, 1.0f);
}

Grid emit(const Grid& q, const std::vector<Emitter>& emitters, double Emitter::*rate, float dt, float keep) {
  const float m = float(q.cols());
  Grid out(q.rows(), q.cols());
  for (Eigen::Index j = 0; j < q.rows(); ++j)
    for (Eigen::Index i = 0; i < q.cols(); ++i) {
      float value = q(j, i) * keep;
      for (const Emitter& e : emitters)
        value += dt * float(e.*rate) * emitterCoverage(centre(i, j), {float(e.x) * m, float(e.y) * m}, float(e.radius) * m);
      out(j, i) = value;
    }
  return out;
}

Vec2 departure(const Velocity& vel, Vec2 p, float h, float toVelocity) {
  const Vec2 d = advection::backtrace(vel, {p.x * toVelocity, p.y * toVelocity}, h * toVelocity);
  return {d.x / toVelocity, d.y / toVelocity};
}

namespace {

// Every cell's departure point, then the field read there: the schemes below are built of these.
std::vector<Vec2> departures(const Grid& phi, const Velocity& vel, float h, float toVelocity) {
  std::vector<Vec2> out;
  out.reserve(size_t(phi.size()));
  for (Eigen::Index j = 0; j < phi.rows(); ++j)
    for (Eigen::Index i = 0; i < phi.cols(); ++i) out.push_back(departure(vel, centre(i, j), h, toVelocity));
  return out;
}
Grid sampleAt(const Grid& phi, const std::vector<Vec2>& at) {
  Grid out(phi.rows(), phi.cols());
  for (Eigen::Index k = 0; k < phi.size(); ++k) out.data()[k] = advection::sampleBilinear(phi, at[size_t(k)]);
  return out;
}
// The limiter: each value clamped to the range of the phi cells around its departure point.
void limit(Grid& value, const Grid& phi, const std::vector<Vec2>& at) {
  for (Eigen::Index k = 0; k < value.size(); ++k) {
    float lo, hi;
    advection::cellRange(phi, at[size_t(k)], lo, hi);
    value.data()[k] = std::clamp(value.data()[k], lo, hi);
  }
}

}  // namespace

Grid transport(const Grid& phi, const Velocity& vel, float h, float toVelocity, ScalarScheme scheme, bool limiter) {
  const std::vector<Vec2> back = departures(phi, vel, h, toVelocity);
  const Grid forward = sampleAt(phi, back);
  if (scheme == ScalarScheme::SemiLagrangian) return forward;
  const Grid returned = sampleAt(forward, departures(phi, vel, -h, toVelocity));  // phi_n + twice the error
  Grid out;
  if (scheme == ScalarScheme::MacCormack) {
    out = forward + 0.5f * (phi - returned);
  } else {
    const Grid compensated = phi + 0.5f * (phi - returned);
    out = sampleAt(compensated, back);
  }
  if (limiter) limit(out, phi, back);
  return out;
}

Velocity buoyancy(const Velocity& vel, const Grid& smoke, const Grid& temperature, float toScalar, float dt,
                  float alpha, float beta) {
  Velocity out = vel;
  for (Eigen::Index j = 0; j < vel.v.rows(); ++j)
    for (Eigen::Index i = 0; i < vel.v.cols(); ++i) {
      const Vec2 c = centre(i, j);
      const Vec2 p = {c.x * toScalar, c.y * toScalar};
      const float s = advection::sampleBilinear(smoke, p), heat = advection::sampleBilinear(temperature, p);
      out.v(j, i) = vel.v(j, i) + dt * (beta * heat - alpha * s);
    }
  return out;
}

Grid curl(const Velocity& vel, float cells) {
  const int n = int(vel.u.cols());
  Grid w(vel.u.rows(), vel.u.cols());
  for (int j = 0; j < int(vel.u.rows()); ++j)
    for (int i = 0; i < n; ++i) {
      const float dv = advection::fetchClamped(vel.v, i + 1, j) - advection::fetchClamped(vel.v, i - 1, j);
      const float du = advection::fetchClamped(vel.u, i, j + 1) - advection::fetchClamped(vel.u, i, j - 1);
      w(j, i) = 0.5f * cells * (dv - du);
    }
  return w;
}

Vec2 confinementForce(Vec2 g, float w, float epsilon, float dx) {
  const float length = std::sqrt(g.x * g.x + g.y * g.y) + 1e-5f;
  const Vec2 n = {g.x / length, g.y / length};
  const float scale = epsilon * dx * w;
  return {scale * n.y, -(scale * n.x)};
}

Velocity confine(const Velocity& vel, const Grid& w, float epsilon, float dx, float dt) {
  Velocity out = vel;
  auto swirl = [&w](int i, int j) { return std::abs(advection::fetchClamped(w, i, j)); };
  for (int j = 0; j < int(w.rows()); ++j)
    for (int i = 0; i < int(w.cols()); ++i) {
      const Vec2 g = {0.5f * (swirl(i + 1, j) - swirl(i - 1, j)), 0.5f * (swirl(i, j + 1) - swirl(i, j - 1))};
      const Vec2 f = confinementForce(g, w(j, i), epsilon, dx);
      out.u(j, i) = vel.u(j, i) + dt * f.x;
      out.v(j, i) = vel.v(j, i) + dt * f.y;
    }
  return out;
}

double enstrophy(const Grid& w) {
  const double dx = 1.0 / double(w.cols());
  return 0.5 * w.cast<double>().square().sum() * dx * dx;
}

float burned(float fuel, float temperature, float fraction, float ignition) {
  return temperature >= ignition ? fuel * fraction : 0.0f;
}

Burnt combust(const Grid& fuel, const Grid& temperature, const Grid& smoke, float fraction, float ignition,
              float heatPerFuel, float sootPerFuel) {
  Burnt out{fuel, temperature, smoke};
  for (Eigen::Index k = 0; k < fuel.size(); ++k) {
    const float b = burned(fuel.data()[k], temperature.data()[k], fraction, ignition);
    out.fuel.data()[k] = fuel.data()[k] + -1.0f * b;
    out.temperature.data()[k] = temperature.data()[k] + heatPerFuel * b;
    out.smoke.data()[k] = smoke.data()[k] + sootPerFuel * b;
  }
  return out;
}

}  // namespace one_pass_smoke
