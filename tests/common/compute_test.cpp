// The compute path (OpenGL 4.3): a dispatch over a field, timed like a fragment pass. Skipped,
// not failed, where the context is older: the course's core path needs only 4.1.
#include <gtest/gtest.h>

#include "gl/field.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "gl/shader.h"
#include "support/gl_environment.h"

using namespace sf::gl;

TEST(Compute, DispatchCoversEveryTexelOfA3DFieldAndIsTimed) {
  if (!sf::test::context().info().hasCompute()) GTEST_SKIP() << "OpenGL " << sf::test::context().info().version << " has no compute shaders";
  ShaderLibrary lib({sf::sourceRoot() / "tests/common/shaders"});
  Program p = Program::compute(lib, "fill_index.comp");
  Field f({9, 7, 3, 1});  // sizes that are not multiples of the 4x4 groups
  PassList passes;
  passes.add("fill", [&] {
    p.use();
    p.set("u_offset", 0.5f);
    f.bindImage(0, GL_WRITE_ONLY);
    dispatchCompute(f.width(), f.height(), f.depth(), 4, 4, 1);
  });
  passes.run();
  passes.collect(true);
  const auto texels = f.download();
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x)
        ASSERT_EQ(texels[size_t((z * 7 + y) * 9 + x)], x + 100 * y + 10000 * z + 0.5f) << x << "," << y << "," << z;
  EXPECT_GT(passes.passes()[0].ms, 0.0) << "the timer measured the dispatch";
  checkError("compute test");
}
