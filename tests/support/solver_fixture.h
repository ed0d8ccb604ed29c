// A chapter's solver built as its program builds it: the chapter's parameters at their
// defaults (on a 64^2 grid, small enough for tests), changed by "name=value" strings.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/simulation.h"
#include "support/gl_environment.h"

namespace sf::test {

template <class Solver>
struct SolverFixture {
  app::Registry params;
  app::Scene scene;
  gl::ShaderLibrary shaders = gl::ShaderLibrary::reference();

  SolverFixture(void (*declare)(app::Registry&), const std::vector<std::string>& sets) {
    declare(params);
    params.assign("resolution=64");
    for (const auto& s : sets) params.assign(s);
  }
  std::unique_ptr<Solver> make(std::uint64_t seed = 1) {
    return std::make_unique<Solver>(app::Setup{params, shaders, scene, seed, context().info()});
  }
};

}  // namespace sf::test
