// What every grid solver of the course has in common, said once: a square grid of n cells across
// the unit domain (a cube of n^3 cells for a 3D solver, chapter 08), the pass list a step runs, the programs hot reload recompiles, the simulated
// time and the step's dt. A chapter's solver derives from GridSolver and declares only what is its
// own: how it is built, its step (Step, app/effects.h), its picture, its read-backs and its stats.
#pragma once

#include <vector>

#include "app/simulation.h"

namespace sf::app {

class GridSolver : public Simulation {
 public:
  // Runs beforeStep(), then the pass list, then advances time by dt().
  void step() override;
  double dt() const override { return stepDt_; }
  double dx() const final { return 1.0 / n_; }
  int width() const final { return n_; }
  int height() const final { return n_; }
  int depth() const final { return depth_; }
  gl::PassList& passes() final { return passes_; }
  // Recompiles the kept programs and morePrograms() whose files changed.
  std::string reloadShaders() final;
  // Every program hot reload recompiles: the kept ones, then morePrograms() (a solver that runs
  // another's passes, chapter 03's split, reloads that one's programs with its own).
  std::vector<gl::Program*> programs();

  double time() const { return time_; }  // simulated seconds since the start
  long steps() const { return steps_; }  // steps taken

 protected:
  // `cells`: the grid's cells across (and up); `depth`: along z (n for a 3D solver's cube).
  GridSolver(const Setup& setup, int cells, int depth = 1);

  // Makes `p` the full-screen program of `fragment` (relative to shaders/) and keeps it for hot
  // reload; returns it.
  gl::Program& fullscreen(gl::Program& p, const char* fragment);
  // Keeps a program made otherwise (a particle pass) for hot reload.
  gl::Program& keep(gl::Program& p);
  // Programs the solver does not own itself (a Splatter's, its effects'), reloaded with its own.
  virtual std::vector<gl::Program*> morePrograms() { return {}; }
  // What a step does before its passes run (choose dt, switch a method live); nothing by default.
  virtual void beforeStep() {}

  const Registry& params_;
  const gl::ShaderLibrary& shaders_;
  const int n_;
  const int depth_;
  double time_ = 0;
  double stepDt_ = 0;
  long steps_ = 0;
  gl::PassList passes_;

 private:
  std::vector<gl::Program*> programs_;
};

}  // namespace sf::app
