#include "cpu/diagnostics.h"

#include <algorithm>
#include <cmath>

namespace sf::cpu {

double mass(const Grid& density, double dx) { return density.cast<double>().sum() * dx * dx; }

double maxSpeed(const Grid& u, const Grid& v) {
  return u.size() ? std::sqrt((u.square() + v.square()).cast<double>().maxCoeff()) : 0.0;
}

double kineticEnergy(const Grid& u, const Grid& v, const Grid* density, double dx) {
  Eigen::ArrayXXd e = 0.5 * (u.square() + v.square()).cast<double>();
  if (density) e *= density->cast<double>();
  return e.sum() * dx * dx;
}

double divergenceL2(const Grid& u, const Grid& v, double dx) {
  const Eigen::Index ny = u.rows(), nx = u.cols();
  double sum = 0;
  for (Eigen::Index j = 0; j < ny; ++j)
    for (Eigen::Index i = 0; i < nx; ++i) {
      const auto ie = std::min(i + 1, nx - 1), iw = std::max<Eigen::Index>(i - 1, 0);
      const auto jn = std::min(j + 1, ny - 1), js = std::max<Eigen::Index>(j - 1, 0);
      const double div = (u(j, ie) - u(j, iw) + v(jn, i) - v(js, i)) / (2 * dx);
      sum += div * div;
    }
  return std::sqrt(sum * dx * dx);
}

long nanCount(const Grid& g) { return long((!g.isFinite()).count()); }

Diagnostics diagnose(const Grid& density, const Grid* u, const Grid* v, double dx) {
  Diagnostics d;
  d.mass = mass(density, dx);
  d.nan_count = nanCount(density);
  if (u && v) {
    d.max_speed = maxSpeed(*u, *v);
    d.kinetic_energy = kineticEnergy(*u, *v, &density, dx);
    d.divergence_l2 = divergenceL2(*u, *v, dx);
    d.nan_count += nanCount(*u) + nanCount(*v);
  }
  return d;
}

}  // namespace sf::cpu
