// Sizes beyond what the context or the machine can hold are refused before anything is allocated
// (gl::LimitError, exit 2 in a program), with the size it would need; sizes within them are not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <string>

#include "app/errors.h"
#include "gl/field.h"
#include "gl/particles.h"
#include "support/error_message.h"
#include "support/gl_environment.h"

using sf::gl::Field;
using sf::gl::FieldSpec;
using sf::gl::LimitError;

namespace {

// The LimitError's message, "" when nothing was refused.
std::string messageOf(const std::function<void()>& make) { return sf::test::messageOf<LimitError>(make, ""); }

}  // namespace

TEST(Limits, AFieldWiderThanTheContextsTexturesIsRefusedNamingTheLimit) {
  sf::test::context();
  GLint largest = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
  ASSERT_GT(largest, 0);
  const std::string why = messageOf([&] { Field f(FieldSpec{largest + 1, 1, 1, 1, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "wide"}); });
  EXPECT_NE(why.find("'wide'"), std::string::npos) << why;
  EXPECT_NE(why.find("at most " + std::to_string(largest)), std::string::npos) << why;
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << "nothing was asked of GL";
  // At the limit itself (one row of it) the field is made.
  EXPECT_EQ(messageOf([&] { Field f(FieldSpec{largest, 1}); }), "");
}

TEST(Limits, A3DFieldDeeperThanThe3DLimitIsRefused) {
  sf::test::context();
  GLint largest = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &largest);
  ASSERT_GT(largest, 0);
  const std::string why = messageOf([&] { Field f(FieldSpec{2, 2, largest + 1, 1}); });
  EXPECT_NE(why.find("in 3D"), std::string::npos) << why;
}

TEST(Limits, MoreMemoryThanTheMachineHasIsRefusedWithTheFigure) {
  const double machine = double(::sysconf(_SC_PHYS_PAGES)) * double(::sysconf(_SC_PAGESIZE));
  ASSERT_GT(machine, 0);
  const std::string why = messageOf([&] { sf::gl::checkMemory(size_t(machine), "a test's buffers"); });
  EXPECT_NE(why.find("a test's buffers would need " + std::to_string(long(machine / (1024.0 * 1024.0))) + " MiB"), std::string::npos) << why;
  EXPECT_EQ(messageOf([&] { sf::gl::checkMemory(size_t(1) << 20, "a MiB"); }), "");
  // A particle set is checked the same way before its buffers exist.
  sf::test::context();
  const size_t particles = size_t(machine / (2 * 4 * sizeof(float))) + 1;  // position and velocity, two sides
  const std::string set = messageOf([&] { sf::gl::ParticleSet p({particles, 2, {}, "flood"}); });
  EXPECT_NE(set.find("the particle set 'flood'"), std::string::npos) << set;
}

TEST(Limits, AProgramGivesExitTwoForALimit) {
  EXPECT_EQ(sf::app::exitCodeOf([]() -> int { throw LimitError("too big"); }), sf::app::kExitUsage);
}
