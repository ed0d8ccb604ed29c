// The independent count of the texels a pass reads per cell, for the tests of each pass's
// declared read budget (gl::Pass::reads, which --describe prints as "reads N texels a cell").
//
// How it counts: countingLibrary() is the reference shaders/ with every fragment shader rebuilt
// behind a prelude (lib/ is left as it is) that replaces texelFetch and texture by wrappers: each
// call adds to an r32ui image at the fragment's cell, a texelFetch one texel, a filtered
// texture() the four of its bilinear footprint. A solver built from that library runs its own
// passes with its own uniforms, so the count is of what its shaders execute for each cell (the
// branches its parameters take), not of what a compiler keeps. countReads runs the passes one
// by one and takes, for each, the most reads any cell of its target made: the budget is a bound.
// The wrappers need image load/store (OpenGL 4.2, llvmpipe has it); only tests use them.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gl/gl.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "support/solver_fixture.h"

namespace sf::test {

// shaders/ with every .frag counting its reads (see above), from a scratch root in front of it.
gl::ShaderLibrary countingLibrary();

// The counts per cell, on image unit kUnit, covering cells [0, width) x [0, height) of any target.
class ReadCounter {
 public:
  static constexpr int kUnit = 7;  // as the prelude's binding says
  ReadCounter(int width, int height);
  ~ReadCounter();
  ReadCounter(const ReadCounter&) = delete;
  ReadCounter& operator=(const ReadCounter&) = delete;

  void clear();           // every count to 0, and the image bound to kUnit
  unsigned most() const;  // the largest count of any cell since clear()

 private:
  int width_, height_;
  GLuint texture_ = 0;
};

struct PassReads {
  std::string name;
  int declared;      // gl::Pass::texelsRead() (-1: not declared)
  unsigned counted;  // the most texels a cell of it read, counted
};

// Runs each pass of `passes` once, in order, and counts its reads.
std::vector<PassReads> countReads(const gl::PassList& passes, ReadCounter& counter);

// One step of the solver `declare` and `sets` build (on the fixture's 64^2 grid), from the
// counting library: the reads of each of its passes.
template <class Solver>
std::vector<PassReads> countSolverReads(void (*declare)(app::Registry&), const std::vector<std::string>& sets) {
  SolverFixture<Solver> f(declare, sets);
  f.shaders = countingLibrary();
  auto sim = f.make();
  ReadCounter counter(4 * sim->width(), 4 * sim->height());  // a finer scalar grid fits too
  return countReads(sim->passes(), counter);
}

// Every pass declares its budget, and it is what was counted (`label` names the settings).
void expectDeclaredAsCounted(const std::vector<PassReads>& reads, const std::string& label);

}  // namespace sf::test
