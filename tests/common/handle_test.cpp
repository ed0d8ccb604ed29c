// GL object handles (gl/handle.h): a moved-from handle holds 0, the object lives as long as the
// handle that holds it, and a handle moved over deletes the object it held. GpuTimer (gl/pass.h)
// keeps its ring of queries in them, with the moves and destructor the compiler writes.
#include <gtest/gtest.h>

#include <type_traits>

#include "gl/handle.h"
#include "gl/pass.h"
#include "support/gl_environment.h"

using namespace sf::gl;

namespace {

// A name from glGen* is an object only once bound; glIsFramebuffer says whether it still is one.
bool isFramebuffer(GLuint id) { return glIsFramebuffer(id) == GL_TRUE; }
GLuint bound(const Framebuffer& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, f.id());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return f.id();
}

}  // namespace

TEST(Handle, AnEmptyOneHoldsNothing) {
  const Framebuffer none;
  EXPECT_EQ(none.id(), 0u);
  EXPECT_FALSE(none);
}

TEST(Handle, AMoveHandsTheObjectOverAndLeavesZero) {
  Framebuffer a = Framebuffer::make();
  const GLuint id = bound(a);
  ASSERT_NE(id, 0u);
  Framebuffer b = std::move(a);
  EXPECT_EQ(a.id(), 0u) << "the moved-from handle must hold nothing, or both would delete the object";
  EXPECT_EQ(b.id(), id);
  EXPECT_TRUE(isFramebuffer(id)) << "a move must not delete the object";
}

TEST(Handle, TheObjectIsDeletedWithItsHandle) {
  GLuint id = 0;
  {
    const Framebuffer f = Framebuffer::make();
    id = bound(f);
    ASSERT_TRUE(isFramebuffer(id));
  }
  EXPECT_FALSE(isFramebuffer(id)) << "framebuffer " << id << " outlived its handle";
}

TEST(Handle, AHandleMovedOverDeletesWhatItHeld) {
  Framebuffer kept = Framebuffer::make(), other = Framebuffer::make();
  const GLuint old = bound(kept), taken = bound(other);
  kept = std::move(other);
  EXPECT_FALSE(isFramebuffer(old)) << "the object a handle held before a move into it must be deleted";
  EXPECT_TRUE(isFramebuffer(taken));
  EXPECT_EQ(kept.id(), taken);
}

TEST(Handle, BuffersAreDeletedWithTheirHandles) {
  GLuint id = 0;
  {
    const Buffer b = Buffer::make();
    glBindBuffer(GL_ARRAY_BUFFER, b.id());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    id = b.id();
    ASSERT_TRUE(glIsBuffer(id));
  }
  EXPECT_FALSE(glIsBuffer(id)) << "buffer " << id << " outlived its handle";
}

TEST(Handle, VertexArraysAndTransformFeedbacksAreDeletedWithTheirHandles) {
  GLuint vao = 0, feedback = 0;
  {
    const VertexArray a = VertexArray::make();
    const TransformFeedback f = TransformFeedback::make();
    glBindVertexArray(a.id());
    glBindVertexArray(0);
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, f.id());
    glBindTransformFeedback(GL_TRANSFORM_FEEDBACK, 0);
    vao = a.id(), feedback = f.id();
    ASSERT_TRUE(glIsVertexArray(vao) && glIsTransformFeedback(feedback));
  }
  EXPECT_FALSE(glIsVertexArray(vao)) << "vertex array " << vao << " outlived its handle";
  EXPECT_FALSE(glIsTransformFeedback(feedback)) << "transform feedback " << feedback << " outlived its handle";
}

TEST(Handle, QueriesAreDeletedWithTheirHandles) {
  GLuint id = 0;
  {
    const Query q = Query::make();
    // A query's name becomes an object at its first glBeginQuery.
    glBeginQuery(GL_TIME_ELAPSED, q.id());
    glEndQuery(GL_TIME_ELAPSED);
    id = q.id();
    ASSERT_TRUE(glIsQuery(id));
  }
  EXPECT_FALSE(glIsQuery(id)) << "query " << id << " outlived its handle";
}

// A pass list is a vector of passes, each with its timer: growing it moves the timers, which must
// neither throw (or the vector would copy, and a timer cannot be copied) nor lose their queries.
static_assert(std::is_nothrow_move_constructible_v<GpuTimer> && std::is_nothrow_move_assignable_v<GpuTimer>);
static_assert(!std::is_copy_constructible_v<GpuTimer> && !std::is_copy_assignable_v<GpuTimer>);

TEST(Handle, AMovedGpuTimerKeepsTimingWithTheQueriesItWasGiven) {
  while (glGetError() != GL_NO_ERROR) {
  }
  GpuTimer timer;
  {
    GpuTimer first;
    first.begin();
    first.end();
    GpuTimer second = std::move(first);  // first is left with no queries
    timer = std::move(second);           // deletes timer's own queries; second is left with none
  }
  EXPECT_GE(timer.waitMs(), 0.0);
  for (int frame = 0; frame < 6; ++frame) {  // more frames than the ring has queries
    timer.begin();
    timer.end();
  }
  EXPECT_GE(timer.waitMs(), 0.0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "the timer used a query that was deleted with a timer it was moved from";
}
