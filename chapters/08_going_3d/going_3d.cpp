#include "going_3d.h"

#include <cstring>
#include <string>

#include "app/scene.h"
#include "gl/paths.h"
#include "liquid_3d.h"
#include "smoke_3d.h"

namespace going3d {

namespace {
const char* kDefaultScene = "chapters/08_going_3d/scenes/smoke_64.toml";
const char* kSmallScene = "chapters/08_going_3d/scenes/smoke_small.toml";
const char* kLiquidScene = "chapters/08_going_3d/scenes/liquid_96.toml";
const char* kLiquidSmallScene = "chapters/08_going_3d/scenes/liquid_small.toml";
}  // namespace

Fluid fluidOf(int argc, char** argv) {
  std::string file;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--scene") == 0 && a + 1 < argc) file = argv[a + 1];
    else if (std::strncmp(argv[a], "--scene=", 8) == 0) file = argv[a] + 8;
  }
  if (file.empty()) return Fluid::Smoke;
  try {
    const sf::app::Scene scene = sf::app::Scene::load(file);
    const toml::node* fluid = scene.table().get("fluid");
    return fluid && fluid->value_or(std::string()) == "liquid" ? Fluid::Liquid : Fluid::Smoke;
  } catch (const std::exception&) {
    return Fluid::Smoke;  // run() loads the scene again and reports its error
  }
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
  } else {
    c.title = "going 3D: chapter 05's PIC/FLIP liquid on a cube of cells, with a terrain and a stone";
    c.declare = declareLiquidParameters;
    c.create = makeLiquid3D;
    c.sceneSections = {"liquid", "emitter", "terrain", "stone"};
    c.effects = liquidEffectSpecs();
    c.defaultScene = kLiquidScene;
    c.smallScene = kLiquidSmallScene;
  }
  c.sceneSections.push_back("fluid");
  return c;
}

}  // namespace going3d
