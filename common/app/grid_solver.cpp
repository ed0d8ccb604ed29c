#include "app/grid_solver.h"

namespace sf::app {

GridSolver::GridSolver(const Setup& setup, int cells, int depth)
    : params_(setup.params), shaders_(setup.shaders), n_(cells), depth_(depth) {}

void GridSolver::step() {
  beforeStep();
  passes_.run();
  time_ += dt();
  ++steps_;
}

std::vector<gl::Program*> GridSolver::programs() {
  std::vector<gl::Program*> all = programs_;
  for (gl::Program* p : morePrograms()) all.push_back(p);
  return all;
}

std::string GridSolver::reloadShaders() { return gl::reloadChanged(programs()); }

gl::Program& GridSolver::fullscreen(gl::Program& p, const char* fragment) {
  p = gl::Program::fullscreen(shaders_, fragment);
  return keep(p);
}

gl::Program& GridSolver::keep(gl::Program& p) {
  programs_.push_back(&p);
  return p;
}

}  // namespace sf::app
