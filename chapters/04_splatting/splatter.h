// The splat as a part other solvers hold: particles in, the "splat" sums and the normalised
// "grid" out, by any of the three methods (Method; book/04-splatting.md says how each works). Chapter 04's Splatting runs one; chapter
// 05's liquid runs one each step on its own particles. Everything the methods need (the atomics
// SSBO, the gather's bins, their programs) is made the first time that method runs, so a run
// that never switches to atomics never allocates their buffer.
//
// Fields (both n x n RGBA at `precision`, Filter::Nearest), as splatting.h names them:
//   "splat"  the sums: 0 weight sum W, 1 and 2 momentum sum W u and sum W v, 3 density sum m W
//            (m = mass, or mass times the particle's own value: SplatOptions::massQuantity)
//   "grid"   0 density, 1 u, 2 v, 3 weight; u = v = 0 where the weight is below kWeightGuard
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "app/params.h"
#include "app/scene.h"
#include "gl/context.h"
#include "gl/field.h"
#include "gl/handle.h"
#include "gl/particles.h"
#include "gl/pass.h"
#include "gl/shader.h"
#include "splatting_cpu.h"

namespace splatting {

// In the order of the `method` parameter's choices (moved here from splatting.h, which includes this).
enum class Method { Rasterizer, Atomics, Gather };
const char* name(Method m);

// What the context offers the atomics method.
struct AtomicsSupport {
  bool compute = false;      // OpenGL 4.3 compute shaders and SSBOs (else: no atomics or gather method)
  bool floatAdd = false;     // GL_NV_shader_atomic_float (else: fixed point)
  std::string why;           // when !compute: the message the program gives
};
AtomicsSupport atomicsSupport(const sf::gl::ContextInfo& info);

// The splat methods a liquid's benchmark times on this context, each with the `--set`s that
// choose it: both rasterizer quads, float atomics where the context has them, fixed point where
// it lacks them (and beside them in a full run, not a quick one), and the gather. Chapters 05 and
// 06 time one row each.
struct MethodSettings {
  std::string name;               // the benchmark's `method` column
  std::vector<std::string> sets;  // its parameters, "name=value"
};
std::vector<MethodSettings> benchmarkMethods(const AtomicsSupport& atomics, bool quick);

// The splat's own parameters, declared once for chapter 04 and for every chapter that splats:
// method, quads, atomics, radius, kernel, particles_per_cell (as splatting.h lists them).
// Chapter 04 starts on the paper's rasterizer; the chapters after it on `auto`.
void declareSplatParameters(sf::app::Registry& params, const std::string& defaultMethod = "rasterizer");
// The method the `method` parameter names; `auto` is the gather where the context has compute
// shaders (the fastest on llvmpipe: ./course bench 04, which also says so on a GPU), else the rasterizer.
Method chosenMethod(const sf::app::Registry& params, const AtomicsSupport& atomics);
// How a status line names the method running: "gather", or "gather (auto)" where auto chose it.
std::string methodLabel(const sf::app::Registry& params, Method running);

// How one splat is done (from those parameters, or set by a test).
struct SplatOptions {
  Method method = Method::Rasterizer;
  Kernel kernel = Kernel::Exponential;
  float radius = 3;         // l, cells
  float mass = 1;           // m of every particle
  // -1: every particle has mass m. Else the ParticleSet quantity (1 component) whose value
  // multiplies m for each particle (chapter 06: its height h_p). Only the density changes: the
  // weight and momentum stay sums of W, so the velocity is still the kernel-weighted mean.
  int massQuantity = -1;
  bool fixedPoint = false;  // atomics: int32 adds (else float atomics)
  bool geometryQuads = false;  // rasterizer: quads made by the geometry shader (else instanced strips)
};
// The options the parameters say now (mass passed in: each chapter says what its mass is;
// massQuantity -1, a chapter with per-particle masses sets it); an atomics=float choice where
// float atomics are missing gives fixed point (the caller's notice).
SplatOptions splatOptions(const sf::app::Registry& params, const AtomicsSupport& atomics, float mass);

// One stage of the gather: "sort" (the counting sort into bins, four passes) or "sum" (each
// cell's bins summed into "splat"). Each binds what it reads, so either may run again alone.
struct GatherStage {
  std::string name;
  std::function<void()> run;
};

class Splatter {
 public:
  Splatter() = default;
  Splatter(const sf::gl::ShaderLibrary& shaders, int n, sf::gl::Precision precision, const AtomicsSupport& atomics);

  // Sums every particle of the read side of `particles` into "splat" (cleared first). Throws
  // sf::app::UsageError for a method the context cannot run, std::invalid_argument for a
  // massQuantity that is not a 1-component quantity of `particles`.
  void accumulate(const sf::gl::ParticleSet& particles, const SplatOptions& options);
  // "splat" -> "grid".
  void normalise();
  // Both, the one call a solver's "splat" + "normalise" passes make when timed together.
  void splat(const sf::gl::ParticleSet& particles, const SplatOptions& options) {
    accumulate(particles, options);
    normalise();
  }

  // The gather's stages for these particles and options, set up (programs built, buffers
  // sized) and in order: accumulate() runs them one after the other; the benchmark times each.
  std::vector<GatherStage> gatherStages(const sf::gl::ParticleSet& particles, const SplatOptions& options);

  sf::gl::Field& splatField() { return splat_; }
  sf::gl::Field& gridField() { return grid_; }
  const sf::gl::Field& gridField() const { return grid_; }
  Splat readSplat() const;     // "splat" read back
  GridState readGrid() const;  // "grid" read back
  int cells() const { return n_; }
  // GPU memory of what it allocated: the two fields, the atomics SSBO and the gather's buffers.
  size_t bytes() const;
  // The programs built so far, for hot reload.
  std::vector<sf::gl::Program*> programs();

  // The read budget of accumulate() by the options `options` gives when asked (the method and
  // its switches as they stand), for the pass that runs it (gl::Reads; counted in
  // tests/04_splatting/read_count_test.cpp). A particle's buffer values: its position, velocity
  // and mass factor (where it has one), for each vertex of the rasterizer's instanced strip (4)
  // or once; the atomics' resolve reads a cell's three or four sums; the gather's sort reads a
  // particle's own values and its bin's run (as many as its bin's crowd, crowdedBin), the scan
  // a bin's count twice (the run's total, then its offsets), and the sum, whose invocations each
  // search the bins within reach of two cells, a record texel (and a mass factor) of every
  // particle from each invocation reaching its bin, and each row's start and end offset.
  sf::gl::Reads reads(std::function<SplatOptions()> options) const;
  // The most particles in one bin at the gather's last sort (0 before any).
  int crowdedBin() const;

 private:
  void accumulateRasterizer(const sf::gl::ParticleSet& particles, const SplatOptions& o);
  void accumulateAtomics(const sf::gl::ParticleSet& particles, const SplatOptions& o);
  void accumulateGather(const sf::gl::ParticleSet& particles, const SplatOptions& o);

  const sf::gl::ShaderLibrary* shaders_ = nullptr;
  int n_ = 0;
  bool compute_ = false;  // the context runs the atomics and gather methods
  bool floatAdd_ = false; // and float atomics (else only fixed point)
  std::string noCompute_; // why not, when it does not
  sf::gl::Field splat_, grid_;
  sf::gl::Buffer accumulator_;                  // atomics: the sums, 4 x n x n
  // gather: counts, offsets, bins, sorted indices, records (x, y, u, v), sorted mass factors;
  // the offsets, records and mass factors also as buffer textures, for the sum.
  std::array<sf::gl::Buffer, 6> gatherBuffers_;
  std::array<size_t, 6> gatherBytes_{};  // their sizes
  std::array<sf::gl::Texture, 3> gatherTextures_;
  sf::gl::Program rasterize_, rasterizeGeometry_, atomicFloat_, atomicFixed_, resolveFloat_, resolveFixed_, normalise_;
  sf::gl::Program gatherCount_, gatherScan_, gatherScatter_, gatherOrder_, gatherSum_;
  // The massQuantity each program that reads the masses was built for (a define of its
  // shaders): rasterize_, rasterizeGeometry_, the float atomics (+ resolve), the fixed ones, the
  // gather's passes. Another value rebuilds that program. The gather's sum is also built for
  // one kernel (gatherKernel_).
  int builtFor_[5] = {-1, -1, -1, -1, -1};
  Kernel gatherKernel_ = Kernel::Exponential;
};

// Particles for the scene's [[shape]]s (chapter 01's shapes): `perCell` in every cell of the
// n x n grid whose jittered position is inside a shape (seedParticles). A shape reaching outside
// the unit square fails at its line; more than `limit` particles is a UsageError naming the
// count, the per-cell number and the resolution. `alsoAllowed`: keys the caller reads on the
// shapes itself (advection::readShapes).
Points seedSceneParticles(const sf::app::Scene& scene, int n, int perCell, std::uint64_t seed, size_t limit,
                          const std::vector<std::string>& alsoAllowed = {});

}  // namespace splatting
