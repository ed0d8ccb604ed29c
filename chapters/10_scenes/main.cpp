// Chapter 10 — scenes: one program that builds, from a scene file, exactly the solver and the
// effects it names.
//
// The scene's top-level `solver` picks the chapter whose solver runs (scenes.h lists them: gas,
// smoke, liquid, shallow_water, smoke_3d, liquid_3d); its `effects` list the units that solver
// is assembled from, each with its parameters in [params]; the rest of the scene (emitters,
// shapes, obstacles, a ground...) is that chapter's, read as its own program reads it. --describe
// shows what was built: every pass with the effect that added it, every field with the effect
// that made it, their bytes and the total.
//
//   ./course scene chapters/10_scenes/scenes/candle.toml              the same as ./course run 10 --scene ...
//   ./course run 10 --scene chapters/10_scenes/scenes/dam_break_jacobi.toml --describe
//   ./course run 10 --headless --scene chapters/10_scenes/scenes/small/island_waves.toml --steps 50 --png waves.png
#include "app/errors.h"
#include "app/session.h"
#include "scenes.h"

int main(int argc, char** argv) {
  // The solver first, from the scene (a missing or unknown one exits 2 at its line); then that
  // solver's chapter declares its parameters and runs the whole scene.
  return sf::app::exitCodeOf([&] { return sf::app::run(argc, argv, scenes::chapter(scenes::solverOf(argc, argv))); });
}
