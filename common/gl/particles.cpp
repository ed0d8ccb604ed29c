#include "gl/particles.h"

#include <stdexcept>

#include "gl/context.h"
#include "gl/field.h"

namespace sf::gl {

ParticleSet::ParticleSet(const ParticleSpec& spec) : spec_(spec) {
  if (spec.capacity < 1) throw std::invalid_argument("a particle set needs a capacity of at least one particle");
  if (spec.dimensions != 2 && spec.dimensions != 3) throw std::invalid_argument("particles have 2 or 3 dimensions");
  for (const auto& a : spec.attributes)
    if (a.components < 1 || a.components > 4 || a.name.empty() || a.name == "position" || a.name == "velocity")
      throw std::invalid_argument("particle attribute '" + a.name + "': a new name and 1 to 4 components");
  size_t floatsPerParticle = 0;
  for (int q = 0; q < quantityCount(); ++q) floatsPerParticle += size_t(components(q));
  checkMemory(2 * spec.capacity * floatsPerParticle * sizeof(float),  // two sides: the ping-pong of transform feedback
              "the particle set '" + spec.name + "' of " + std::to_string(spec.capacity) + " particles");
  for (Side& side : sides_) {
    for (int q = 0; q < quantityCount(); ++q) side.buffers.push_back(Buffer::make());
    side.vertexArray = VertexArray::make();
    glBindVertexArray(side.vertexArray.id());
    for (int q = 0; q < quantityCount(); ++q) {
      glBindBuffer(GL_ARRAY_BUFFER, side.buffers[size_t(q)].id());
      // Zero-filled, so that a quantity never uploaded reads as zero rather than as garbage.
      const std::vector<float> zeros(spec.capacity * size_t(components(q)), 0.0f);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(zeros.size() * sizeof(float)), zeros.data(), GL_DYNAMIC_DRAW);
      glVertexAttribPointer(GLuint(q), components(q), GL_FLOAT, GL_FALSE, 0, nullptr);
      glEnableVertexAttribArray(GLuint(q));
    }
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  feedback_ = TransformFeedback::make();
  // A draw needs a complete framebuffer even when nothing is rasterised, and a headless
  // (surfaceless) context has none by default: update() draws into this 1 x 1 one.
  updateColour_ = Renderbuffer::make();
  glBindRenderbuffer(GL_RENDERBUFFER, updateColour_.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, 1, 1);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  updateTarget_ = Framebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, updateTarget_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, updateColour_.id());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  checkError("ParticleSet()");
}

int ParticleSet::components(int q) const {
  if (q < 0 || q >= quantityCount()) throw std::out_of_range("no particle quantity " + std::to_string(q));
  return q < 2 ? spec_.dimensions : spec_.attributes[size_t(q - 2)].components;
}

int ParticleSet::quantity(const std::string& name) const {
  if (name == "position") return 0;
  if (name == "velocity") return 1;
  for (size_t a = 0; a < spec_.attributes.size(); ++a)
    if (spec_.attributes[a].name == name) return int(a) + 2;
  throw std::out_of_range("particle set '" + spec_.name + "' has no quantity '" + name + "'");
}

size_t ParticleSet::bytes() const {
  size_t floats = 0;
  for (int q = 0; q < quantityCount(); ++q) floats += size_t(components(q));
  return sides_[0].buffers.empty() ? 0 : 2 * spec_.capacity * floats * sizeof(float);
}

GLuint ParticleSet::buffer(int q, bool writeSide) const {
  components(q);  // range check
  return (writeSide ? write() : read()).buffers[size_t(q)].id();
}

void ParticleSet::upload(const cpu::Points& positions, const cpu::Points& velocities,
                         const std::vector<const cpu::Points*>& attributes) {
  const size_t n = size_t(positions.rows());
  if (n > spec_.capacity)
    throw std::invalid_argument("particle set '" + spec_.name + "': " + std::to_string(n) + " particles, more than its capacity " +
                                std::to_string(spec_.capacity));
  if (size_t(velocities.rows()) != n) throw std::invalid_argument("ParticleSet::upload: positions and velocities differ in count");
  if (attributes.size() > spec_.attributes.size()) throw std::invalid_argument("ParticleSet::upload: more attributes than the spec has");
  size_ = n;
  upload(0, positions);
  upload(1, velocities);
  for (int q = 2; q < quantityCount(); ++q) {
    const size_t a = size_t(q - 2);
    upload(q, a < attributes.size() && attributes[a] ? *attributes[a] : cpu::Points::Zero(Eigen::Index(n), components(q)));
  }
}

void ParticleSet::upload(int q, const cpu::Points& values) {
  if (size_t(values.rows()) != size_ || values.cols() != components(q))
    throw std::invalid_argument("ParticleSet::upload: quantity " + std::to_string(q) + " needs " + std::to_string(size_) + " x " +
                                std::to_string(components(q)) + " values, got " + std::to_string(values.rows()) + " x " +
                                std::to_string(values.cols()));
  glBindBuffer(GL_ARRAY_BUFFER, read().buffers[size_t(q)].id());
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(values.size() * sizeof(float)), values.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkError("ParticleSet::upload");
}

void ParticleSet::append(const cpu::Points& positions, const cpu::Points& velocities) {
  const size_t n = size_t(positions.rows());
  const int d = spec_.dimensions;
  if (positions.cols() != d || velocities.cols() != d || size_t(velocities.rows()) != n)
    throw std::invalid_argument("ParticleSet::append: positions and velocities must both be N x " + std::to_string(d) + ", got " +
                                std::to_string(positions.rows()) + " x " + std::to_string(positions.cols()) + " and " +
                                std::to_string(velocities.rows()) + " x " + std::to_string(velocities.cols()));
  if (n > spec_.capacity - size_)  // size_ <= capacity always: no wrap
    throw std::invalid_argument("particle set '" + spec_.name + "': appending " + std::to_string(n) + " particles to " +
                                std::to_string(size_) + " passes its capacity " + std::to_string(spec_.capacity));
  if (n == 0) return;
  // Quantity q of particle i starts at float i * components(q): the new ones start at size_.
  auto write = [&](int q, const float* values) {
    const size_t c = size_t(components(q));
    glBindBuffer(GL_ARRAY_BUFFER, read().buffers[size_t(q)].id());
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(size_ * c * sizeof(float)), GLsizeiptr(n * c * sizeof(float)), values);
  };
  write(0, positions.data());
  write(1, velocities.data());
  for (int q = 2; q < quantityCount(); ++q) {
    // An update() copies the quantities it does not write over only size_ particles, so the
    // slots past size_ may hold an older particle's values: the new ones start from zero.
    const std::vector<float> zeros(n * size_t(components(q)), 0.0f);
    write(q, zeros.data());
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkError("ParticleSet::append");
  size_ += n;
}

cpu::Points ParticleSet::download(int q) const {
  cpu::Points out(Eigen::Index(size_), components(q));
  // A compute pass's storage writes reach a read-back only after a barrier (GL 4.2 and later).
  if (const Context* c = Context::current(); c && c->info().atLeast(4, 2)) glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_ARRAY_BUFFER, read().buffers[size_t(q)].id());
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  checkError("ParticleSet::download");
  return out;
}

void ParticleSet::drawPoints() const {
  glBindVertexArray(read().vertexArray.id());
  glDrawArrays(GL_POINTS, 0, GLsizei(size_));
  glBindVertexArray(0);
}

void ParticleSet::drawQuads() const {
  glBindVertexArray(read().vertexArray.id());
  for (int q = 0; q < quantityCount(); ++q) glVertexAttribDivisor(GLuint(q), 1);  // one particle per instance
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(size_));
  for (int q = 0; q < quantityCount(); ++q) glVertexAttribDivisor(GLuint(q), 0);
  glBindVertexArray(0);
}

void ParticleSet::update(const Program& program) {
  GLint written = 0;
  glGetProgramiv(program.id(), GL_TRANSFORM_FEEDBACK_VARYINGS, &written);
  if (written < 1 || written > quantityCount())
    throw std::logic_error("ParticleSet::update: the program must capture 1 to " + std::to_string(quantityCount()) +
                           " varyings (ProgramSources::feedback), not " + std::to_string(written));
  // The quantities the program leaves alone keep their values on the other side too.
  for (int q = written; q < quantityCount(); ++q) {
    glBindBuffer(GL_COPY_READ_BUFFER, read().buffers[size_t(q)].id());
    glBindBuffer(GL_COPY_WRITE_BUFFER, write().buffers[size_t(q)].id());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, GLsizeiptr(size_ * size_t(components(q)) * sizeof(float)));
  }
  GLint framebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, updateTarget_.id());
  program.use();
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, feedback_.id());
  for (int q = 0; q < written; ++q) glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, GLuint(q), write().buffers[size_t(q)].id());
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(read().vertexArray.id());
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, GLsizei(size_));
  glEndTransformFeedback();
  glBindVertexArray(0);
  glDisable(GL_RASTERIZER_DISCARD);
  for (int q = 0; q < written; ++q) glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, GLuint(q), 0);
  glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(framebuffer));
  checkError("ParticleSet::update");
  swap();
}

void ParticleSet::bindStorage(GLuint base) const {
  for (int q = 0; q < quantityCount(); ++q) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, base + GLuint(q), read().buffers[size_t(q)].id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, base + GLuint(quantityCount() + q), write().buffers[size_t(q)].id());
  }
}

}  // namespace sf::gl
