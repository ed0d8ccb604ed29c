// The independent count of what a pass reads, for the tests of each pass's declared read budget
// (gl::Pass::reads, which --describe prints as "reads N texels a cell", "reads 8 texels a
// particle, 4 buffer values a particle").
//
// How it counts: countingLibrary() is the reference shaders/ with every shader stage's file
// rebuilt behind a prelude whose wrappers add each read to an r32ui image (the included .glsl
// files are left as they are, the prelude's macros reaching into them, except those that declare
// storage buffers, whose reads are rewritten as calls):
//   - fragment shaders: each texelFetch one texel and a filtered texture() the four of its
//     bilinear footprint (of a 3D field, the eight of its trilinear one), at the fragment's cell
//     (gl_FragCoord, and in a layered pass the layer it was drawn into, gl_Layer: a 3D field's
//     cell (i, j, k));
//   - vertex shaders (transform feedback, the splat's quads) the same at their particle,
//     gl_VertexID (one point a particle) or gl_InstanceID where a particle is one instance of a
//     strip (kInstanced below); and each attribute the shader uses, one buffer value a float, at
//     every invocation (the vertex puller fetches each active attribute for each vertex);
//   - geometry shaders: texels at gl_PrimitiveIDIn (one point a particle, whatever the number of
//     invocations: the 3D splat's layers);
//   - compute shaders: every element read from a storage buffer (not a write, nor an atomic's
//     read-modify-write, which is the splat's add) and every texelFetch of a buffer texture, at
//     the place each file's rule in read_count.cpp names: its invocation's particle
//     (gl_GlobalInvocationID.x) or cell (gl_GlobalInvocationID.xyz), or the bin or particle
//     whose element is read (the gather's scan and sum, whose loops run over what they read).
//     A compute shader without a rule fails to build, so none goes uncounted.
// A solver built from that library runs its own passes with its own uniforms, so the count is
// of what its shaders execute for each cell and particle (the branches its parameters take, the
// loops its data makes), not of what a compiler keeps. countReads runs the passes one by one and
// takes, for each, the most reads any cell and any particle made: the budget is a bound.
// The wrappers need image load/store (OpenGL 4.2) and gl_Layer in fragment shaders
// (ARB_fragment_layer_viewport, core in 4.3); llvmpipe has both; only tests use them.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/simulation.h"
#include "gl/gl.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "support/solver_fixture.h"

namespace sf::test {

// shaders/ with every shader counting its reads (see above), from a scratch root in front of it.
gl::ShaderLibrary countingLibrary();

// The counts, on image units 4 to 7: per cell over cells [0, width) x [0, height) x [0, depth) of
// any target (depth 1: a 2D grid), per particle for particles [0, particles).
class ReadCounter {
 public:
  static constexpr int kUnit = 7;  // the cells' texels, as the prelude's binding says (then 6, 5, 4)
  static constexpr int kParticlesAcross = 1024;  // particle p counts at (p % 1024, p / 1024)
  ReadCounter(int width, int height, int particles = 1 << 18, int depth = 1);
  ~ReadCounter();
  ReadCounter(const ReadCounter&) = delete;
  ReadCounter& operator=(const ReadCounter&) = delete;

  void clear();  // every count to 0, and the images bound to their units
  // The largest count of any cell or particle since clear().
  unsigned most(gl::Reads::Unit per = gl::Reads::Cell, gl::Reads::Kind of = gl::Reads::Texels) const;

 private:
  int width_, height_, depth_, particleRows_;
  std::array<GLuint, 4> textures_{};  // cell texels, cell buffer values, particle texels, particle buffer values
};

// The four counts of a budget, in ReadCounter's order.
constexpr int kReadKinds = 4;
inline int readKind(gl::Reads::Unit per, gl::Reads::Kind of) { return 2 * int(per) + int(of); }
std::string readKindName(int kind);  // "texels a cell", ...

struct PassReads {
  std::string name;
  int declared;      // gl::Pass::texelsRead(): texels a cell (-1: not declared)
  unsigned counted;  // the most texels a cell of it read, counted
  std::array<int, kReadKinds> declaredOf;      // gl::Reads::of for each kind (-1: not declared)
  std::array<unsigned, kReadKinds> countedOf;  // the most of each a cell or particle read
  long draws;  // the full-screen draws and compute dispatches it made (gl::drawCount)
};

// Runs each pass of `passes` once, in order, and counts its reads.
std::vector<PassReads> countReads(const gl::PassList& passes, ReadCounter& counter);

// One step of `sim`, built from the counting library: the reads of each of its passes (a finer
// scalar grid fits in the cells counted).
std::vector<PassReads> countStepReads(app::Simulation& sim);

// One step of a 3D `sim`, a cube of sim.width() cells a side, built from the counting library:
// the reads of each of its passes, per cell of the cube.
std::vector<PassReads> countVolumeStepReads(app::Simulation& sim);

// One step of the solver `declare` and `sets` build (on the fixture's 64^2 grid), from the
// counting library: the reads of each of its passes.
template <class Solver>
std::vector<PassReads> countSolverReads(void (*declare)(app::Registry&), const std::vector<std::string>& sets) {
  SolverFixture<Solver> f(declare, sets);
  f.shaders = countingLibrary();
  auto sim = f.make();
  return countStepReads(*sim);
}

// Every pass declares its budget, and each of its kinds is what was counted (`label` names the
// settings). A pass that drew nothing and read nothing this step (a field that nothing moved
// is not drawn again) passes: its budget is what it reads when it draws, which another step or
// scene must count.
void expectDeclaredAsCounted(const std::vector<PassReads>& reads, const std::string& label);

}  // namespace sf::test
