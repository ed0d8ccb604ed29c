// Particle sets on the GPU: positions, velocities and optional attributes of up to `capacity`
// particles, one float32 buffer per quantity, updated ping-pong like a field, uploaded from and
// read back into Eigen arrays (cpu/points.h), and drawn as points. Chapter 04 splats them onto a
// grid; the liquid, shallow-water and 3D chapters move them.
//
// Layout (what a shader sees). Quantity q is a buffer of `components(q)` floats per particle,
// tightly packed: particle i's values are floats [i * c, (i + 1) * c). Quantity 0 is the
// position, 1 the velocity (both `dimensions` components), then the attributes in the order of
// the spec. Positions are in whatever unit the chapter chooses (the course: domain units, the
// domain [0, 1] across; see the chapter's header).
//   - As vertex input (drawPoints, update): attribute location q reads quantity q of the read
//     side, as float, vec2, vec3 or vec4.
//   - As storage (bindStorage, GL 4.3): std430 `float data[]` blocks; read side quantity q at
//     binding base + q, write side at base + quantityCount() + q. (Use float arrays, not vec3[],
//     whose std430 stride is 16 bytes.)
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cpu/points.h"
#include "gl/gl.h"
#include "gl/handle.h"
#include "gl/shader.h"

namespace sf::gl {

struct ParticleQuantity {
  std::string name;    // "mass", "colour", "age"...
  int components = 1;  // 1..4
};

struct ParticleSpec {
  size_t capacity = 0;  // the most particles the set holds; its buffers are allocated for these
  int dimensions = 2;   // 2 or 3: the components of position and velocity
  std::vector<ParticleQuantity> attributes;  // optional, after position and velocity
  // What the set is called where a learner sees it (--describe, the memory list), like FieldSpec::name.
  std::string name = "particles";
};

class ParticleSet {
 public:
  ParticleSet() = default;
  explicit ParticleSet(const ParticleSpec& spec);  // throws std::invalid_argument for a bad spec

  const ParticleSpec& spec() const { return spec_; }
  size_t size() const { return size_; }  // particles in use, <= capacity
  size_t capacity() const { return spec_.capacity; }
  int dimensions() const { return spec_.dimensions; }
  int quantityCount() const { return 2 + int(spec_.attributes.size()); }
  int components(int quantity) const;
  int quantity(const std::string& name) const;  // "position", "velocity" or an attribute; throws
  size_t bytes() const;                          // GPU memory of both sides

  // Sets size() to positions.rows(): positions and velocities are N x dimensions, each
  // attribute N x its components (missing attributes are zero). Throws std::invalid_argument
  // for a wrong shape or more than capacity() particles. Writes the read side.
  void upload(const cpu::Points& positions, const cpu::Points& velocities,
              const std::vector<const cpu::Points*>& attributes = {});
  // One quantity of the read side; `values` must have size() rows.
  void upload(int quantity, const cpu::Points& values);
  // Adds N = positions.rows() particles after the size() in use, on the read side (an emitter's
  // new particles): positions and velocities N x dimensions, their attributes zero; size() += N.
  // The particles already there are not touched. Throws std::invalid_argument for a wrong shape
  // or when size() + N would pass capacity(), before writing anything: a full set stays as it is.
  void append(const cpu::Points& positions, const cpu::Points& velocities);
  // The read side of one quantity: size() x components(quantity).
  cpu::Points download(int quantity) const;
  cpu::Points positions() const { return download(0); }
  cpu::Points velocities() const { return download(1); }

  // Draws the particles of the read side as GL_POINTS with the program in use into the bound
  // framebuffer: attribute location q reads quantity q.
  void drawPoints() const;
  // Draws each particle of the read side as a quad, a 4-vertex GL_TRIANGLE_STRIP instanced once
  // per particle: attribute location q reads quantity q of the instance's particle, gl_VertexID
  // (0..3: (-,-), (+,-), (-,+), (+,+)) says which corner the vertex shader is placing. A particle
  // splat without a geometry shader, which some GL implementations run slowly.
  void drawQuads() const;

  // The OpenGL 4.1 update (transform feedback): `program`'s vertex shader runs once per
  // particle, reading the read side as drawPoints() gives it and writing its feedback varyings
  // (ProgramSources::feedback) into the write side, the k-th varying into quantity k; the
  // quantities it does not write are copied over unchanged. Nothing is rasterised. Then swap().
  void update(const Program& program);

  // OpenGL 4.3: binds both sides as shader storage buffers (see the layout above), for a
  // compute pass that reads one side and writes the other (then call swap()), or that reads
  // the read side only (a splat).
  void bindStorage(GLuint base) const;

  GLuint buffer(int quantity, bool writeSide = false) const;
  void swap() { flipped_ = !flipped_; }

 private:
  struct Side {
    std::vector<Buffer> buffers;  // one per quantity
    VertexArray vertexArray;      // its buffers as vertex attributes
  };
  const Side& read() const { return sides_[flipped_ ? 1 : 0]; }
  const Side& write() const { return sides_[flipped_ ? 0 : 1]; }

  ParticleSpec spec_;
  size_t size_ = 0;
  Side sides_[2];
  bool flipped_ = false;
  TransformFeedback feedback_;  // the transform feedback object of update()
  Renderbuffer updateColour_;   // the 1 x 1 framebuffer update() draws into, and its colour
  Framebuffer updateTarget_;
};

}  // namespace sf::gl
