// Chapter 04's per-particle mass (SplatOptions::massQuantity; chapter 06 splats heights this
// way): the density of two particles against the paper's formula worked by hand, every method on
// the GPU against the CPU twin with masses that differ particle by particle, and masses of 1
// through the attribute against the uniform-mass path. The particle sets here carry a decoy
// quantity before the masses, so that reading the wrong quantity shows.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "gl/particles.h"
#include "splatter.h"
#include "splatting_cpu.h"
#include "support/gl_environment.h"

using namespace splatting;

namespace {

// Quantities of the test particles: 0 position, 1 velocity, 2 a decoy (other values), 3 the masses.
constexpr int kDecoy = 2, kMasses = 3;

// The methods, as the tests run them: the rasterizer with both kinds of quad, the atomics in
// float (where the context has it) and fixed point, the gather.
struct Way {
  const char* name;
  Method method;
  bool geometryQuads, fixedPoint;
};
const Way kWays[] = {{"rasterizer instanced", Method::Rasterizer, false, false},
                     {"rasterizer geometry", Method::Rasterizer, true, false},
                     {"atomics float", Method::Atomics, false, false},
                     {"atomics fixed", Method::Atomics, false, true},
                     {"gather", Method::Gather, false, false}};

struct Rig {
  explicit Rig(int n)
      : n(n),
        support(atomicsSupport(sf::test::context().info())),
        splatter(shaders, n, sf::gl::Precision::F32, support),
        particles(sf::gl::ParticleSpec{4096, 2, {{"decoy", 1}, {"mass", 1}}, "test particles"}) {}
  bool runs(const Way& w) const { return w.method == Method::Rasterizer || (support.compute && (w.fixedPoint || support.floatAdd)); }
  SplatOptions options(const Way& w, float mass, Kernel kernel, float radius, int massQuantity) const {
    SplatOptions o;
    o.method = w.method, o.geometryQuads = w.geometryQuads, o.fixedPoint = w.fixedPoint;
    o.mass = mass, o.kernel = kernel, o.radius = radius, o.massQuantity = massQuantity;
    return o;
  }
  Splat splat(const Way& w, float mass, Kernel kernel, float radius, int massQuantity) {
    splatter.accumulate(particles, options(w, mass, kernel, radius, massQuantity));
    return splatter.readSplat();
  }

  int n;
  sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  AtomicsSupport support;
  Splatter splatter;
  sf::gl::ParticleSet particles;
};

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

// The paper's kernel (eq. 8) written out again here, not through splatting::exponentialW.
double paperW(double r, double l) { return r < l ? (std::exp(1 - r / l) - 1) / (std::exp(1.0) - 1) : 0.0; }

}  // namespace

// ---- an independent answer --------------------------------------------------------------------

// Two particles on a 16^2 grid, l = 3 cells, m = 0.5: A (mass factor 1, velocity (1, 0)) on the
// centre of cell (5, 5), B (factor 3, velocity (0, 2)) 1.5 cells to its right. At cell (5, 5):
//   density  = m (1 W(0) + 3 W(1.5)) = 0.5 (1 + 3 * 0.377541) = 1.066311
//   weight   = W(0) + W(1.5)          = 1.377541            (no masses: the paper's normalisation)
//   u        = 1 W(0) / weight = 0.725930,  v = 2 W(1.5) / weight = 0.548138
// and at cell (6, 5), 1 cell from A and 0.5 from B: density 0.5 (W(1) + 3 W(0.5)).
TEST(ParticleMass, TwoParticlesMatchTheFormulaByHandInEveryMethod) {
  const int n = 16;
  const double l = 3, m = 0.5;
  Rig rig(n);
  Points x(2, 2), u(2, 2), decoy(2, 1), masses(2, 1);
  x << 5.5f / n, 5.5f / n, 7.0f / n, 5.5f / n;
  u << 1, 0, 0, 2;
  masses << 1, 3;
  decoy << 7, 11;
  rig.particles.upload(x, u, {&decoy, &masses});
  EXPECT_NEAR(paperW(1.5, l), 0.377541, 1e-6) << "the numbers in the comment above";
  for (const Way& w : kWays) {
    if (!rig.runs(w)) continue;
    const Splat s = rig.splat(w, float(m), Kernel::Exponential, float(l), kMasses);
    // Fixed point: each of the two contributions a cell gets is within 1/131072 (splatting_cpu.h).
    const double tol = 3e-5;
    EXPECT_NEAR(s.density(5, 5), m * (1 * paperW(0, l) + 3 * paperW(1.5, l)), tol) << w.name;
    EXPECT_NEAR(s.density(5, 5), 1.066311, 1e-5 + tol) << w.name;
    EXPECT_NEAR(s.density(5, 6), m * (1 * paperW(1, l) + 3 * paperW(0.5, l)), tol) << w.name;
    EXPECT_NEAR(s.weight(5, 5), paperW(0, l) + paperW(1.5, l), tol) << w.name << ": the weight carries no mass";
    EXPECT_NEAR(s.momentumU(5, 5), 1 * paperW(0, l), tol) << w.name << ": the momentum carries no mass";
    EXPECT_NEAR(s.momentumV(5, 5), 2 * paperW(1.5, l), tol) << w.name << ": the momentum carries no mass";
    // Far from both (cell (12, 12)) nothing; and the total density over the grid is
    // m sum_p m_p sum_cells W: the same terms, a consistency check on every cell at once.
    EXPECT_EQ(s.density(12, 12), 0.0f) << w.name;
    double total = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int p = 0; p < 2; ++p)
          total += m * masses(p, 0) * paperW(std::hypot(i + 0.5 - x(p, 0) * n, j + 0.5 - x(p, 1) * n), l);
    EXPECT_NEAR(s.density.cast<double>().sum(), total, 60 * tol) << w.name;
  }
}

TEST(ParticleMass, TheCpuTwinMatchesTheFormulaByHand) {
  Points x(2, 2), u(2, 2), masses(2, 1);
  x << 5.5f / 16, 5.5f / 16, 7.0f / 16, 5.5f / 16;
  u << 1, 0, 0, 2;
  masses << 1, 3;
  for (const Splat& s : {splatDirect(x, u, 0.5f, Kernel::Exponential, 3, 16, &masses),
                         splatFixed(x, u, 0.5f, Kernel::Exponential, 3, 16, &masses)}) {
    EXPECT_NEAR(s.density(5, 5), 0.5 * (paperW(0, 3) + 3 * paperW(1.5, 3)), 3e-5);
    EXPECT_NEAR(s.density(5, 6), 0.5 * (paperW(1, 3) + 3 * paperW(0.5, 3)), 3e-5);
    EXPECT_NEAR(s.weight(5, 5), paperW(0, 3) + paperW(1.5, 3), 3e-5);
    EXPECT_NEAR(s.momentumV(5, 5), 2 * paperW(1.5, 3), 3e-5);
  }
  const Points wrong(3, 1);
  EXPECT_THROW(splatDirect(x, u, 1, Kernel::Exponential, 3, 16, &wrong), std::invalid_argument);
  EXPECT_THROW(splatFixed(x, u, 1, Kernel::Exponential, 3, 16, &wrong), std::invalid_argument);
}

// ---- GPU against the twin, masses varying ------------------------------------------------------

namespace {

// Scattered particles over the domain and a margin around it, 30 crowded into one cell, velocities
// in [-1, 1]; mass factors in [0.2, 3] and decoys in [5, 9].
void varied(int n, Points* x, Points* u, Points* masses, Points* decoy) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> spread(-0.1f, 1.1f), speed(-1, 1), cell(0, 1), factor(0.2f, 3), other(5, 9);
  const int scattered = 900, crowd = 30;
  x->resize(scattered + crowd, 2), u->resize(x->rows(), 2), masses->resize(x->rows(), 1), decoy->resize(x->rows(), 1);
  for (int p = 0; p < scattered; ++p) (*x)(p, 0) = spread(rng), (*x)(p, 1) = spread(rng);
  for (int k = 0; k < crowd; ++k) (*x)(scattered + k, 0) = (9 + cell(rng)) / n, (*x)(scattered + k, 1) = (21 + cell(rng)) / n;
  for (Eigen::Index k = 0; k < u->size(); ++k) u->data()[k] = speed(rng);
  for (Eigen::Index p = 0; p < x->rows(); ++p) (*masses)(p, 0) = factor(rng), (*decoy)(p, 0) = other(rng);
}

// How many particles reach each cell: K in the fixed-point bound.
Grid reach(const Points& x, Kernel kernel, float l, int n) {
  Grid k = Grid::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (Eigen::Index p = 0; p < x.rows(); ++p)
        if (kernelW(kernel, std::hypot(i + 0.5f - x(p, 0) * n, j + 0.5f - x(p, 1) * n), l) > 0) k(j, i) += 1;
  return k;
}

}  // namespace

TEST(ParticleMass, EveryMethodMatchesTheTwinWithVariedMasses) {
  const int n = 32;
  const float mass = 0.7f;
  Rig rig(n);
  Points x, u, masses, decoy;
  varied(n, &x, &u, &masses, &decoy);
  rig.particles.upload(x, u, {&decoy, &masses});
  for (Kernel kernel : {Kernel::Exponential, Kernel::CubicSpline})
    for (float l : {1.5f, 3.0f}) {
      const Splat cpu = splatDirect(x, u, mass, kernel, l, n, &masses);
      const Splat fixedCpu = splatFixed(x, u, mass, kernel, l, n, &masses);
      const Grid K = reach(x, kernel, l, n);
      // The stated bound on the twin (splatting_cpu.h): each m_j W rounded to 1/65536, times m.
      EXPECT_TRUE(((fixedCpu.density - cpu.density).abs() <= mass * K / 131072.0f + 2e-6f * cpu.density.abs() + 1e-6f).all());
      EXPECT_GT(maxAbsDiff(cpu.density, splatDirect(x, u, mass, kernel, l, n).density), 0.1f) << "the masses matter here";
      for (const Way& w : kWays) {
        if (!rig.runs(w)) continue;
        const Splat gpu = rig.splat(w, mass, kernel, l, kMasses);
        const char* names[] = {"weight", "momentum u", "momentum v", "density"};
        const Grid* g[] = {&gpu.weight, &gpu.momentumU, &gpu.momentumV, &gpu.density};
        const Grid* e[] = {&cpu.weight, &cpu.momentumU, &cpu.momentumV, &cpu.density};
        const Grid* q[] = {&fixedCpu.weight, &fixedCpu.momentumU, &fixedCpu.momentumV, &fixedCpu.density};
        for (int k = 0; k < 4; ++k) {
          if (!w.fixedPoint) {
            // The same float terms in another order and the GPU's exp: a cell's sum (< 200 here,
            // ~40 terms) is off by ~1e-7 relative a term; a mass from the wrong particle or the
            // wrong quantity is off by 0.1 or more.
            EXPECT_TRUE(((*g[k] - *e[k]).abs() <= 1e-4f + 1e-5f * e[k]->abs()).all())
                << w.name << " " << names[k] << " l=" << l << ": off by " << maxAbsDiff(*g[k], *e[k]);
          } else {
            // The GPU's integers against the twin's: one unit a contribution where the GPU's exp
            // rounds the other way (times m for the density), and the float products.
            const float unit = k == 3 ? mass : 1;
            EXPECT_TRUE(((*g[k] - *q[k]).abs() <= unit * K / 65536.0f + 2e-6f * q[k]->abs() + 1e-6f).all())
                << w.name << " " << names[k] << " l=" << l << ": off by " << maxAbsDiff(*g[k], *q[k]);
          }
        }
      }
    }
}

// ---- masses of 1 through the attribute: the uniform path, and switching -----------------------

TEST(ParticleMass, FactorsOfOneGiveTheUniformSplatAndTheSplatterSwitchesBetweenThem) {
  const int n = 32;
  Rig rig(n);
  Points x, u, masses, decoy;
  varied(n, &x, &u, &masses, &decoy);
  const Points ones = Points::Ones(x.rows(), 1), twos = Points::Constant(x.rows(), 1, 2.0f);
  rig.particles.upload(x, u, {&twos, &ones});  // the decoy (quantity 2) is 2 everywhere
  const float reached = reach(x, Kernel::Exponential, 3, n).maxCoeff();
  for (const Way& w : kWays) {
    if (!rig.runs(w)) continue;
    // Alternating on one Splatter: each call must use the masses its options name.
    const Splat uniform = rig.splat(w, 0.7f, Kernel::Exponential, 3, -1);
    const Splat throughOnes = rig.splat(w, 0.7f, Kernel::Exponential, 3, kMasses);
    const Splat throughTwos = rig.splat(w, 0.7f, Kernel::Exponential, 3, kDecoy);
    const Splat uniformAgain = rig.splat(w, 0.7f, Kernel::Exponential, 3, -1);
    EXPECT_GT(uniform.density.maxCoeff(), 1.0f) << w.name;
    if (w.method == Method::Atomics && !w.fixedPoint) {
      // Float atomics add in the order the threads arrive: equal to rounding.
      EXPECT_LT(maxAbsDiff(throughOnes.density, uniform.density), 1e-5f) << w.name;
    } else {
      // m * 1 * W is m * W, and fixed point's sum of round(1 W) is its sum of round(W): bit for bit.
      EXPECT_TRUE((throughOnes.density == uniform.density).all()) << w.name << ": off by " << maxAbsDiff(throughOnes.density, uniform.density);
      EXPECT_TRUE((throughOnes.weight == uniform.weight).all() && (throughOnes.momentumU == uniform.momentumU).all()) << w.name;
    }
    // Fixed point rounds 2 W once where the uniform path doubles round(W): a unit a contribution.
    const float rounding = w.fixedPoint ? 0.7f * reached / 65536.0f : 0.0f;
    EXPECT_LT(maxAbsDiff(throughTwos.density, 2.0f * uniform.density), 2e-5f * uniform.density.maxCoeff() + rounding) << w.name;
    EXPECT_LT(maxAbsDiff(throughTwos.weight, uniform.weight), 1e-5f) << w.name << ": the weight carries no mass";
    EXPECT_LT(maxAbsDiff(uniformAgain.density, uniform.density), 1e-5f) << w.name << ": back to the uniform mass";
  }
}

TEST(ParticleMass, AQuantityThatIsNotOneFloatAParticleIsRefused) {
  Rig rig(16);
  Points x = Points::Constant(4, 2, 0.5f), u = Points::Zero(4, 2);
  rig.particles.upload(x, u);
  for (int q : {1, 4, 9})
    EXPECT_THROW(rig.splatter.accumulate(rig.particles, rig.options(kWays[0], 1, Kernel::Exponential, 3, q)), std::invalid_argument) << q;
}

TEST(GatherLayout, AnOddGridAndParticleSetsThatGrowKeepTheTwinsSums) {
  // The gather sums two cells an invocation (the last row of an odd grid has one), and sizes its
  // buffers for the particle set it is given: a larger set, with masses where the first had none,
  // grows them. Each splat against the direct sum.
  const int n = 17;
  const AtomicsSupport support = atomicsSupport(sf::test::context().info());
  if (!support.compute) GTEST_SKIP() << "no compute shaders: " << support.why;
  const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  Splatter splatter(shaders, n, sf::gl::Precision::F32, support);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> place(-0.02f, 1.02f), speed(-1, 1), heavy(0.5f, 2.0f);
  for (size_t capacity : {size_t(40), size_t(900)}) {
    const int count = int(capacity);
    Points x(count, 2), u(count, 2), masses(count, 1), decoy = Points::Constant(count, 1, 5.0f);
    for (int p = 0; p < count; ++p) x(p, 0) = place(rng), x(p, 1) = place(rng), u(p, 0) = speed(rng), u(p, 1) = speed(rng), masses(p, 0) = heavy(rng);
    sf::gl::ParticleSet particles(sf::gl::ParticleSpec{capacity, 2, {{"decoy", 1}, {"mass", 1}}, "test particles"});
    particles.upload(x, u, {&decoy, &masses});
    for (const bool withMasses : {false, true}) {
      SplatOptions o;
      o.method = Method::Gather, o.radius = 2.5f, o.mass = 0.5f, o.massQuantity = withMasses ? kMasses : -1;
      splatter.accumulate(particles, o);
      const Splat gpu = splatter.readSplat();
      const Splat cpu = splatDirect(x, u, 0.5f, Kernel::Exponential, 2.5f, n, withMasses ? &masses : nullptr);
      const Grid* g[] = {&gpu.weight, &gpu.momentumU, &gpu.momentumV, &gpu.density};
      const Grid* e[] = {&cpu.weight, &cpu.momentumU, &cpu.momentumV, &cpu.density};
      for (int k = 0; k < 4; ++k)
        EXPECT_TRUE(((*g[k] - *e[k]).abs() <= 1e-4f + 1e-5f * e[k]->abs()).all())
            << count << " particles, masses " << withMasses << ", channel " << k << ": off by " << maxAbsDiff(*g[k], *e[k]);
      EXPECT_GT(gpu.weight.row(n - 1).sum(), 0.f) << "the top row of the odd grid is summed";
    }
  }
}

TEST(GatherLayout, ACrowdedBinComesBackInIndexOrder) {
  // Thousands of particles in one cell: the scatter's places in that bin's run are a race between
  // llvmpipe's threads, and the order pass must give each particle its place in index order. A
  // place counted wrong loses one record and counts another twice, which the momentum of
  // particles with scattered velocities shows; a run out of order changes the float sums' last
  // bits, which the next splats show. (A sort in one invocation per bin, as this pass once was,
  // ran out of llvmpipe's loop budget on this bin and left it half sorted.)
  const int n = 16, count = 3000;
  const AtomicsSupport support = atomicsSupport(sf::test::context().info());
  if (!support.compute) GTEST_SKIP() << "no compute shaders: " << support.why;
  const sf::gl::ShaderLibrary shaders = sf::gl::ShaderLibrary::reference();
  Splatter splatter(shaders, n, sf::gl::Precision::F32, support);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> inCell(0.5f, 0.5f + 1.0f / n), speed(-1, 1);
  Points x(count, 2), u(count, 2);
  for (int p = 0; p < count; ++p) x(p, 0) = inCell(rng), x(p, 1) = inCell(rng), u(p, 0) = speed(rng), u(p, 1) = speed(rng);
  sf::gl::ParticleSet particles(sf::gl::ParticleSpec{size_t(count), 2, {}, "crowded particles"});
  particles.upload(x, u);
  SplatOptions o;
  o.method = Method::Gather, o.radius = 3;
  splatter.accumulate(particles, o);
  const Splat first = splatter.readSplat();
  const Splat cpu = splatDirect(x, u, 1, Kernel::Exponential, 3, n);
  const Grid* g[] = {&first.weight, &first.momentumU, &first.momentumV};
  const Grid* e[] = {&cpu.weight, &cpu.momentumU, &cpu.momentumV};
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(((*g[k] - *e[k]).abs() <= 1e-4f + 1e-5f * e[k]->abs()).all()) << "channel " << k << ": off by " << maxAbsDiff(*g[k], *e[k]);
  for (int again = 0; again < 3; ++again) {
    splatter.accumulate(particles, o);
    const Splat next = splatter.readSplat();
    EXPECT_TRUE((next.momentumU == first.momentumU).all() && (next.weight == first.weight).all()) << "run " << again + 2 << " differs";
  }
}
