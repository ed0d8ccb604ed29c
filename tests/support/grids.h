// Grids a test builds or reads back: a function sampled on the cell centres, and a solver's
// velocity field split into its two components.
#pragma once

#include "cpu/grid.h"

namespace sf::test {

// f(x, y) on the cell centres of an n x n grid, x and y in domain units.
template <class F>
cpu::Grid sampled(int n, F f) {
  cpu::Grid g(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) g(j, i) = float(f((i + 0.5) / n, (j + 0.5) / n));
  return g;
}

// `sim`'s velocity (a two-channel field) read back as the chapter's `Velocity`, {u, v}.
template <class Velocity, class Solver>
Velocity velocityOf(Solver& sim) {
  const auto c = cpu::splitChannels(sim.velocity().download(), sim.width(), sim.height(), 2);
  return {c[0], c[1]};
}

}  // namespace sf::test
