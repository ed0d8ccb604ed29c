// Chapter 08's 3D splat (splat_3d.h): each method on the GPU against the CPU twin's direct sum
// (the fixed-point atomics within their stated quantisation bound) on particles near walls and
// corners and outside the grid; the layers a particle's rasterizer splat reaches, at the first
// and the last layer; one particle's splat against the kernel's 3D integral, worked out here by
// a quadrature of the paper's formula; the rasterizer against the atomics; the total mass; the
// normalisation against its twin; and the refusals.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "app/errors.h"
#include "gl/particles.h"
#include "splat_3d.h"
#include "splat_3d_cpu.h"
#include "support/gl_environment.h"

using namespace going3d;

namespace {

struct Rig {
  explicit Rig(int n)
      : n(n),
        support(splatting::atomicsSupport(sf::test::context().info())),
        splatter(shaders, n, sf::gl::Precision::F32, support),
        particles(sf::gl::ParticleSpec{8192, 3, {}, "test particles"}) {}
  Splat3d splat(Method method, bool fixedPoint, Kernel kernel, float radius, float mass = 1) {
    Splat3dOptions o;
    o.method = method, o.fixedPoint = fixedPoint, o.kernel = kernel, o.radius = radius, o.mass = mass;
    splatter.splat(particles, o);
    return splatter.readSplat();
  }

  int n;
  sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  AtomicsSupport support;
  Splatter3d splatter;
  sf::gl::ParticleSet particles;
};

// Particles that exercise every case of a 3D splat on an n^3 grid: scattered over the cube and a
// margin of 0.1 around it (outside the grid, some still reaching in), none within 0.3 of
// (0.7, 0.3, 0.6) (cells with no weight at l <= 3 cells on 16^3 and more); the 8 corners, points
// on the 12 edges and 6 faces; 40 crowded into one cell; 40 whose support crosses the first
// layer (z within a cell of 0, both sides of it) and 40 the last. Velocities in [-1, 1].
void testParticles(int n, Points* x, Points* u) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> spread(-0.1f, 1.1f), speed(-1.0f, 1.0f), unit(0.0f, 1.0f), cell(-1.0f, 1.0f);
  std::vector<std::array<float, 3>> p;
  while (p.size() < 1500) {
    const std::array<float, 3> q = {spread(rng), spread(rng), spread(rng)};
    if (std::hypot(q[0] - 0.7f, q[1] - 0.3f, q[2] - 0.6f) >= 0.3f) p.push_back(q);
  }
  for (int c = 0; c < 8; ++c) p.push_back({float(c & 1), float((c >> 1) & 1), float((c >> 2) & 1)});
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 4; ++c) {  // a point on each edge along axis a
      std::array<float, 3> q = {float(c & 1), float((c >> 1) & 1), 0};
      std::swap(q[2], q[a]);
      q[a] = 0.37f + 0.1f * c;
      p.push_back(q);
    }
  for (int f = 0; f < 6; ++f) {  // the centre of each face, a little off
    std::array<float, 3> q = {0.43f, 0.56f, 0.61f};
    q[f / 2] = float(f % 2);
    p.push_back(q);
  }
  for (int k = 0; k < 40; ++k) p.push_back({(7 + unit(rng)) / n, (9 + unit(rng)) / n, (4 + unit(rng)) / n});
  for (int k = 0; k < 40; ++k) p.push_back({unit(rng), unit(rng), cell(rng) / n});
  for (int k = 0; k < 40; ++k) p.push_back({unit(rng), unit(rng), 1 + cell(rng) / n});
  x->resize(Eigen::Index(p.size()), 3);
  u->resize(x->rows(), 3);
  for (Eigen::Index k = 0; k < x->rows(); ++k)
    for (int a = 0; a < 3; ++a) (*x)(k, a) = p[size_t(k)][size_t(a)];
  for (Eigen::Index k = 0; k < u->size(); ++k) u->data()[k] = speed(rng);
}

// How many particles reach each cell (W3 > 0 there): K in the fixed-point bound.
Volume contributions(const Points& x, Kernel kernel, float l, int n) {
  Volume k(n, n, n);
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a)
        for (Eigen::Index p = 0; p < x.rows(); ++p) {
          const float r = std::hypot((a + 0.5f) - x(p, 0) * n, (b + 0.5f) - x(p, 1) * n, (c + 0.5f) - x(p, 2) * n);
          if (kernelW3d(kernel, r, l) > 0) k(a, b, c) += 1;
        }
  return k;
}

float maxAbsDiff(const Volume& a, const Volume& b) { return (a.values - b.values).abs().maxCoeff(); }
float maxAbs(const Volume& a) { return a.values.abs().maxCoeff(); }

const char* kChannels[] = {"weight", "momentum u", "momentum v", "momentum w"};
std::array<const Volume*, 4> channels(const Splat3d& s) { return {&s.weight, &s.momentumU, &s.momentumV, &s.momentumW}; }

// The paper's kernel shape (eq. 8) and the cubic spline written out again here, not through
// splatting::kernelW: 1 at r = 0, 0 from r = l.
double shapeF(Kernel kernel, double r, double l) {
  const double q = r / l;
  if (q >= 1) return 0;
  if (kernel == Kernel::Exponential) return (std::exp(1 - q) - 1) / (std::exp(1.0) - 1);
  return q <= 0.5 ? 1 - 6 * q * q + 6 * q * q * q : 2 * (1 - q) * (1 - q) * (1 - q);
}
// Its integral over the ball of radius l, in cells^3, by the midpoint rule on r (4 pi r^2 f),
// 20,000 intervals: the error is of order 1e-9 relative, far below what the tests ask.
double ballIntegral(Kernel kernel, double l) {
  const int steps = 20000;
  double sum = 0;
  for (int s = 0; s < steps; ++s) {
    const double r = (s + 0.5) * l / steps;
    sum += 4 * M_PI * r * r * shapeF(kernel, r, l);
  }
  return sum * l / steps;
}

}  // namespace

// ---- each method against the twin ------------------------------------------------------------

struct Case {
  Method method;
  bool fixedPoint;
  Kernel kernel;
  float radius;
  int n;
};

std::ostream& operator<<(std::ostream& o, const Case& c) {
  return o << splatting::name(c.method) << (c.fixedPoint ? " fixed" : "") << " kernel " << int(c.kernel) << " l=" << c.radius
           << " n=" << c.n;
}

class TwinTest : public ::testing::TestWithParam<Case> {};

TEST_P(TwinTest, SplatMatchesTheDirectSum) {
  const Case c = GetParam();
  Rig rig(c.n);
  if (c.method == Method::Atomics && !rig.support.compute) GTEST_SKIP() << rig.support.why;
  if (c.method == Method::Atomics && !c.fixedPoint && !rig.support.floatAdd) GTEST_SKIP() << "no GL_NV_shader_atomic_float here";
  Points x, u;
  testParticles(c.n, &x, &u);
  rig.particles.upload(x, u);
  const float mass = 0.7f;
  const Splat3d gpu = rig.splat(c.method, c.fixedPoint, c.kernel, c.radius, mass);
  const Splat3d cpu = splatDirect3d(x, u, c.kernel, c.radius, c.n);
  const auto g = channels(gpu), e = channels(cpu);
  if (!c.fixedPoint) {
    // Float sums of the same terms in another order (blending follows primitive order; float
    // atomics the threads' order), and the GPU's exp, accurate to a few ulps: each term (at most
    // W3(0) = sigma3 / l^3: 1.3 for the exponential at l = 1, 2.5 for the cubic spline) is off by
    // ~1e-7 relative, a cell's sum of at most a few hundred by well under 1e-5 of its largest. A
    // wrong layer, axis or cell centre is off by W3's change over half a cell, 1e-3 of W3(0) and more.
    for (int k = 0; k < 4; ++k) EXPECT_LT(maxAbsDiff(*g[k], *e[k]), 1e-5f * (1 + maxAbs(*e[k]))) << kChannels[k];
  } else {
    // Fixed point: the twin's own integer sum must equal the GPU's but for a contribution the
    // GPU's exp rounds to the neighbouring integer (one unit each at most: K / 2^20); and the
    // stated bound, K / 2^21, holds between the twin's integer and float sums.
    const Splat3d fixedCpu = splatFixed3d(x, u, c.kernel, c.radius, c.n);
    const auto q = channels(fixedCpu);
    const Volume K = contributions(x, c.kernel, c.radius, c.n);
    for (int k = 0; k < 4; ++k) {
      EXPECT_TRUE(((g[k]->values - q[k]->values).abs() <= K.values / float(kFixedScale3d) + 1e-6f * (1 + q[k]->values.abs())).all())
          << kChannels[k] << ": GPU integers against the twin's";
      EXPECT_TRUE(((q[k]->values - e[k]->values).abs() <= K.values / float(2 * kFixedScale3d) + 1e-6f * (1 + e[k]->values.abs())).all())
          << kChannels[k] << ": the bound of splat_3d_cpu.h";
    }
    EXPECT_GT(maxAbsDiff(fixedCpu.weight, cpu.weight), 0.0f) << "the fixed-point sum should differ from the float one by its rounding";
  }
  // The normalised grid against the twin's normalisation of the GPU's own sums, never NaN.
  const Grid3d grid = rig.splatter.readGrid();
  const Grid3d expected = normalise3d(gpu, mass, weightGuard3d(c.kernel, c.radius));
  for (const Volume* v : {&grid.u, &grid.v, &grid.w, &grid.density}) EXPECT_EQ((!v->values.isFinite()).count(), 0);
  EXPECT_LT(maxAbsDiff(grid.u, expected.u), 1e-5f);
  EXPECT_LT(maxAbsDiff(grid.v, expected.v), 1e-5f);
  EXPECT_LT(maxAbsDiff(grid.w, expected.w), 1e-5f);
  EXPECT_LT(maxAbsDiff(grid.density, expected.density), 1e-6f * (1 + maxAbs(expected.density)));
  if (c.radius <= 3) {
    EXPECT_GT((cpu.weight.values == 0).count(), 0) << "the test particles leave some cells empty: the guard must have work";
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, TwinTest,
                         ::testing::Values(Case{Method::Rasterizer, false, Kernel::Exponential, 3, 16},
                                           Case{Method::Rasterizer, false, Kernel::CubicSpline, 1.5f, 24},
                                           Case{Method::Rasterizer, false, Kernel::Exponential, 1, 32},
                                           Case{Method::Rasterizer, false, Kernel::CubicSpline, 6, 16},
                                           Case{Method::Atomics, false, Kernel::Exponential, 3, 16},
                                           Case{Method::Atomics, false, Kernel::CubicSpline, 2.5f, 24},
                                           Case{Method::Atomics, true, Kernel::Exponential, 3, 16},
                                           Case{Method::Atomics, true, Kernel::CubicSpline, 1, 32}),
                         [](const auto& info) {
                           const Case& c = info.param;
                           return std::string(splatting::name(c.method)) + (c.fixedPoint ? "_fixed" : "") +
                                  (c.kernel == Kernel::Exponential ? "_exponential" : "_cubic") + "_r" +
                                  std::to_string(int(c.radius * 10)) + "_n" + std::to_string(c.n);
                         });

// ---- the layers ----------------------------------------------------------------------------

// One particle on the centre of a cell in x and y, at heights whose fraction of a cell is below
// and above 1/2: its splat reaches exactly the layers k whose centres are nearer than l,
// |k + 1/2 - z| < l (the first and the one before it, the last and the one after), each with the
// twin's weight; near the bottom and the top, the layers outside the grid are cut and the
// others kept.
TEST(Layers, OneParticleReachesExactlyTheLayersOfItsSupport) {
  const int n = 16;
  Rig rig(n);
  const float l = 3;
  for (float z : {7.2f, 7.8f, 0.3f, -0.6f, 15.9f, 16.4f, 2.0f}) {
    Points x(1, 3), u(1, 3);
    x << 5.5f / n, 8.5f / n, z / n;
    u << 0.5f, -1, 2;
    rig.particles.upload(x, u);
    const Splat3d cpu = splatDirect3d(x, u, Kernel::Exponential, l, n);
    for (Method m : {Method::Rasterizer, Method::Atomics}) {
      if (m == Method::Atomics && !rig.support.compute) continue;
      const Splat3d gpu = rig.splat(m, !rig.support.floatAdd, Kernel::Exponential, l);
      for (int k = 0; k < n; ++k) {
        double layerGpu = 0, layerCpu = 0;
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) layerGpu += gpu.weight(i, j, k), layerCpu += cpu.weight(i, j, k);
        const bool reached = std::abs(k + 0.5f - z) < l;
        EXPECT_EQ(layerGpu > 0, reached) << splatting::name(m) << ": z = " << z << " cells, layer " << k;
        EXPECT_NEAR(layerGpu, layerCpu, 1e-5) << splatting::name(m) << ": z = " << z << " cells, layer " << k;
      }
    }
  }
}

// ---- the kernel's 3D integral --------------------------------------------------------------

// The normalisation the twin (and splat3d_kernel.glsl) states: sigma3 is 1 over the integral of
// the shape over the unit ball, worked out here by quadrature of the formula written out above.
TEST(KernelIntegral, TheNormalisationMakesTheIntegralOverTheBallOne) {
  for (Kernel k : {Kernel::Exponential, Kernel::CubicSpline}) {
    EXPECT_NEAR(kernelNormalisation3d(k) * ballIntegral(k, 1), 1.0, 1e-6) << int(k);
    for (float l : {1.0f, 3.0f, 6.0f})  // W3 itself, by the same quadrature: 1 at every l
      EXPECT_NEAR(kernelW3d(k, 0, l) / shapeF(k, 0, l) * ballIntegral(k, l), 1.0, 1e-5) << int(k) << " l = " << l;
  }
}

// One particle's splat summed over the cells, times dx^3 (in domain units W3 / dx^3, so the
// product is the sum of W3 in cells), against the kernel's integral over space, 1 with the
// normalisation above and here the test's own quadrature of the shape times W3(0): the grid's
// sum is a lattice (midpoint) sum of the kernel, off from the integral by the lattice's error.
// Over particle positions in a cell it is at most a few 1e-3 at l = 3 (the exponential's kink at
// r = l) and 1e-3 of that at l = 6; the tolerances sit above those and far below a wrong
// normalisation (the 2D one is off by a factor of about l).
TEST(KernelIntegral, OneParticlesSplatSumsToTheKernelsIntegral) {
  const int n = 24;
  Rig rig(n);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> interior(0.35f, 0.65f);
  const double dx = 1.0 / n;
  for (Kernel k : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {3.0f, 6.0f})
      for (int trial = 0; trial < 3; ++trial) {
        Points x(1, 3), u = Points::Zero(1, 3);
        x << interior(rng), interior(rng), interior(rng);
        rig.particles.upload(x, u);
        const double integral = ballIntegral(k, l) * kernelW3d(k, 0, l) / shapeF(k, 0, l);  // cells^3 x 1 / cells^3
        for (Method m : {Method::Rasterizer, Method::Atomics}) {
          if (m == Method::Atomics && !rig.support.compute) continue;
          const Splat3d s = rig.splat(m, !rig.support.floatAdd, k, l);
          // W in domain units is W3 / dx^3; each cell's value times the cell's volume dx^3.
          const double sum = (s.weight.values.cast<double>() / (dx * dx * dx)).sum() * (dx * dx * dx);
          EXPECT_NEAR(sum, integral, l < 6 ? 1e-2 : 1e-3) << splatting::name(m) << " kernel " << int(k) << " l = " << l;
          EXPECT_NEAR(integral, 1.0, 1e-5);
        }
      }
}

// ---- the methods against each other, and the mass ------------------------------------------

TEST(Methods, RasterizerAgreesWithAtomics) {
  const int n = 20;
  Rig rig(n);
  if (!rig.support.compute) GTEST_SKIP() << rig.support.why;
  Points x, u;
  testParticles(n, &x, &u);
  rig.particles.upload(x, u);
  for (Kernel k : {Kernel::Exponential, Kernel::CubicSpline}) {
    const Splat3d raster = rig.splat(Method::Rasterizer, false, k, 2.5f);
    const Splat3d atomic = rig.splat(Method::Atomics, !rig.support.floatAdd, k, 2.5f);
    const auto a = channels(raster), b = channels(atomic);
    // Float sums in two orders (1e-5 of the largest, as against the twin), plus fixed point's
    // rounding where float atomics are missing (at most a few hundred contributions of 2^-21).
    const float rounding = rig.support.floatAdd ? 0.0f : 4e-4f;
    for (int c = 0; c < 4; ++c) EXPECT_LT(maxAbsDiff(*a[c], *b[c]), 1e-5f * (1 + maxAbs(*a[c])) + rounding) << kChannels[c];
  }
}

// Every particle's splat sums to its mass when its support lies inside the grid (the
// normalisation), so 4,096 of them in the middle give a total density of m N, off by the mean
// of their lattice errors (each a few 1e-3, of either sign: their mean far less); particles at
// the walls lose what falls outside, the same on the GPU as in the twin.
TEST(Mass, TotalMassIsKept) {
  const int n = 16;
  Rig rig(n);
  std::mt19937 rng(5);
  const float l = 3, m = 0.7f;
  std::uniform_real_distribution<float> inside(l / n, 1 - l / n), anywhere(0, 1), speed(-1, 1);
  const int count = 4096;
  Points x(count, 3), u(count, 3);
  for (int p = 0; p < count; ++p)
    for (int a = 0; a < 3; ++a) x(p, a) = inside(rng), u(p, a) = speed(rng);
  rig.particles.upload(x, u);
  for (Method method : {Method::Rasterizer, Method::Atomics}) {
    if (method == Method::Atomics && !rig.support.compute) continue;
    rig.splat(method, !rig.support.floatAdd, Kernel::Exponential, l, m);
    const double total = rig.splatter.readGrid().density.values.cast<double>().sum();
    EXPECT_NEAR(total / (double(m) * count), 1.0, 1e-3) << splatting::name(method);
  }
  for (int p = 0; p < count; ++p) x(p, 2) = anywhere(rng);  // now some reach through the floor and the ceiling
  rig.particles.upload(x, u);
  const double twin = double(m) * splatDirect3d(x, u, Kernel::Exponential, l, n).weight.values.cast<double>().sum();
  for (Method method : {Method::Rasterizer, Method::Atomics}) {
    if (method == Method::Atomics && !rig.support.compute) continue;
    rig.splat(method, !rig.support.floatAdd, Kernel::Exponential, l, m);
    const double total = rig.splatter.readGrid().density.values.cast<double>().sum();
    EXPECT_NEAR(total / twin, 1.0, 1e-5) << splatting::name(method);
    EXPECT_LT(total, 0.98 * m * count) << splatting::name(method) << ": the walls cut the supports that cross them";
  }
}

// ---- the parameters and the refusals -------------------------------------------------------

TEST(Parameters, ChapterFoursParametersChooseTheMethod) {
  sf::app::Registry params;
  splatting::declareSplatParameters(params, "auto");
  AtomicsSupport compute{true, true, ""}, none{false, false, "the atomics and gather methods need OpenGL 4.3 compute shaders"};
  EXPECT_EQ(chosenMethod3d(params, compute), Method::Atomics);
  EXPECT_EQ(chosenMethod3d(params, none), Method::Rasterizer);
  params.set("method", "rasterizer");
  params.setNumber("radius", 2.5);
  params.set("kernel", "cubic");
  params.set("atomics", "fixed");
  const Splat3dOptions o = splat3dOptions(params, compute, 0.25f);
  EXPECT_EQ(o.method, Method::Rasterizer);
  EXPECT_EQ(o.kernel, Kernel::CubicSpline);
  EXPECT_EQ(o.radius, 2.5f);
  EXPECT_EQ(o.mass, 0.25f);
  EXPECT_TRUE(o.fixedPoint);
  params.set("method", "gather");
  EXPECT_THROW(chosenMethod3d(params, compute), sf::app::UsageError);
  EXPECT_EQ(splatLayers(3), 7);
  EXPECT_EQ(splatLayers(2.5f), 7);
  EXPECT_EQ(splatLayers(1), 3);
}

TEST(Refusals, AMethodTheContextLacksIsRefusedAsChapterFourRefusesIt) {
  const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  const AtomicsSupport none{false, false, "the atomics and gather methods need OpenGL 4.3 compute shaders; this context has 4.1"};
  Splatter3d splatter(shaders, 8, sf::gl::Precision::F32, none);
  sf::gl::ParticleSet particles({16, 3, {}, "test particles"});
  particles.upload(Points::Constant(1, 3, 0.5f), Points::Zero(1, 3));
  Splat3dOptions o;
  o.method = Method::Atomics, o.fixedPoint = true;
  try {
    splatter.accumulate(particles, o);
    ADD_FAILURE() << "atomics without compute ran";
  } catch (const sf::app::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "method=atomics: " + none.why);
  }
  o.method = Method::Gather;
  EXPECT_THROW(splatter.accumulate(particles, o), sf::app::UsageError);
  const AtomicsSupport fixedOnly{true, false, ""};
  Splatter3d fixedSplatter(shaders, 8, sf::gl::Precision::F32, fixedOnly);
  o.method = Method::Atomics, o.fixedPoint = false;
  EXPECT_THROW(fixedSplatter.accumulate(particles, o), sf::app::UsageError);
  sf::gl::ParticleSet flat({16, 2, {}, "2D particles"});
  o.method = Method::Rasterizer;
  EXPECT_THROW(splatter.accumulate(flat, o), std::invalid_argument);
  // A radius whose layers pass the geometry shader's invocations (only a caller of Splatter3d
  // can ask it: the radius parameter's range stays far below) is a LimitError, not a bad draw.
  GLint most = 0;
  glGetIntegerv(GL_MAX_GEOMETRY_SHADER_INVOCATIONS, &most);
  o.radius = float(most / 2 + 1);
  EXPECT_THROW(splatter.accumulate(particles, o), sf::gl::LimitError);
}
