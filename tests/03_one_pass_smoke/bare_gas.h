// What chapter 03's tests build their solvers from: the chapter's parameters, and the bare gas
// (every effect off, as a scene's `effects = []`) with more --sets after.
#pragma once

#include <string>
#include <vector>

#include "one_pass_smoke.h"

namespace sf::test::ch03 {

inline void declareAll(sf::app::Registry& p) { one_pass_smoke::chapter().declareAll(p); }

inline std::vector<std::string> bare(std::vector<std::string> more = {}) {
  std::vector<std::string> sets;
  for (const auto& e : one_pass_smoke::effectSpecs()) sets.push_back(e.name + "=false");
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

}  // namespace sf::test::ch03
