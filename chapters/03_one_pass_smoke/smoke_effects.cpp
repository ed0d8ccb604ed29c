// PLACEHOLDER (the effects helper replaces this file): the list of chapter 03's effects, so that
// the solver, the framework and the tests can be written against it while the effects are built.
#include "smoke_effects.h"

#include <stdexcept>

namespace one_pass_smoke {

std::vector<sf::app::EffectSpec> effectSpecs() {
  return {
      {"smoke", "soot density on the smoke grid, advected by the flow (one pass a step)", {}, true, nullptr},
      {"temperature", "heat above ambient on the smoke grid, advected and cooling (one pass a step)", {}, true, nullptr},
      {"buoyancy", "hot gas rises, soot weighs it down (one force pass)", {"smoke", "temperature"}, true, nullptr},
      {"vorticity", "vorticity confinement puts back the swirls the grid smears (a curl pass and a force pass)", {}, true, nullptr},
      {"fire", "fuel burning into heat and soot (a fuel field, its transport and a combustion pass)", {"smoke", "temperature"}, false, nullptr},
  };
}

std::unique_ptr<GasEffect> makeEffect(const std::string& name, Host&) {
  throw std::logic_error("effect '" + name + "' is not built yet (placeholder smoke_effects.cpp)");
}

}  // namespace one_pass_smoke
