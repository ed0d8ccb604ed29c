// Particle sets (gl/particles.h): what goes up comes back, an update writes the other side and
// swaps, the quantities an update leaves alone survive it, points land where their positions
// say, and a compute pass sees the storage layout the header states.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "gl/field.h"
#include "gl/particles.h"
#include "gl/pass.h"
#include "gl/paths.h"
#include "support/gl_environment.h"

using namespace sf::gl;
using sf::cpu::Points;

namespace {

ShaderLibrary testShaders() { return ShaderLibrary({sf::sourceRoot() / "tests/common/shaders"}); }

// A program of the test shaders: particles_points.frag after `vertex`.
Program drawingProgram(const std::string& vertex) {
  ProgramSources src;
  src.vertex = vertex;
  src.fragment = "particles_points.frag";
  return Program(testShaders(), src);
}

// Runs `draw` with `program` into `target`, what lands on a pixel added up (blending one to
// one), and reads the target back.
std::vector<float> drawAdding(Field& target, Program& program, const std::function<void()>& draw) {
  target.bindAsTarget();
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  program.use();
  draw();
  glDisable(GL_BLEND);
  return target.download();
}

Points randomPoints(int n, int components, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Points p(n, components);
  for (Eigen::Index k = 0; k < p.size(); ++k) p.data()[k] = u(rng);
  return p;
}

}  // namespace

TEST(Particles, UploadThenDownloadGivesTheSameValuesForEveryQuantity) {
  sf::test::context();
  ParticleSet set({100, 2, {{"mass", 1}, {"colour", 3}}, "test"});
  const Points x = randomPoints(37, 2, 1), u = randomPoints(37, 2, 2), m = randomPoints(37, 1, 3);
  set.upload(x, u, {&m});  // "colour" not given: zero
  EXPECT_EQ(set.size(), 37u);
  EXPECT_EQ(set.quantityCount(), 4);
  EXPECT_EQ(set.quantity("colour"), 3);
  EXPECT_EQ(set.components(set.quantity("colour")), 3);
  // Float32 in and float32 out, through no arithmetic: bit for bit.
  EXPECT_TRUE((set.positions() == x).all());
  EXPECT_TRUE((set.velocities() == u).all());
  EXPECT_TRUE((set.download(set.quantity("mass")) == m).all());
  EXPECT_TRUE((set.download(set.quantity("colour")) == 0.0f).all());
  EXPECT_EQ(set.bytes(), 2u * 100u * (2 + 2 + 1 + 3) * sizeof(float));
  // Rows are particles, columns components: the memory is x0 y0 x1 y1 ...
  EXPECT_EQ(set.positions().data()[2], x(1, 0));
}

TEST(Particles, RefusesMoreThanItsCapacityAndWrongShapes) {
  sf::test::context();
  ParticleSet set({10, 2, {}, "test"});
  EXPECT_THROW(set.upload(randomPoints(11, 2, 1), randomPoints(11, 2, 2)), std::invalid_argument);
  EXPECT_THROW(set.upload(randomPoints(5, 2, 1), randomPoints(4, 2, 2)), std::invalid_argument);
  EXPECT_THROW(set.upload(randomPoints(5, 3, 1), randomPoints(5, 3, 2)), std::invalid_argument);
  EXPECT_THROW(set.quantity("mass"), std::out_of_range);
  EXPECT_THROW(ParticleSet({0, 2, {}, "empty"}), std::invalid_argument);
  EXPECT_THROW(ParticleSet({4, 2, {{"velocity", 2}}, "clash"}), std::invalid_argument);
  set.upload(randomPoints(10, 2, 1), randomPoints(10, 2, 2));  // exactly the capacity is fine
  EXPECT_EQ(set.size(), 10u);
}

TEST(Particles, UpdateWritesTheOtherSideSwapsAndKeepsWhatItDoesNotWrite) {
  sf::test::context();
  ProgramSources src;
  src.vertex = "particles_step.vert";
  src.feedback = {"newPosition", "newVelocity"};
  Program step(testShaders(), src);
  ParticleSet set({64, 2, {{"mass", 1}}, "test"});
  const Points x = randomPoints(50, 2, 4), u = randomPoints(50, 2, 5), m = randomPoints(50, 1, 6);
  set.upload(x, u, {&m});
  const GLuint before = set.buffer(0);
  step.use();
  step.set("u_dt", 0.25f);
  set.update(step);
  EXPECT_TRUE((set.download(2) == m).all()) << "the mass, which the update does not write, is on the other side too";
  set.update(step);  // back on the first side
  EXPECT_EQ(set.buffer(0), before) << "two updates bring the read side back";
  const Points x2 = set.positions(), u2 = set.velocities();
  for (int p = 0; p < 50; ++p) {
    // x + dt u, then + dt u turned a quarter: (x - dt v, y + dt u); the velocity turned half: -u.
    // Two float multiply-adds each: within 1e-6 of values below 2.
    EXPECT_NEAR(x2(p, 0), x(p, 0) + 0.25f * u(p, 0) - 0.25f * u(p, 1), 1e-6f) << p;
    EXPECT_NEAR(x2(p, 1), x(p, 1) + 0.25f * u(p, 1) + 0.25f * u(p, 0), 1e-6f) << p;
    EXPECT_EQ(u2(p, 0), -u(p, 0)) << p;
    EXPECT_EQ(u2(p, 1), -u(p, 1)) << p;
  }
  EXPECT_TRUE((set.download(2) == m).all()) << "and still after the second update";
  set.update(step);
  EXPECT_NE(set.buffer(0), before);
  checkError("particle update test");
}

TEST(Particles, DrawPointsPutsEachParticleOnThePixelOfItsPosition) {
  sf::test::context();
  Program points = drawingProgram("particles_points.vert");
  const int n = 16;
  // Three particles on pixel (3, 5) with weights 1, 2 and 4, one on (12, 0) with weight 8, and
  // one outside the target, which must be clipped.
  Points x(5, 2), u = Points::Zero(5, 2), w(5, 1);
  x << 3.5f / n, 5.5f / n, 3.2f / n, 5.7f / n, 3.9f / n, 5.1f / n, 12.5f / n, 0.5f / n, 1.5f, 0.5f;
  w << 1, 2, 4, 8, 16;
  ParticleSet set({8, 2, {{"weight", 1}}, "test"});
  set.upload(x, u, {&w});
  Field target({n, n, 1, 2});
  const auto texels = drawAdding(target, points, [&] { set.drawPoints(); });
  float total = 0, hits = 0;
  for (size_t k = 0; k < texels.size(); k += 2) total += texels[k], hits += texels[k + 1];
  EXPECT_EQ(texels[(5 * n + 3) * 2], 7.0f);
  EXPECT_EQ(texels[(5 * n + 3) * 2 + 1], 3.0f) << "three points on that pixel";
  EXPECT_EQ(texels[(0 * n + 12) * 2], 8.0f);
  EXPECT_EQ(total, 15.0f) << "the point outside the target drew nothing";
  EXPECT_EQ(hits, 4.0f);
  checkError("particle draw test");
}

TEST(Particles, DrawQuadsGivesEachParticleItsInstanceAndFourCorners) {
  sf::test::context();
  Program quads = drawingProgram("particles_quads.vert");
  const int n = 16;
  // Two particles, each a 3 x 3 pixel square around its pixel; the second one's weight 2.
  Points x(2, 2), u = Points::Zero(2, 2), w(2, 1);
  x << 4.5f / n, 4.5f / n, 10.5f / n, 7.5f / n;
  w << 1, 2;
  ParticleSet set({4, 2, {{"weight", 1}}, "test"});
  set.upload(x, u, {&w});
  Field target({n, n, 1, 2});
  const auto texels = drawAdding(target, quads, [&] { set.drawQuads(); });
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool first = std::abs(i - 4) <= 1 && std::abs(j - 4) <= 1, second = std::abs(i - 10) <= 1 && std::abs(j - 7) <= 1;
      EXPECT_EQ(texels[size_t(j * n + i) * 2], first ? 1.0f : second ? 2.0f : 0.0f) << i << "," << j;
      EXPECT_EQ(texels[size_t(j * n + i) * 2 + 1], first || second ? 1.0f : 0.0f) << "one fragment: " << i << "," << j;
    }
  // drawPoints works as before on the same set: the divisors were put back.
  target.fill(0);
  Program points = drawingProgram("particles_points.vert");
  EXPECT_EQ(drawAdding(target, points, [&] { set.drawPoints(); })[(7 * n + 10) * 2], 2.0f);
  checkError("particle quads test");
}

TEST(Particles, ComputeSeesTheStorageLayoutOfTheHeader) {
  if (!sf::test::context().info().hasCompute()) GTEST_SKIP() << "OpenGL " << sf::test::context().info().version << " has no compute shaders";
  Program scale = Program::compute(testShaders(), "particles_scale.comp");
  ParticleSet set({300, 2, {}, "test"});
  const Points x = randomPoints(200, 2, 7);  // not a multiple of the 64 of a group
  set.upload(x, Points::Zero(200, 2));
  scale.use();
  scale.set("u_count", 200);
  scale.set("u_scale", 3.0f);
  set.bindStorage(0);  // read position 0, velocity 1; write position 2, velocity 3
  dispatchCompute(200, 1, 1, 64);
  set.swap();
  const Points y = set.positions();
  for (int p = 0; p < 200; ++p) {
    EXPECT_FLOAT_EQ(y(p, 0), 3.0f * x(p, 0) + float(p)) << p;
    EXPECT_FLOAT_EQ(y(p, 1), 3.0f * x(p, 1)) << p;
  }
  checkError("particle storage test");
}

TEST(Particles, AppendAddsAfterTheOnesInUseAndLeavesThemAlone) {
  sf::test::context();
  ParticleSet set({40, 2, {{"mass", 1}}, "test"});
  // First fill 30 slots with masses, then shrink to 20: slots 20..29 hold stale masses that
  // the appended particles must not inherit (their attributes are zero).
  const Points stale = randomPoints(30, 1, 10) + 1.0f;
  set.upload(randomPoints(30, 2, 8), randomPoints(30, 2, 9), {&stale});
  const Points x = randomPoints(20, 2, 11), u = randomPoints(20, 2, 12), m = randomPoints(20, 1, 13) + 1.0f;
  set.upload(x, u, {&m});
  const Points xa = randomPoints(15, 2, 14), ua = randomPoints(15, 2, 15);
  set.append(xa, ua);
  ASSERT_EQ(set.size(), 35u);
  const Points x2 = set.positions(), u2 = set.velocities(), m2 = set.download(2);
  ASSERT_EQ(x2.rows(), 35);
  // No arithmetic on the way: bit for bit.
  EXPECT_TRUE((x2.topRows(20) == x).all()) << "the particles already there are intact";
  EXPECT_TRUE((u2.topRows(20) == u).all());
  EXPECT_TRUE((m2.topRows(20) == m).all());
  EXPECT_TRUE((x2.bottomRows(15) == xa).all()) << "the new ones follow them, in order";
  EXPECT_TRUE((u2.bottomRows(15) == ua).all());
  EXPECT_TRUE((m2.bottomRows(15) == 0.0f).all()) << "a new particle's attributes are zero";
  checkError("particle append test");
}

TEST(Particles, AppendWritesTheReadSideAfterAnUpdate) {
  sf::test::context();
  ProgramSources src;
  src.vertex = "particles_step.vert";
  src.feedback = {"newPosition", "newVelocity"};
  Program step(testShaders(), src);
  ParticleSet set({16, 2, {}, "test"});
  set.upload(randomPoints(6, 2, 16), randomPoints(6, 2, 17));
  step.use();
  step.set("u_dt", 0.5f);
  set.update(step);  // the read side is now the other buffers
  const Points moved = set.positions();
  const Points xa = randomPoints(4, 2, 18), ua = randomPoints(4, 2, 19);
  set.append(xa, ua);
  ASSERT_EQ(set.size(), 10u);
  EXPECT_TRUE((set.positions().topRows(6) == moved).all());
  EXPECT_TRUE((set.positions().bottomRows(4) == xa).all()) << "appended where the next pass reads";
  // The next update moves all ten, the appended ones included.
  set.update(step);
  const Points x3 = set.positions();
  for (int p = 0; p < 4; ++p) {
    // One float multiply-add of values below 1.5: within 1e-6.
    EXPECT_NEAR(x3(6 + p, 0), xa(p, 0) + 0.5f * ua(p, 0), 1e-6f) << p;
    EXPECT_NEAR(x3(6 + p, 1), xa(p, 1) + 0.5f * ua(p, 1), 1e-6f) << p;
  }
  checkError("particle append after update test");
}

TEST(Particles, AppendBeyondCapacityThrowsAndWritesNothing) {
  sf::test::context();
  ParticleSet set({10, 2, {}, "test"});
  const Points x = randomPoints(8, 2, 20), u = randomPoints(8, 2, 21);
  set.upload(x, u);
  EXPECT_THROW(set.append(randomPoints(3, 2, 22), randomPoints(3, 2, 23)), std::invalid_argument);
  EXPECT_EQ(set.size(), 8u) << "a refused append leaves the count";
  EXPECT_THROW(set.append(randomPoints(2, 2, 24), randomPoints(3, 2, 25)), std::invalid_argument) << "counts differ";
  EXPECT_THROW(set.append(randomPoints(2, 3, 24), randomPoints(2, 3, 25)), std::invalid_argument) << "3 components in 2D";
  EXPECT_EQ(set.size(), 8u);
  set.append(Points(0, 2), Points(0, 2));  // nothing to add: fine
  const Points xa = randomPoints(2, 2, 26), ua = randomPoints(2, 2, 27);
  set.append(xa, ua);  // exactly to the capacity
  EXPECT_EQ(set.size(), 10u);
  EXPECT_THROW(set.append(randomPoints(1, 2, 28), randomPoints(1, 2, 29)), std::invalid_argument) << "a full set takes no more";
  EXPECT_EQ(set.size(), 10u);
  const Points x2 = set.positions();
  EXPECT_TRUE((x2.topRows(8) == x).all());
  EXPECT_TRUE((x2.bottomRows(2) == xa).all()) << "the refused appends wrote nothing";
  checkError("particle append capacity test");
}
