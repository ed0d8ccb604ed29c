#include "wcsph_cpu.h"

#include <algorithm>
#include <cmath>

namespace measuring {

namespace {
constexpr float kPi = 3.14159265358979f;
constexpr float kSigma = 7.0f / (4.0f * kPi);  // Wendland C2's 2D normalisation
}  // namespace

float kernelW(float r, float h) {
  const float q = r / h;
  if (q >= 2.0f) return 0.0f;
  const float t = 1.0f - 0.5f * q;
  return kSigma / (h * h) * t * t * t * t * (2.0f * q + 1.0f);
}

float kernelDW(float r, float h) {
  const float q = r / h;
  if (q >= 2.0f) return 0.0f;
  const float t = 1.0f - 0.5f * q;
  return kSigma / (h * h * h) * (-5.0f * q) * t * t * t;
}

CellGrid cellGridFor(float h) { return {std::max(1, int(std::floor(1.0f / (2.0f * h))))}; }

int cellOf(const CellGrid& g, float x, float y) {
  const int i = std::clamp(int(std::floor(x * float(g.across))), 0, g.across - 1);
  const int j = std::clamp(int(std::floor(y * float(g.across))), 0, g.across - 1);
  return j * g.across + i;
}

// [listing twin-sort]
CellLists countingSort(const Points& x, const CellGrid& grid) {
  const int n = int(x.rows()), cells = grid.cells();
  CellLists l;
  l.cellOfParticle.resize(size_t(n)), l.rank.resize(size_t(n)), l.sorted.resize(size_t(n));
  l.counts.assign(size_t(cells), 0);
  for (int p = 0; p < n; ++p) {  // count: the cell, and the rank an atomic add hands out
    const int c = cellOf(grid, x(p, 0), x(p, 1));
    l.cellOfParticle[size_t(p)] = c;
    l.rank[size_t(p)] = l.counts[size_t(c)]++;
  }
  l.start.assign(size_t(cells) + 1, 0);  // scan: start[c] = counts[0] + ... + counts[c - 1]
  for (int c = 0; c < cells; ++c) l.start[size_t(c) + 1] = l.start[size_t(c)] + l.counts[size_t(c)];
  for (int p = 0; p < n; ++p)  // scatter
    l.sorted[size_t(l.start[size_t(l.cellOfParticle[size_t(p)])] + l.rank[size_t(p)])] = p;
  return l;
}
// [/listing]

float pressure(float rho, const Constants& k) {
  const float ratio = rho / k.rho0;
  float power = 1.0f;
  for (int e = 0; e < k.gamma; ++e) power *= ratio;
  return std::max(k.B() * (power - 1.0f), 0.0f);
}

void wallAcceleration(float x, float y, const Constants& k, float* ax, float* ay) {
  if (!k.walls) return;
  const float range = 0.5f * k.spacing;
  const auto push = [&](float d) { return d < range ? k.wallPush * (1.0f - std::max(d, 0.0f) / range) : 0.0f; };
  *ax += push(x) - push(1.0f - x);
  *ay += push(y) - push(1.0f - y);
}

namespace {
// Calls f(j) for every particle j in the 3 x 3 cells around x's cell.
template <class F>
void forNeighbours(float x, float y, const CellLists& l, const CellGrid& g, F f) {
  const int c = cellOf(g, x, y), ci = c % g.across, cj = c / g.across;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int i = ci + di, j = cj + dj;
      if (i < 0 || j < 0 || i >= g.across || j >= g.across) continue;
      const int cell = j * g.across + i;
      for (int s = l.start[size_t(cell)]; s < l.start[size_t(cell) + 1]; ++s) f(l.sorted[size_t(s)]);
    }
}
}  // namespace

Eigen::VectorXf density(const Points& x, const CellLists& l, const CellGrid& g, const Constants& k) {
  Eigen::VectorXf rho(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    float sum = 0;
    forNeighbours(x(i, 0), x(i, 1), l, g, [&](int j) {
      const float dx = x(i, 0) - x(j, 0), dy = x(i, 1) - x(j, 1);
      sum += k.mass * kernelW(std::sqrt(dx * dx + dy * dy), k.h);
    });
    rho(i) = sum;
  }
  return rho;
}

// [listing twin-pressure-term]
float pressureTerm(float pressureI, float rhoI, float pressureJ, float rhoJ) {
  return pressureI / (rhoI * rhoI) + pressureJ / (rhoJ * rhoJ);
}
// [/listing]

// [listing twin-forces]
Points accelerations(const Points& x, const Points& v, const Eigen::VectorXf& rho, const CellLists& l, const CellGrid& g,
                     const Constants& k, PressureTerm term) {
  Points a = Points::Zero(x.rows(), 2);
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const float pi = pressure(rho(i), k);
    float ax = 0, ay = 0;
    forNeighbours(x(i, 0), x(i, 1), l, g, [&](int j) {
      const float rx = x(i, 0) - x(j, 0), ry = x(i, 1) - x(j, 1), r = std::sqrt(rx * rx + ry * ry);
      if (j == i || r >= 2.0f * k.h || r <= 0.0f) return;
      const float pj = pressure(rho(j), k);
      // Monaghan's artificial viscosity, for approaching pairs only.
      const float ux = v(i, 0) - v(j, 0), uy = v(i, 1) - v(j, 1), ur = ux * rx + uy * ry;
      float viscous = 0;
      if (ur < 0) {
        const float mu = k.h * ur / (r * r + 0.01f * k.h * k.h);
        viscous = -k.alpha * k.c0 * mu / (0.5f * (rho(i) + rho(j)));
      }
      const float f = k.mass * (term(pi, rho(i), pj, rho(j)) + viscous) * kernelDW(r, k.h) / r;  // grad W_ij = W'(r) r_ij / r
      ax -= f * rx, ay -= f * ry;
    });
    ay -= k.gravity;
    wallAcceleration(x(i, 0), x(i, 1), k, &ax, &ay);
    a(i, 0) = ax, a(i, 1) = ay;
  }
  return a;
}
// [/listing]

double maxNorm(const Points& p) { return p.rows() ? std::sqrt(double(p.square().rowwise().sum().maxCoeff())) : 0.0; }

double chooseDt(double maxSpeed, double maxAcceleration, const Constants& k) {
  double dt = std::min(double(k.cfl) * k.h / (k.c0 + maxSpeed), double(k.dtMax));
  if (maxAcceleration > 0) dt = std::min(dt, 0.25 * std::sqrt(double(k.h) / maxAcceleration));
  return dt;
}

double step(State& s, const Constants& k) {
  if (s.a.rows() != s.x.rows()) s.a = Points::Zero(s.x.rows(), 2);
  const double dt = chooseDt(maxNorm(s.v), maxNorm(s.a), k);
  const CellGrid g = cellGridFor(k.h);
  const CellLists l = countingSort(s.x, g);
  s.rho = density(s.x, l, g, k);
  s.a = accelerations(s.x, s.v, s.rho, l, g, k);
  const float t = float(dt);
  for (Eigen::Index i = 0; i < s.x.rows(); ++i)
    for (int c = 0; c < 2; ++c) {
      s.v(i, c) += t * s.a(i, c);
      s.x(i, c) += t * s.v(i, c);
      if (!k.walls) continue;
      if (s.x(i, c) < 0.0f) s.x(i, c) = 0.0f, s.v(i, c) = std::max(s.v(i, c), 0.0f);
      if (s.x(i, c) > 1.0f) s.x(i, c) = 1.0f, s.v(i, c) = std::min(s.v(i, c), 0.0f);
    }
  return dt;
}

float latticeMass(float rho0, float dp, float h) {
  const int reach = int(std::ceil(2.0f * h / dp));
  float sum = 0;
  for (int j = -reach; j <= reach; ++j)
    for (int i = -reach; i <= reach; ++i) sum += kernelW(dp * std::sqrt(float(i * i + j * j)), h);
  return rho0 / sum;
}

Points latticeIn(float x0, float y0, float x1, float y1, float dp) {
  std::vector<float> xy;
  const int across = int(std::floor(1.0f / dp));
  for (int j = 0; j < across; ++j)
    for (int i = 0; i < across; ++i) {
      const float x = (float(i) + 0.5f) * dp, y = (float(j) + 0.5f) * dp;
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) xy.push_back(x), xy.push_back(y);
    }
  Points p(Eigen::Index(xy.size() / 2), 2);
  for (size_t k = 0; k < xy.size(); ++k) p.data()[k] = xy[k];
  return p;
}

}  // namespace measuring
