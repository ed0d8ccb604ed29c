#include "going_3d.h"

#include <cstring>

#include "gl/paths.h"
#include "smoke_3d.h"

namespace going3d {

namespace {
const char* kDefaultScene = "chapters/08_going_3d/scenes/smoke_64.toml";
const char* kSmallScene = "chapters/08_going_3d/scenes/smoke_small.toml";
}  // namespace

Fluid fluidOf(int argc, char** argv) {
  // Only "smoke" runs for now: the scene's `fluid` is checked when the solver reads it
  // (readEmitters), so that a wrong value fails at its line. The liquid adds its case here.
  (void)argc, (void)argv;
  return Fluid::Smoke;
}

sf::app::Chapter chapter(Fluid fluid) {
  sf::app::Chapter c;
  c.id = "08_going_3d";
  c.defaultScene = kDefaultScene;
  c.smallScene = kSmallScene;
  if (fluid == Fluid::Smoke) {
    c.title = "going 3D: chapter 03's one-pass smoke on a cube of cells, with passive particles";
    c.declare = declareParameters;
    c.create = makeSmoke3D;
    c.sceneSections = {"emitter"};
    c.effects = effectSpecs();
  }
  c.sceneSections.push_back("fluid");
  return c;
}

}  // namespace going3d
