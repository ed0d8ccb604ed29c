// What the physics tests measure a field by, written without the code under test: its moments
// (total, centre, spread) and the brush's documented bump, all in domain units on the cell
// centres ((i + 0.5) dx, (j + 0.5) dx), y up. The expected answers of the tests are built from
// these and closed forms, never from a chapter's CPU twin.
#pragma once

#include "cpu/grid.h"

namespace sf::test {

struct Moments {
  double mass = 0;        // sum of u dx^2
  double x = 0, y = 0;    // centre of mass
  double varX = 0, varY = 0;  // second central moments along x and y
};

// Summed in double, so the measurement adds nothing to the fp32 rounding of the field itself.
inline Moments moments(const cpu::Grid& u) {
  const double dx = 1.0 / double(u.cols());
  double m = 0, mx = 0, my = 0, mxx = 0, myy = 0;
  for (Eigen::Index j = 0; j < u.rows(); ++j)
    for (Eigen::Index i = 0; i < u.cols(); ++i) {
      const double w = u(j, i), x = (double(i) + 0.5) * dx, y = (double(j) + 0.5) * dx;
      m += w, mx += w * x, my += w * y, mxx += w * x * x, myy += w * y * y;
    }
  Moments r;
  r.mass = m * dx * dx;
  r.x = mx / m, r.y = my / m;
  r.varX = mxx / m - r.x * r.x, r.varY = myy / m - r.y * r.y;
  return r;
}

// The brush as its parameters document it (shaders/00_hello_grid/paint.frag, brush_radius and
// brush_amount): amount * (1 - (r/R)^2)^2 within R of its centre, zero beyond.
inline double brushBump(double r, double radius, double amount) {
  const double s = 1 - (r / radius) * (r / radius);
  return s > 0 ? amount * s * s : 0.0;
}

}  // namespace sf::test
