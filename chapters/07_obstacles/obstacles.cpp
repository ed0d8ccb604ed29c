#include "obstacles.h"

#include <stdexcept>

// Placeholders until the solvers' part lands (so that the targets link).
namespace obstacles {
Fluid fluidOf(int, char**) { return Fluid::Smoke; }
sf::app::Chapter chapter(Fluid) { throw std::logic_error("chapter 07: not built yet"); }
}  // namespace obstacles
