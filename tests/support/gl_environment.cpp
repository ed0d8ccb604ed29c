#include "support/gl_environment.h"

#include <memory>

namespace sf::test {

namespace {
std::unique_ptr<gl::Context> g_context;

class GlEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { g_context = gl::Context::headless(); }
  void TearDown() override { g_context.reset(); }
};
}  // namespace

gl::Context& context() { return *g_context; }

}  // namespace sf::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  // Test discovery (--gtest_list_tests) needs no GL.
  if (!::testing::GTEST_FLAG(list_tests)) ::testing::AddGlobalTestEnvironment(new sf::test::GlEnvironment);
  return RUN_ALL_TESTS();
}
