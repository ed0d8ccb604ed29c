// Per-particle quantities on the CPU: one row per particle, one column per component.
//
// Row-major, so the memory is x0 y0 x1 y1 ...: the order of a GPU particle buffer
// (gl/particles.h) and of an [N, 2] .npy, so uploads, read-backs and dumps need no reshuffling.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>

#include "cpu/grid.h"

namespace sf::cpu {

using Points = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A particle array as it is dumped: shape [N, components], axes "particle,component"
// (component 0 is x, 1 is y, 2 is z).
inline NamedArray namedPoints(std::string name, const Points& p) {
  return {std::move(name), {size_t(p.rows()), size_t(p.cols())}, std::vector<float>(p.data(), p.data() + p.size()),
          "particle,component"};
}

}  // namespace sf::cpu
