// Chapter 08's 3D splat: chapter 04's Splatter (splatter.h) on an n^3 grid. Particles (a
// ParticleSet of dimensions 3, positions in domain units) in; the sums and the normalised grid
// out; the CPU twin and the kernel W3 (chapter 04's shape normalised over the ball, its constants
// and their sources) in splat_3d_cpu.h. Two methods, chapter 04's `method` parameter's first two:
//   rasterizer  OpenGL 4.1, the paper's splat made layered: each particle is drawn as a point
//               whose geometry shader runs once per layer of the 2 ceil(l) + 1 its support can
//               touch (instanced, gl_Layer set), a square on each, additive blending into the
//               layered framebuffer; the fragment computes W3 from its 3D distance and discards
//               outside the ball (shaders/08_going_3d/splat3d.vert/.geom/.frag)
//   atomics     OpenGL 4.3, chapter 04's atomics in 3D: an invocation a particle adds into every
//               cell of its ball, float atomics where GL_NV_shader_atomic_float, else fixed point
// Chapter 04's gather has no 3D version: method=gather is refused, and `auto` is the atomics where
// the context has compute shaders, else the rasterizer. A method the context lacks is refused
// as chapter 04 refuses it (sf::app::UsageError, the same words).
//
// Fields (n x n x n RGBA, Filter::Nearest), four channels for a velocity of three:
//   "splat"  RGBA32F sums: 0 weight sum W3, 1-3 momentum sum W3 u, W3 v, W3 w
//   "grid"   0-2 velocity u, v, w (0 where the weight is below weightGuard3d), 3 density m sum W3
// Every particle has the same mass m (the liquid's do), so the density is the weight times m and
// needs no channel of its own; chapter 04's per-particle masses (its massQuantity) would need a
// fifth sum and are not offered in 3D.
#pragma once

#include <string>
#include <vector>

#include "app/params.h"
#include "gl/field.h"
#include "gl/handle.h"
#include "gl/pass.h"
#include "gl/particles.h"
#include "gl/shader.h"
#include "splat_3d_cpu.h"
#include "splatter.h"  // chapter 04: Method, AtomicsSupport, declareSplatParameters

namespace going3d {

using splatting::AtomicsSupport;
using splatting::Method;

// How one 3D splat is done (from chapter 04's parameters, or set by a test).
struct Splat3dOptions {
  Method method = Method::Rasterizer;  // Rasterizer or Atomics
  Kernel kernel = Kernel::Exponential;
  float radius = 3;         // l, cells
  float mass = 1;           // m of every particle
  bool fixedPoint = false;  // atomics: int32 adds (else float atomics)
};

// The method chapter 04's `method` parameter names, in 3D: gather is a UsageError, auto the
// atomics where the context has compute shaders, else the rasterizer.
Method chosenMethod3d(const sf::app::Registry& params, const AtomicsSupport& atomics);
// The options chapter 04's parameters (declareSplatParameters: method, atomics, radius, kernel)
// say now, mass given by the caller; atomics=float where float atomics are missing gives fixed point.
Splat3dOptions splat3dOptions(const sf::app::Registry& params, const AtomicsSupport& atomics, float mass);

// The layers one particle's rasterizer splat covers: 2 ceil(l) + 1, centred on its own.
int splatLayers(float radius);

// What one splat by `method` reads (gl::Reads, for the pass that runs it): each particle's
// position and velocity, 6 floats (the rasterizer's vertex attributes, the atomics' storage);
// the atomics' resolve also reads each cell's four sums.
sf::gl::Reads splatReads3d(Method method);

class Splatter3d {
 public:
  Splatter3d() = default;
  // `gridPrecision`: the "grid" field's (the liquid may keep it in fp16); "splat" is always fp32.
  Splatter3d(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision gridPrecision, const AtomicsSupport& atomics);

  // Sums every particle of the read side of `particles` into "splat" (cleared first). Throws
  // sf::app::UsageError for a method the context cannot run (or the gather), std::invalid_argument
  // for particles that are not 3D.
  void accumulate(const sf::gl::ParticleSet& particles, const Splat3dOptions& options);
  // "splat" -> "grid", with the mass, kernel and radius of the last accumulate().
  void normalise();
  void splat(const sf::gl::ParticleSet& particles, const Splat3dOptions& options) {
    accumulate(particles, options);
    normalise();
  }

  sf::gl::Field& splatField() { return splat_; }
  sf::gl::Field& gridField() { return grid_; }
  const sf::gl::Field& gridField() const { return grid_; }
  Splat3d readSplat() const;  // "splat" read back
  Grid3d readGrid() const;    // "grid" read back
  int cells() const { return n_; }
  // GPU memory of what it allocated: the two fields and, once the atomics ran, their buffer.
  size_t bytes() const;
  // The programs built so far, for hot reload.
  std::vector<sf::gl::Program*> programs();

 private:
  void accumulateRasterizer(const sf::gl::ParticleSet& particles, const Splat3dOptions& o);
  void accumulateAtomics(const sf::gl::ParticleSet& particles, const Splat3dOptions& o);

  const sf::gl::ShaderLibrary* shaders_ = nullptr;
  int n_ = 0;
  AtomicsSupport atomics_;
  Splat3dOptions last_;  // what normalise() normalises with
  sf::gl::Field splat_, grid_;
  sf::gl::Buffer accumulator_;  // atomics: the sums, 4 x n^3 floats or int32s
  sf::gl::Program rasterize_, atomicFloat_, atomicFixed_, resolveFloat_, resolveFixed_, normalise_;
  int rasterizeLayers_ = 0;  // the LAYERS rasterize_ was built for (the geometry shader's invocations)
};

}  // namespace going3d
