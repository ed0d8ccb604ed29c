#include "smoke_3d_cpu.h"

#include <algorithm>
#include <cmath>

namespace going3d {

namespace {

int mirrorIndex(int k, int n) { return k < 0 ? -1 - k : (k >= n ? 2 * n - 1 - k : k); }

// The neighbour's texel by the mirror rule: its density and its velocity, the normal component
// flipped beyond each wall crossed.
struct Texel {
  float u, v, w, rho;
};
Texel mirrored(const Gas3& g, int i, int j, int k) {
  const int n = g.rho.nx;
  const int a = mirrorIndex(i, n), b = mirrorIndex(j, n), c = mirrorIndex(k, n);
  Texel t{g.u(a, b, c), g.v(a, b, c), g.w(a, b, c), g.rho(a, b, c)};
  if (i < 0 || i >= n) t.u = -t.u;
  if (j < 0 || j >= n) t.v = -t.v;
  if (k < 0 || k >= n) t.w = -t.w;
  return t;
}

float donorFlux(float rho, float rhoNext, float u, float uNext) {
  const float face = 0.5f * (u + uNext);
  return face * (face > 0.0f ? rho : rhoNext);
}

}  // namespace

float coverage(const Ball& b, float px, float py, float pz) {
  const float d = std::sqrt((px - b.x) * (px - b.x) + (py - b.y) * (py - b.y) + (pz - b.z) * (pz - b.z));
  return std::clamp(b.radius - d + 0.5f, 0.0f, 1.0f);
}

Gas3 uniformGas(int n, float rho0) { return {Volume(n, n, n, rho0), Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)}; }

std::vector<float> stateTexels(const Gas3& g, float densityOffset) {
  Volume stored = g.rho;
  stored.values -= densityOffset;
  return sf::cpu::interleaveVolumes({&g.u, &g.v, &g.w, &stored});
}

Gas3 gasOfTexels(const std::vector<float>& texels, int n, float densityOffset) {
  std::vector<Volume> c = sf::cpu::splitVolumeChannels(texels, n, n, n, 4);
  c[3].values += densityOffset;
  return {c[3], c[0], c[1], c[2]};
}

void backtrace3(const Gas3& g, const float p[3], const float up[3], float h, float out[3]) {
  float mid[3];
  for (int a = 0; a < 3; ++a) mid[a] = p[a] - 0.5f * h * up[a];
  const float um[3] = {sampleTrilinear(g.u, mid[0], mid[1], mid[2]), sampleTrilinear(g.v, mid[0], mid[1], mid[2]),
                       sampleTrilinear(g.w, mid[0], mid[1], mid[2])};
  for (int a = 0; a < 3; ++a) out[a] = p[a] - h * um[a];
}

// [listing one-pass-3d-cpu]
Gas3 onePassStep3(const Gas3& in, const OnePass3Constants& c) {
  const int n = in.rho.nx;
  const float h = c.dt / c.dx, alpha = c.nu * c.dt / (c.dx * c.dx), rho0 = c.eos.rho0;
  Gas3 out = uniformGas(n, 0);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Texel t = mirrored(in, i, j, k);
        const Texel e = mirrored(in, i + 1, j, k), w = mirrored(in, i - 1, j, k);
        const Texel no = mirrored(in, i, j + 1, k), s = mirrored(in, i, j - 1, k);
        const Texel f = mirrored(in, i, j, k + 1), b = mirrored(in, i, j, k - 1);
        const float p[3] = {i + 0.5f, j + 0.5f, k + 0.5f}, up[3] = {t.u, t.v, t.w};
        float from[3];
        backtrace3(in, p, up, h, from);
        const float carriedRho = sampleTrilinear(in.rho, from[0], from[1], from[2]);
        float next;
        if (c.conservative) {
          const float fluxes = donorFlux(t.rho, e.rho, t.u, e.u) - donorFlux(w.rho, t.rho, w.u, t.u) +
                               donorFlux(t.rho, no.rho, t.v, no.v) - donorFlux(s.rho, t.rho, s.v, t.v) +
                               donorFlux(t.rho, f.rho, t.w, f.w) - donorFlux(b.rho, t.rho, b.w, t.w);
          next = t.rho - c.dt * fluxes / c.dx;
        } else {
          const float divU = (e.u - w.u + no.v - s.v + f.w - b.w) / (2.0f * c.dx);
          next = carriedRho - c.dt * carriedRho * divU;
        }
        if (c.densityClamp)
          next = std::clamp(next, density_pressure::kDensityClampLow * rho0, density_pressure::kDensityClampHigh * rho0);

        using density_pressure::pressureOf;
        const float guard = std::max(next, 1e-6f * rho0);
        const float ax = -((pressureOf(e.rho, c.eos) - pressureOf(w.rho, c.eos)) / (2.0f * c.dx)) / guard;
        const float ay = -((pressureOf(no.rho, c.eos) - pressureOf(s.rho, c.eos)) / (2.0f * c.dx)) / guard;
        const float az = -((pressureOf(f.rho, c.eos) - pressureOf(b.rho, c.eos)) / (2.0f * c.dx)) / guard;
        const float lapU = e.u + w.u + no.u + s.u + f.u + b.u - 6.0f * t.u;
        const float lapV = e.v + w.v + no.v + s.v + f.v + b.v - 6.0f * t.v;
        const float lapW = e.w + w.w + no.w + s.w + f.w + b.w - 6.0f * t.w;
        float u = sampleTrilinear(in.u, from[0], from[1], from[2]) + alpha * lapU + c.dt * ax;
        float v = sampleTrilinear(in.v, from[0], from[1], from[2]) + alpha * lapV + c.dt * ay;
        float ww = sampleTrilinear(in.w, from[0], from[1], from[2]) + alpha * lapW + c.dt * az;
        if (i == 0 || i == n - 1) u = 0;  // walls
        if (j == 0 || j == n - 1) v = 0;
        if (k == 0 || k == n - 1) ww = 0;
        out.rho(i, j, k) = next, out.u(i, j, k) = u, out.v(i, j, k) = v, out.w(i, j, k) = ww;
      }
  return out;
}
// [/listing]

Volume emitScalar(const Volume& q, const std::vector<Ball>& balls, float dt) {
  Volume out = q;
  for (const Ball& b : balls)
    for (int k = 0; k < q.nz; ++k)
      for (int j = 0; j < q.ny; ++j)
        for (int i = 0; i < q.nx; ++i) out(i, j, k) += dt * b.rate * coverage(b, i + 0.5f, j + 0.5f, k + 0.5f);
  return out;
}

Gas3 emitVelocity(const Gas3& g, const std::vector<Ball>& balls) {
  Gas3 out = g;
  const int n = g.rho.nx;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const Ball& b : balls) {
          if (b.u == 0 && b.v == 0 && b.w == 0) continue;
          const float dx = i + 0.5f - b.x, dy = j + 0.5f - b.y, dz = k + 0.5f - b.z;
          if (std::sqrt(dx * dx + dy * dy + dz * dz) <= b.radius) out.u(i, j, k) = b.u, out.v(i, j, k) = b.v, out.w(i, j, k) = b.w;
        }
  return out;
}

Gas3 buoyancy(const Gas3& g, const Volume& smoke, const Volume& temperature, float dt, float alpha, float beta) {
  Gas3 out = g;
  out.v.values = g.v.values + dt * (beta * temperature.values - alpha * smoke.values);
  return out;
}

Volume advectScalar(const Volume& q, const Gas3& g, float h, float keep) {
  Volume out = q;
  for (int k = 0; k < q.nz; ++k)
    for (int j = 0; j < q.ny; ++j)
      for (int i = 0; i < q.nx; ++i) {
        const float p[3] = {i + 0.5f, j + 0.5f, k + 0.5f}, up[3] = {g.u(i, j, k), g.v(i, j, k), g.w(i, j, k)};
        float from[3];
        backtrace3(g, p, up, h, from);
        out(i, j, k) = sampleTrilinear(q, from[0], from[1], from[2]) * keep;
      }
  return out;
}

sf::cpu::Points moveParticles(const sf::cpu::Points& x, const Gas3& g, float dt, float wallGap, sf::cpu::Points* velocities) {
  const float cells = float(g.rho.nx), gap = wallGap / cells;
  auto clampToBox = [gap](float c) { return std::clamp(c, gap, 1.0f - gap); };
  auto velocityAt = [&](const float p[3], float out[3]) {
    out[0] = sampleTrilinear(g.u, p[0] * cells, p[1] * cells, p[2] * cells);
    out[1] = sampleTrilinear(g.v, p[0] * cells, p[1] * cells, p[2] * cells);
    out[2] = sampleTrilinear(g.w, p[0] * cells, p[1] * cells, p[2] * cells);
  };
  sf::cpu::Points out(x.rows(), 3);
  if (velocities) velocities->resize(x.rows(), 3);
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    const float p[3] = {x(r, 0), x(r, 1), x(r, 2)};
    float u0[3], mid[3], um[3];
    velocityAt(p, u0);
    for (int a = 0; a < 3; ++a) mid[a] = clampToBox(p[a] + 0.5f * dt * u0[a]);
    velocityAt(mid, um);
    for (int a = 0; a < 3; ++a) {
      out(r, a) = clampToBox(p[a] + dt * um[a]);
      if (velocities) (*velocities)(r, a) = um[a];
    }
  }
  return out;
}

}  // namespace going3d
