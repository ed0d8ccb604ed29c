// One GL object's name, owned: made by make(), deleted when its owner goes, handed over by a move
// (the moved-from handle holds 0), never copied. A class that holds its GL objects in these keeps
// `= default` moves and destructor instead of writing them out member by member.
//   Framebuffer fbo = Framebuffer::make();  glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
#pragma once

#include <utility>

#include "gl/gl.h"

namespace sf::gl {

template <class Kind>
class Handle {
 public:
  Handle() = default;  // holds no object: id() is 0
  static Handle make() {
    Handle h;
    Kind::make(h.id_);
    return h;
  }
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {  // deletes the object now (nothing when it holds none)
    if (id_) Kind::remove(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

// How each kind of object is made and deleted.
struct FramebufferKind {
  static void make(GLuint& id) { glGenFramebuffers(1, &id); }
  static void remove(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct BufferKind {
  static void make(GLuint& id) { glGenBuffers(1, &id); }
  static void remove(GLuint id) { glDeleteBuffers(1, &id); }
};
struct RenderbufferKind {
  static void make(GLuint& id) { glGenRenderbuffers(1, &id); }
  static void remove(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct TextureKind {
  static void make(GLuint& id) { glGenTextures(1, &id); }
  static void remove(GLuint id) { glDeleteTextures(1, &id); }
};

struct VertexArrayKind {
  static void make(GLuint& id) { glGenVertexArrays(1, &id); }
  static void remove(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct TransformFeedbackKind {
  static void make(GLuint& id) { glGenTransformFeedbacks(1, &id); }
  static void remove(GLuint id) { glDeleteTransformFeedbacks(1, &id); }
};
// A query object (GL_TIME_ELAPSED and the like): a name until its first glBeginQuery.
struct QueryKind {
  static void make(GLuint& id) { glGenQueries(1, &id); }
  static void remove(GLuint id) { glDeleteQueries(1, &id); }
};

using Framebuffer = Handle<FramebufferKind>;
using Buffer = Handle<BufferKind>;
using Renderbuffer = Handle<RenderbufferKind>;
using Texture = Handle<TextureKind>;
using VertexArray = Handle<VertexArrayKind>;
using TransformFeedback = Handle<TransformFeedbackKind>;
using Query = Handle<QueryKind>;

}  // namespace sf::gl
