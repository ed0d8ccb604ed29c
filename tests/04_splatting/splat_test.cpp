// Chapter 04: each splat method on the GPU against the CPU twin's direct sum (the fixed-point
// atomics within their stated quantisation bound), the move pass against its twin, the seeding,
// determinism for a fixed seed, the velocity guard, and the method switched live.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/errors.h"
#include "splatting.h"
#include "splatting_cpu.h"
#include "support/gl_environment.h"
#include "support/solver_fixture.h"

using namespace splatting;

namespace {

struct Fixture : sf::test::SolverFixture<Splatting> {
  explicit Fixture(std::vector<std::string> sets = {}) : SolverFixture(declareParameters, sets) {}
};

// Particles that exercise every case of a splat on an n x n grid: scattered over the domain
// and a margin of 0.1 around it (outside the grid, some still reaching in), but none within 0.2
// of (0.7, 0.3), which leaves cells without weight even at l = 6 cells (0.094); exactly on the
// edges and corners; and 40 crowded into one cell. Velocities in [-1, 1].
void testParticles(int n, Points* x, Points* u) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> spread(-0.1f, 1.1f), speed(-1.0f, 1.0f), cell(0.0f, 1.0f);
  const int scattered = 1200, edges = 8, crowd = 40;
  x->resize(scattered + edges + crowd, 2);
  u->resize(x->rows(), 2);
  for (int p = 0; p < scattered; ++p) {
    do (*x)(p, 0) = spread(rng), (*x)(p, 1) = spread(rng);
    while (std::hypot((*x)(p, 0) - 0.7f, (*x)(p, 1) - 0.3f) < 0.2f);
  }
  const float edge[edges][2] = {{0, 0}, {1, 1}, {0, 1}, {1, 0}, {0, 0.5f}, {1, 0.37f}, {0.61f, 0}, {0.29f, 1}};
  for (int k = 0; k < edges; ++k) (*x)(scattered + k, 0) = edge[k][0], (*x)(scattered + k, 1) = edge[k][1];
  for (int k = 0; k < crowd; ++k)
    (*x)(scattered + edges + k, 0) = (20 + cell(rng)) / n, (*x)(scattered + edges + k, 1) = (33 + cell(rng)) / n;
  for (Eigen::Index k = 0; k < u->size(); ++k) u->data()[k] = speed(rng);
}

// How many particles reach each cell (W > 0 there): K in the fixed-point error bound.
Grid contributions(const Points& x, Kernel kernel, float l, int n) {
  Points ones = Points::Ones(x.rows(), 2);
  Grid k = Grid::Zero(n, n);
  // A splat with the kernel replaced by 1 inside the disk would need another kernel; count directly.
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (Eigen::Index p = 0; p < x.rows(); ++p) {
        const float dx = (i + 0.5f) - x(p, 0) * n, dy = (j + 0.5f) - x(p, 1) * n;
        if (kernelW(kernel, std::sqrt(dx * dx + dy * dy), l) > 0) k(j, i) += 1;
      }
  return k;
}

float maxAbsDiff(const Grid& a, const Grid& b) { return (a - b).abs().maxCoeff(); }

}  // namespace

// ---- each method against the direct sum ----------------------------------------------------

struct Case {
  std::string method, atomics, kernel;
  float radius;
  std::string quads = "instanced";
};

std::ostream& operator<<(std::ostream& o, const Case& c) {
  return o << "method=" << c.method << " quads=" << c.quads << " atomics=" << c.atomics << " kernel=" << c.kernel << " radius=" << c.radius;
}

class TwinTest : public ::testing::TestWithParam<Case> {};

TEST_P(TwinTest, SplatMatchesTheDirectSum) {
  const Case c = GetParam();
  Fixture f({"method=" + c.method, "atomics=" + c.atomics, "kernel=" + c.kernel, "radius=" + std::to_string(c.radius),
             "mass=0.7", "motion=still", "quads=" + c.quads});
  auto sim = f.make();
  if (c.atomics == "float" && !sim->atomics().floatAdd) GTEST_SKIP() << "no GL_NV_shader_atomic_float here";
  const int n = sim->width();
  Points x, u;
  testParticles(n, &x, &u);
  sim->setParticles(x, u);
  sim->splat(sim->method());
  const Splat gpu = sim->readSplat();
  const Splat cpu = splatDirect(x, u, 0.7f, sim->kernel(), sim->radius(), n);
  const char* names[] = {"weight", "momentum u", "momentum v", "density"};
  const Grid* g[] = {&gpu.weight, &gpu.momentumU, &gpu.momentumV, &gpu.density};
  const Grid* e[] = {&cpu.weight, &cpu.momentumU, &cpu.momentumV, &cpu.density};
  if (c.atomics != "fixed") {
    // Float sums of the same terms in another order, and the GPU's exp, accurate to a few ulps:
    // each of the <= ~90 terms of a cell (40 crowded particles at l = 6 reach ~110 cells, and a
    // cell at most ~40 + 113 particles) is off by ~1e-7 relative, their sum (< 60) by well under
    // 1e-4. A wrong kernel, radius or cell centre is off by 1e-2 or more.
    for (int k = 0; k < 4; ++k) EXPECT_LT(maxAbsDiff(*g[k], *e[k]), 1e-4f) << names[k];
  } else {
    // Fixed point: each contribution rounded to 1/65536, so a cell that K particles reach is off
    // by at most K / 131072 (splatting_cpu.h), plus the float differences above (1e-4 would hide
    // that bound, so it is taken against the twin's own integer sum, which must equal the GPU's
    // but for a contribution the GPU's exp rounds to the other neighbouring integer: one unit
    // each at most, K / 65536).
    const Splat fixedCpu = splatFixed(x, u, 0.7f, sim->kernel(), sim->radius(), n);
    const Grid* q[] = {&fixedCpu.weight, &fixedCpu.momentumU, &fixedCpu.momentumV, &fixedCpu.density};
    const Grid K = contributions(x, sim->kernel(), sim->radius(), n);
    for (int k = 0; k < 4; ++k) {
      // (The density is mass times the weight on both sides: its float product may round apart, 2e-6 relative.)
      EXPECT_TRUE(((*g[k] - *q[k]).abs() <= K / 65536.0f + 2e-6f * q[k]->abs() + 1e-6f).all()) << names[k] << ": GPU integers against the twin's";
      // The stated quantisation bound, on the twin: the integer sum against the float one.
      EXPECT_TRUE(((*q[k] - *e[k]).abs() <= K / 131072.0f + 2e-6f * e[k]->abs() + 1e-6f).all()) << names[k] << ": the bound of splatting_cpu.h";
    }
    EXPECT_GT(maxAbsDiff(*q[0], *e[0]), 0.0f) << "the fixed-point sum should differ from the float one by its rounding";
  }
  // The normalised grid: velocity where the weight passes the guard, 0 elsewhere, never NaN.
  const GridState grid = sim->readGrid();
  const GridState expected = normalise(gpu);
  EXPECT_EQ((!grid.u.isFinite()).count() + (!grid.v.isFinite()).count(), 0);
  EXPECT_LT(maxAbsDiff(grid.u, expected.u), 1e-5f);
  EXPECT_LT(maxAbsDiff(grid.v, expected.v), 1e-5f);
  EXPECT_TRUE((grid.density == gpu.density).all());
  EXPECT_TRUE((grid.weight == gpu.weight).all());
  EXPECT_GT((cpu.weight == 0).count(), 0) << "the test particles leave some cells empty: the guard must have work";
}

INSTANTIATE_TEST_SUITE_P(Methods, TwinTest,
                         ::testing::Values(Case{"rasterizer", "auto", "exponential", 3}, Case{"rasterizer", "auto", "cubic", 1.5f},
                                           Case{"rasterizer", "auto", "exponential", 3, "geometry"},
                                           Case{"rasterizer", "auto", "cubic", 5, "geometry"},
                                           Case{"rasterizer", "auto", "exponential", 6}, Case{"atomics", "float", "exponential", 3},
                                           Case{"atomics", "float", "cubic", 6}, Case{"atomics", "fixed", "exponential", 3},
                                           Case{"atomics", "fixed", "cubic", 1}, Case{"gather", "auto", "exponential", 3},
                                           Case{"gather", "auto", "cubic", 6}, Case{"gather", "auto", "exponential", 1},
                                           Case{"gather", "auto", "exponential", 2.5f}),
                         [](const auto& info) {
                           return info.param.method + (info.param.method == "rasterizer" ? "_" + info.param.quads : "") + "_" +
                                  info.param.atomics + "_" + info.param.kernel + "_r" +
                                  std::to_string(int(info.param.radius * 10));
                         });

TEST(Splat, HalfPrecisionStaysWithinHalfPrecisionOfTheDirectSum) {
  Fixture f({"precision=fp16", "motion=still"});
  auto sim = f.make();
  Points x, u;
  testParticles(sim->width(), &x, &u);
  sim->setParticles(x, u);
  for (Method m : {Method::Rasterizer, Method::Atomics, Method::Gather}) {
    sim->splat(m);
    const Splat gpu = sim->readSplat();
    const Splat cpu = splatDirect(x, u, 1.0f, sim->kernel(), sim->radius(), sim->width());
    // fp16 keeps 11 significant bits: each blend rounds to 2^-11 relative of the running sum, so
    // up to ~90 additions stay within ~2% of the largest partial sum; the atomics round once.
    const float scale = cpu.weight.abs().maxCoeff();
    EXPECT_LT(maxAbsDiff(gpu.weight, cpu.weight), 0.02f * scale) << name(m);
    EXPECT_GT(maxAbsDiff(gpu.weight, cpu.weight), 0.0f) << name(m) << ": fp16 storage should round something";
  }
}

// ---- determinism -------------------------------------------------------------------------

TEST(Splat, AFixedSeedGivesTheSameSplat) {
  for (const char* method : {"rasterizer", "atomics", "gather"})
    for (const char* atomics : {"fixed", "auto"}) {
      if (std::string(method) != "atomics" && std::string(atomics) == "fixed") continue;
      Fixture f({std::string("method=") + method, std::string("atomics=") + atomics});
      auto a = f.make(7), b = f.make(7), other = f.make(8);
      for (int s = 0; s < 5; ++s) a->step(), b->step(), other->step();
      EXPECT_TRUE((a->particles().positions() == b->particles().positions()).all()) << method;
      const Splat sa = a->readSplat(), sb = b->readSplat();
      const bool floatAtomics = std::string(method) == "atomics" && !a->fixedPoint();
      if (floatAtomics) {
        // Float atomics add in the order the threads arrive: the same terms, rounded in another
        // order, ~1e-7 relative each (the sums here are below 10).
        EXPECT_LT(maxAbsDiff(sa.weight, sb.weight), 1e-5f) << method << " " << atomics;
      } else {
        // Blending follows primitive order, the gather adds in a fixed order, integer sums have
        // no order: bit for bit.
        EXPECT_TRUE((sa.weight == sb.weight).all() && (sa.momentumU == sb.momentumU).all()) << method << " " << atomics;
      }
      EXPECT_GT(maxAbsDiff(sa.weight, other->readSplat().weight), 1e-2f) << "another seed, another jitter";
    }
}

// ---- the seeding and the move --------------------------------------------------------------

TEST(Seeding, ParticlesPerCellJitteredInsideTheShapes) {
  Fixture f({"particles_per_cell=3"});
  auto sim = f.make();
  const Points x = sim->particles().positions();
  // The default shape is Zalesak's slotted disk: every particle must be in it.
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const double dx = x(p, 0) - 0.5, dy = x(p, 1) - 0.75;
    ASSERT_LE(dx * dx + dy * dy, 0.15 * 0.15 + 1e-6) << p;
    ASSERT_FALSE(std::abs(dx) < 0.025 - 1e-6 && x(p, 1) < 0.85 - 1e-6) << p << " in the slot";
  }
  // 3 per cell over the disk's area less the slot (~0.0580 of the unit square) on 64^2 cells.
  EXPECT_NEAR(double(x.rows()), 3 * 0.0580 * 64 * 64, 0.04 * 3 * 0.0580 * 64 * 64);
  EXPECT_LE(particlesPerCellMax(x, 64), 3);
  EXPECT_EQ(particlesInDomain(x), x.rows());
}

TEST(Move, OneStepMatchesTheTwinThroughChapter01sVelocity) {
  Fixture f({"flow=vortex", "cfl=2"});
  auto sim = f.make();
  Points x = sim->particles().positions(), u = sim->particles().velocities();
  sim->step();
  const auto vel = sf::cpu::splitChannels(sim->velocityField().download(), 64, 64, 2);
  moveParticles(x, u, {vel[0], vel[1]}, float(sim->dt()), 64);
  // The same fp32 arithmetic in the same order; a fused multiply-add moves a position of <= 64
  // cells by an ulp (~4e-6 cells, ~6e-8 domain), and bilinear sampling passes that on scaled by
  // the velocity's slope: well under 1e-6 in domain units.
  EXPECT_LT((sim->particles().positions() - x).abs().maxCoeff(), 1e-6f);
  EXPECT_LT((sim->particles().velocities() - u).abs().maxCoeff(), 1e-5f);
  EXPECT_GT((sim->particles().velocities()).abs().maxCoeff(), 0.1f) << "the vortex moved them";
}

// ---- live switches and missing features ----------------------------------------------------

TEST(Methods, SwitchLiveKeepingTheParticlesAndListingTheirPass) {
  Fixture f({"motion=still"});
  auto sim = f.make();
  sim->step();
  EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"splat rasterizer", "normalise"}));
  const Splat before = sim->readSplat();
  f.params.set("method", "atomics");
  sim->step();
  EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"splat atomics", "normalise"}));
  EXPECT_LT(maxAbsDiff(sim->readSplat().weight, before.weight), 1e-4f) << "the same particles, splatted the other way";
  f.params.set("motion", "flow");
  sim->step();
  EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"velocity", "move", "splat atomics", "normalise"}));
  f.params.set("motion", "still");
  f.params.set("method", "gather");
  sim->step();
  EXPECT_EQ(sim->passes().names(), (std::vector<std::string>{"splat gather", "normalise"}));
  const Splat direct = splatDirect(sim->particles().positions(), sim->particles().velocities(), 1.0f, sim->kernel(), sim->radius(), 64);
  EXPECT_LT(maxAbsDiff(sim->readSplat().weight, direct.weight), 1e-4f) << "the gather splat of the particles as the flow left them";
}

TEST(Methods, AtomicsAndGatherNeedOpenGL43AndSaySo) {
  Fixture f({"method=atomics"});
  sf::gl::ContextInfo old = sf::test::context().info();
  old.major = 4, old.minor = 1, old.version = "4.1 (pretend)";
  try {
    Splatting sim({f.params, f.shaders, f.scene, 1, old});
    FAIL() << "method=atomics built on an OpenGL 4.1 context";
  } catch (const sf::app::UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("OpenGL 4.3"), std::string::npos) << e.what();
  }
  f.params.set("method", "gather");
  EXPECT_THROW(Splatting({f.params, f.shaders, f.scene, 1, old}), sf::app::UsageError);
  // Chosen live on such a context, it is refused with a notice and the rasterizer goes on.
  f.params.set("method", "rasterizer");
  Splatting sim({f.params, f.shaders, f.scene, 1, old});
  f.params.set("method", "atomics");
  sim.step();
  EXPECT_EQ(sim.method(), Method::Rasterizer);
  EXPECT_NE(sim.status().find("method=atomics is off"), std::string::npos) << sim.status();
}

TEST(Methods, AutoIsTheGatherWhereThereAreComputeShadersElseTheRasterizer) {
  // Chapter 04 starts on the paper's rasterizer; the chapters after it pass "auto".
  Fixture f;
  EXPECT_EQ(f.params.choice("method"), "rasterizer");
  f.params.set("method", "auto");
  const splatting::AtomicsSupport here = splatting::atomicsSupport(sf::test::context().info());
  splatting::AtomicsSupport none;  // an OpenGL 4.1 context: no compute
  EXPECT_EQ(splatting::chosenMethod(f.params, none), Method::Rasterizer);
  EXPECT_EQ(splatting::chosenMethod(f.params, here), here.compute ? Method::Gather : Method::Rasterizer);
  EXPECT_EQ(splatting::methodLabel(f.params, Method::Gather), "gather (auto)");
  f.params.set("method", "atomics");
  EXPECT_EQ(splatting::chosenMethod(f.params, here), Method::Atomics) << "a method named is the method run";
  EXPECT_EQ(splatting::methodLabel(f.params, Method::Atomics), "atomics");

  // auto on an OpenGL 4.1 context builds the rasterizer, and the status line says so.
  f.params.set("method", "auto");
  sf::gl::ContextInfo old = sf::test::context().info();
  old.major = 4, old.minor = 1, old.version = "4.1 (pretend)";
  Splatting sim({f.params, f.shaders, f.scene, 1, old});
  EXPECT_EQ(sim.method(), Method::Rasterizer);
  sim.step();
  EXPECT_EQ(sim.method(), Method::Rasterizer);
  EXPECT_NE(sim.status().find("splat rasterizer (auto)"), std::string::npos) << sim.status();
  if (here.compute) {
    Splatting gathering({f.params, f.shaders, f.scene, 1, sf::test::context().info()});
    EXPECT_EQ(gathering.method(), Method::Gather);
    EXPECT_EQ(gathering.passes().names(), (std::vector<std::string>{"velocity", "move", "splat gather", "normalise"}));
  }
}

TEST(Fields, DumpNamesAndShapes) {
  Fixture f;
  auto sim = f.make();
  const auto fields = sim->fields();
  std::vector<std::string> names;
  for (const auto& a : fields) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"density", "u", "v", "weight", "particles_x", "particles_u"}));
  EXPECT_EQ(fields[4].shape, (std::vector<size_t>{sim->particles().size(), 2}));
  EXPECT_EQ(fields[4].axes, "particle,component");
  EXPECT_EQ(sim->splatField().spec().name, "splat");
  EXPECT_EQ(sim->gridField().spec().name, "grid");
}
