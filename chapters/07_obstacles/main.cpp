// Chapter 07 — obstacles from signed distance functions.
//
// (The core helper writes this page's comment: what the chapter adds, and three example runs.)
#include "app/session.h"
#include "obstacles.h"

int main(int argc, char** argv) {
  // The scene says which fluid flows past its obstacles (fluid = "smoke" or "liquid"): that
  // fluid's chapter brings its parameters and solver, chapter 07 the obstacles.
  return sf::app::run(argc, argv, obstacles::chapter(obstacles::fluidOf(argc, argv)));
}
