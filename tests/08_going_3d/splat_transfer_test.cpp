// Chapter 08's 3D grid-to-particle transfer (transfer_3d.h): the GPU pass against its twin on
// random fields and particles near the walls and corners, for PIC, FLIP and blends between; the
// independent answers: a linear field sampled exactly between the first and last cell centres
// (and its edge value beyond them), PIC giving the grid's velocity and FLIP adding exactly the
// grid's change.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "gl/particles.h"
#include "splat_3d.h"
#include "support/gl_environment.h"
#include "transfer_3d.h"

using namespace going3d;

namespace {

struct Rig {
  explicit Rig(int n)
      : n(n),
        transfer(shaders),
        before({n, n, n, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "grid"}),
        after({n, n, n, 4, sf::gl::Precision::F32, sf::gl::Filter::Nearest, "velocity"}),
        particles(sf::gl::ParticleSpec{8192, 3, {}, "test particles"}) {}
  // Uploads the fields (.xyz the velocity, .w a decoy the pass must not read as a velocity).
  void upload(const Velocity3d& was, const Velocity3d& now) {
    const Volume decoy(n, n, n, 5.0f);
    before.upload(sf::cpu::interleaveVolumes({&was.u, &was.v, &was.w, &decoy}));
    after.upload(sf::cpu::interleaveVolumes({&now.u, &now.v, &now.w, &decoy}));
  }
  Points blend(const Points& x, const Points& u, float r) {
    particles.upload(x, u);
    transfer.blend(particles, before, after, r);
    EXPECT_TRUE((particles.positions() == x).all()) << "the positions pass through";
    return particles.velocities();
  }

  int n;
  sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  Transfer3d transfer;
  sf::gl::Field before, after;
  sf::gl::ParticleSet particles;
};

Velocity3d randomVelocity(int n, std::mt19937& rng) {
  std::uniform_real_distribution<float> speed(-1, 1);
  Velocity3d v{Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)};
  for (Volume* c : {&v.u, &v.v, &v.w})
    for (Eigen::Index k = 0; k < c->values.size(); ++k) c->values[k] = speed(rng);
  return v;
}

// Particles over the cube and a margin of half a cell around it, the 8 corners, and some
// exactly on cell centres and faces between cells.
void testParticles(int n, std::mt19937& rng, Points* x, Points* u) {
  std::uniform_real_distribution<float> spread(-0.5f / n, 1 + 0.5f / n), speed(-1, 1);
  std::uniform_int_distribution<int> cell(0, n - 1);
  const int scattered = 2000, corners = 8, exact = 100;
  *x = Points(scattered + corners + exact, 3), *u = Points(x->rows(), 3);
  for (int p = 0; p < scattered; ++p)
    for (int a = 0; a < 3; ++a) (*x)(p, a) = spread(rng);
  for (int c = 0; c < corners; ++c)
    for (int a = 0; a < 3; ++a) (*x)(scattered + c, a) = float((c >> a) & 1);
  for (int p = 0; p < exact; ++p)
    for (int a = 0; a < 3; ++a) (*x)(scattered + corners + p, a) = (cell(rng) + (p % 2 ? 0.5f : 1.0f)) / n;
  for (Eigen::Index k = 0; k < u->size(); ++k) u->data()[k] = speed(rng);
}

}  // namespace

TEST(Transfer3d, BlendMatchesItsTwin) {
  std::mt19937 rng(3);
  for (int n : {16, 24}) {
    Rig rig(n);
    const Velocity3d was = randomVelocity(n, rng), now = randomVelocity(n, rng);
    rig.upload(was, now);
    Points x, u;
    testParticles(n, rng, &x, &u);
    for (float r : {0.0f, 0.05f, 0.5f, 1.0f}) {
      const Points gpu = rig.blend(x, u, r);
      Points cpu = u;
      blend3d(x, cpu, was, now, r);
      // Eight-point blends of values in [-1, 1] and a three-term rule, in another order of float
      // operations (GLSL's mix): ~1e-7 each, far below 1e-5; a wrong weight or axis is off by 1e-2.
      EXPECT_LT((gpu - cpu).abs().maxCoeff(), 1e-5f) << "n = " << n << ", r = " << r;
    }
  }
}

// A linear field u = a + b . p (p in cells) is sampled exactly wherever all eight centres
// around p are inside the grid, between the first and last centres along each axis; beyond the
// last centre the clamp gives the edge cells' blend, so along an axis the value stops at the
// edge centre's. With PIC (r = 1) the particle takes the sampled velocity of the new field.
TEST(Transfer3d, TrilinearIsExactForALinearFieldAndClampsAtTheWalls) {
  const int n = 16;
  Rig rig(n);
  const float a[3] = {0.2f, -0.1f, 0.3f}, b[3][3] = {{0.05f, -0.02f, 0.01f}, {0.03f, 0.04f, -0.06f}, {-0.01f, 0.02f, 0.07f}};
  Velocity3d field{Volume(n, n, n), Volume(n, n, n), Volume(n, n, n)};
  Volume* c[3] = {&field.u, &field.v, &field.w};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < 3; ++d) (*c[d])(i, j, k) = a[d] + b[d][0] * (i + 0.5f) + b[d][1] * (j + 0.5f) + b[d][2] * (k + 0.5f);
  rig.upload(field, field);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> inner(0.5f, n - 0.5f), outer(0, 0.5f);
  const int count = 500;
  Points x(2 * count, 3), u = Points::Zero(2 * count, 3), expected(2 * count, 3);
  for (int p = 0; p < 2 * count; ++p) {
    float cell[3], clamped[3];
    for (int d = 0; d < 3; ++d) cell[d] = inner(rng), clamped[d] = cell[d];
    if (p >= count) {  // beyond the first or last centre along one axis: the clamp
      const int d = p % 3;
      cell[d] = p % 2 ? outer(rng) : n - outer(rng);
      clamped[d] = p % 2 ? 0.5f : n - 0.5f;
    }
    for (int d = 0; d < 3; ++d) x(p, d) = cell[d] / n;
    for (int d = 0; d < 3; ++d) expected(p, d) = a[d] + b[d][0] * clamped[0] + b[d][1] * clamped[1] + b[d][2] * clamped[2];
  }
  const Points gpu = rig.blend(x, u, 1.0f);
  Points cpu = u;
  blend3d(x, cpu, field, field, 1.0f);
  EXPECT_LT((gpu - expected).abs().maxCoeff(), 2e-6f) << "the GPU's trilinear sample";
  EXPECT_LT((cpu - expected).abs().maxCoeff(), 2e-6f) << "the twin's";
}

// FLIP (r = 0) adds the grid's change and keeps the particle's own velocity: with u^{n+1} =
// u^n + g for a uniform g, every particle gains g exactly, whatever u^n is; PIC forgets the
// particle's velocity; and r blends the two linearly.
TEST(Transfer3d, FlipAddsTheGridsChangeAndPicTakesTheGridsVelocity) {
  const int n = 16;
  Rig rig(n);
  std::mt19937 rng(4);
  const Velocity3d was = randomVelocity(n, rng);
  const float g[3] = {0.0f, -0.4f, 0.1f};
  Velocity3d now = was;
  now.u.values += g[0], now.v.values += g[1], now.w.values += g[2];
  rig.upload(was, now);
  Points x, u;
  testParticles(n, rng, &x, &u);
  const Points flip = rig.blend(x, u, 0.0f), pic = rig.blend(x, u, 1.0f), half = rig.blend(x, u, 0.5f);
  for (int d = 0; d < 3; ++d) EXPECT_LT((flip.col(d) - u.col(d) - g[d]).abs().maxCoeff(), 1e-5f) << "FLIP, axis " << d;
  Points sampled = Points::Zero(u.rows(), u.cols());
  blend3d(x, sampled, now, now, 1.0f);  // the new grid's velocity at each particle
  EXPECT_LT((pic - sampled).abs().maxCoeff(), 1e-5f) << "PIC is the grid's velocity";
  EXPECT_LT((half - 0.5f * (pic + flip)).abs().maxCoeff(), 1e-5f) << "r = 1/2 halfway between";
  sf::gl::ParticleSet flat({16, 2, {}, "2D particles"});
  EXPECT_THROW(rig.transfer.blend(flat, rig.before, rig.after, 0.5f), std::invalid_argument);
}
