// Chapter 05 against answers that do not come from its code: a pool at rest stays at rest, the
// particles stay in the box whatever is thrown at them, the grid's mass is the particles' mass,
// PIC loses more energy than FLIP, density pressure keeps particles from clumping, a seed
// reproduces a run, and the dam break's surge front follows Martin & Moyce's experiment (1952).
// The twin tests check that the GPU does what pic_flip_cpu.cpp does; these check the physics of
// both, so a mistake made alike in a pass and its twin (mutants.toml, section "physics") is
// caught here.
//
// Every measure is computed here from the particles read back (positions, velocities), not from
// the chapter's stats, except where a test checks that a stat agrees with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "app/session.h"
#include "pic_flip.h"
#include "support/chapter_run.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using namespace pic_flip;

namespace {

constexpr double kG = 9.81;  // the chapter's default gravity, domain/s^2
constexpr double kA = 0.25;  // dam_break_small's column: width a, height 2a, on the left wall

// The pressure every test runs with: the paper's equation of state, P = k max(rho / rho0 - 1, 0)
// (its eq. 4 with gamma = 1, which §3.4 says the liquid uses too), i.e. chapter 02's eos form with
// its clamp. Without the clamp (the literal -k grad(rho) of §3.4's update, `pressure = paper`)
// the liquid is a gas: its free surface is pushed outwards by the density's fall to zero there,
// a drop in mid-air bursts at ~20 domain/s within 10 ms and a pool fills the whole box
// (measured; the report to the lead gives the numbers).
// rho0 = 1, the density a uniform fill splats by the chapter's units (liquidMass), not the
// estimate from the first splat (rest_density = initial), which the surface cells pull below 1
// (0.91 for a disk of radius 10 cells): the liquid then starts above its rest density and bursts.
const std::vector<std::string> kLiquidPressure = {"pressure=eos", "pressure_clamp=true", "rest_density=manual", "rho0=1"};

// The scene a Liquid runs: "file:" and a chapter file's path, or the scene's text.
sf::app::Scene liquidScene(const std::string& sceneText) {
  if (sceneText.rfind("file:", 0) == 0) return sf::app::Scene::load(sceneText.substr(5));
  return sf::app::Scene::load(sf::test::scratchFile("scene.toml", sceneText));
}
std::vector<std::string> withLiquidPressure(const std::vector<std::string>& sets) {
  std::vector<std::string> all = kLiquidPressure;
  all.insert(all.end(), sets.begin(), sets.end());
  return all;
}

// Chapter 05 as its program runs it (sf::test::ChapterRun): the scene (a file of the chapter's,
// or the text given), then kLiquidPressure and `sets` as --set would.
struct Liquid : sf::test::ChapterRun<PicFlip> {
  Liquid(const std::string& sceneText, const std::vector<std::string>& sets, std::uint64_t seed = 1)
      : ChapterRun(pic_flip::chapter(), liquidScene(sceneText), withLiquidPressure(sets), seed) {}
  Points x() { return sim().particles().positions(); }
  Points u() { return sim().particles().velocities(); }
};

std::string chapterScene(const std::string& name) { return "file:chapters/05_pic_flip_liquid/scenes/" + name; }

double meanHeight(const Points& x) { return x.col(1).cast<double>().mean(); }
double maxSpeed(const Points& u) {
  return u.rows() ? std::sqrt(double((u.col(0).square() + u.col(1).square()).maxCoeff())) : 0.0;
}
// The most particles in one cell, counted here (cells of 1/n).
long mostInOneCell(const Points& x, int n) {
  std::vector<long> count(size_t(n) * n, 0);
  long most = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) {
    const int i = std::clamp(int(std::floor(double(x(p, 0)) * n)), 0, n - 1);
    const int j = std::clamp(int(std::floor(double(x(p, 1)) * n)), 0, n - 1);
    most = std::max(most, ++count[size_t(j) * n + i]);
  }
  return most;
}
// Mechanical energy per unit particle mass, summed over particles: 1/2 |u|^2 + g y. Written here
// (not particleKineticEnergy / potentialEnergy), so a gravity changed alike in the forces and in
// the twin's energies would still show.
double energyPerMass(const Points& x, const Points& u, double g) {
  double e = 0;
  for (Eigen::Index p = 0; p < x.rows(); ++p) e += 0.5 * (double(u(p, 0)) * u(p, 0) + double(u(p, 1)) * u(p, 1)) + g * x(p, 1);
  return e;
}
// The fastest the splat's grid moves where the liquid is (weight above half a particle's peak):
// the flow itself, without the noise each FLIP particle carries in its own velocity.
double liquidGridSpeed(const GridState& g) {
  double most = 0;
  for (Eigen::Index j = 0; j < g.weight.rows(); ++j)
    for (Eigen::Index i = 0; i < g.weight.cols(); ++i)
      if (g.weight(j, i) > 0.5f) most = std::max(most, std::hypot(double(g.u(j, i)), double(g.v(j, i))));
  return most;
}

// The 99th percentile (nearest rank) of x over the particles lower than `band`: the surge front,
// written here from its definition (surgeFront's comment), to check the chapter's measure too.
double frontHere(const Points& x, double band) {
  std::vector<double> low;
  for (Eigen::Index p = 0; p < x.rows(); ++p)
    if (x(p, 1) < band) low.push_back(x(p, 0));
  if (low.empty()) return 0;
  std::sort(low.begin(), low.end());
  const size_t rank = size_t(std::ceil(0.99 * double(low.size())));
  return low[std::max<size_t>(rank, 1) - 1];
}

// Every particle strictly inside the box: none beyond a wall, none on one (where half its splat
// would fall outside the grid; the move keeps them kWallGap cells off).
bool strictlyInside(const Points& x) {
  return ((x.col(0) > 0.0f) && (x.col(0) < 1.0f) && (x.col(1) > 0.0f) && (x.col(1) < 1.0f)).all();
}

// What every step of a hard case must keep: all particles there, inside [0, 1]^2, finite, and no
// faster than `speedBound`. Returns the fastest speed seen.
double checkEveryStep(Liquid& l, int steps, double speedBound, const std::string& what) {
  const Eigen::Index n0 = Eigen::Index(l.sim().particles().size());
  double fastest = 0;
  for (int s = 0; s < steps; ++s) {
    l.step();
    const Points x = l.x(), u = l.u();
    EXPECT_EQ(x.rows(), n0) << what << ": step " << s;
    const bool inside = strictlyInside(x);
    const bool finite = x.isFinite().all() && u.isFinite().all() && std::isfinite(l.sim().dt());
    const double v = maxSpeed(u);
    fastest = std::max(fastest, v);
    if (!inside || !finite || !(v <= speedBound)) {
      ADD_FAILURE() << what << ": at step " << s << " (t = " << l.sim().time() << " s) " << (inside ? "" : "a particle left the box; ")
                    << (finite ? "" : "non-finite values; ") << "max speed " << v << " (bound " << speedBound << ")";
      return fastest;
    }
    // The chapter's own count agrees (checked every 50 steps: diagnose reads the grid back too).
    if (s % 50 == 0) {
      EXPECT_EQ(l.stat("particles_in_domain"), double(n0)) << what << ": step " << s;
    }
  }
  return fastest;
}

}  // namespace

// ---- a pool at rest ---------------------------------------------------------------------------

namespace {
// A pool of depth H = 0.25 over the whole floor, 32^2, 8 particles a cell (2,048 particles).
constexpr double kPoolDepth = 0.25;
const char* kPool = "[params]\nresolution = 32\nparticles_per_cell = 8\n"
                    "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.125\nwidth = 1.0\nheight = 0.25\n";
}  // namespace

// Seeded at rest with uniform density, the pool squeezes itself to its hydrostatic state and
// rings with sound waves that the PIC share damps. After 1 s it must be still, judged over the
// next 0.5 s (measured values printed; those of this code in the comments):
//  - the grid's velocity where the liquid is, below 0.1 sqrt(g H): a gravity wave one cell high
//    moves the liquid at about (dx / H) sqrt(g H) = 0.125 sqrt(g H) here (measured 0.05);
//  - every particle's own velocity below 0.25 sqrt(g H): a FLIP particle keeps a noise of its
//    own (each step adds the grid's change to it; only the 5 % PIC share pulls it back to the
//    grid's), measured at most 0.18, median 0.03 sqrt(g H);
//  - its mean height within 2 % of the seeding's H / 2: the hydrostatic squeeze (g H / (2 c^2)
//    = 0.6 % with c^2 = k / rho0 = 200) and the surface cells below rho0, where the clamped
//    pressure lets the particles close up, lower it (measured -1.3 %); without rho_walls the
//    pool is drawn into the floor and sits 24 % lower;
//  - no drift: the mean heights over [1, 1.25) s and [1.25, 1.5) s within 0.1 % of H of each
//    other (measured 2e-5 H; a pool that leaks into the walls or loses its pressure sinks by
//    cells, 12 % of H each);
//  - no clumping: no cell holds more than 3 particles_per_cell. At 8 a cell the largest of 256
//    Poisson counts is about 16 (2 ppc); the clamp leaves the surface layer, below rho0, with no
//    pressure to spread them further (measured 20, one cell under the surface); without rho_walls
//    47, packed along the floor.
TEST(PicFlipPhysics, SettledPoolStaysSettledAndDoesNotClump) {
  Liquid l(kPool, {});
  const double scale = std::sqrt(kG * kPoolDepth);
  const int ppc = int(l.params.number("particles_per_cell"));
  const size_t n0 = l.sim().particles().size();
  l.runUntil(1.0);
  double sumA = 0, sumB = 0, fastest = 0, gridFastest = 0;
  long countA = 0, countB = 0, clump = 0;
  while (l.sim().time() < 1.5) {
    l.step();
    if (l.sim().steps() % 5) continue;  // every 5th step (5 ms apart): the read-backs cost more than the steps
    const Points x = l.x(), u = l.u();
    const double h = meanHeight(x);
    if (l.sim().time() < 1.25) sumA += h, ++countA;
    else sumB += h, ++countB;
    fastest = std::max(fastest, maxSpeed(u));
    gridFastest = std::max(gridFastest, liquidGridSpeed(l.sim().readGrid()));
    clump = std::max(clump, mostInOneCell(x, l.n()));
  }
  ASSERT_GT(countA, 0);
  ASSERT_GT(countB, 0);
  const double drift = sumB / countB - sumA / countA;
  std::printf("[   INFO   ] settled pool: grid speed %.3g sqrt(gH); particles' max speed %.3g (%.3g sqrt(gH)), mean height %.6f -> %.6f (drift %.3g H), "
              "most in a cell %ld (%d per cell seeded)\n",
              gridFastest / scale, fastest, fastest / scale, sumA / countA, sumB / countB, drift / kPoolDepth, clump, ppc);
  EXPECT_LT(fastest, 0.25 * scale) << "the settled pool's particles still move";
  EXPECT_LT(gridFastest, 0.1 * scale) << "the settled pool's grid still moves";
  // Its mean height against the seeding's, H / 2: the hydrostatic squeeze lowers it by about
  // g H / (2 k) of H / 2 ... a few tenths of a per cent with k = 200 (1 % allowed). A pool drawn
  // into the floor (no rho_walls) or compressed by a wrong pressure sits lower by a cell or more
  // (1/32 = 12 % of H).
  EXPECT_NEAR(sumB / countB, kPoolDepth / 2, 0.02 * kPoolDepth / 2) << "the settled pool is not at its hydrostatic height";
  EXPECT_LT(std::abs(drift), 1e-3 * kPoolDepth) << "the settled pool's mean height drifts";
  EXPECT_LE(clump, 3 * ppc) << "particles clump";
  EXPECT_EQ(l.sim().particles().size(), n0);
  EXPECT_EQ(long(l.stat("particles_per_cell_max")), mostInOneCell(l.x(), l.n())) << "the stats column counts otherwise";
}

// ---- hard cases: nothing leaves the box -------------------------------------------------------

// A drop thrown down at 10 domain/s (0.06 s to reach the pool) into a pool 3 cells deep, 5,000
// steps at 32^2 (about 5 s: the splash, the sloshing, the settling). Speed bound sqrt(10 k) = 45
// domain/s: three times the sound speed sqrt(k / rho0) = 14 and four times the impact's speed
// (sqrt(10^2 + 2 g 0.5) = 10.5), far below what an unstable step reaches (it grows without
// bound within a few steps). Measured: 13.5.
TEST(PicFlipPhysics, HardCaseFastDropIntoShallowPool) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 4\n"
           "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.05\nwidth = 1.0\nheight = 0.1\n"
           "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.7\nradius = 0.12\n",
           {});
  // The drop's particles (those above the pool) thrown down: the scene's shapes carry no velocity.
  const Points x = l.x();
  Points u = Points::Zero(x.rows(), 2);
  for (Eigen::Index p = 0; p < x.rows(); ++p)
    if (x(p, 1) > 0.3f) u(p, 1) = -10;
  l.sim().setParticles(x, u);
  const double bound = std::sqrt(10 * l.params.number("k"));
  const double fastest = checkEveryStep(l, 5000, bound, "fast drop");
  std::printf("[   INFO   ] fast drop: %ld steps to t = %.3f s, fastest %.3g domain/s (bound %.3g)\n", l.sim().steps(),
              l.sim().time(), fastest, bound);
}

namespace {

// The dam break of 32^2 with `set`, 600 steps, each within sqrt(10 k) (checkEveryStep); `what`
// names the case in the failures and the line printed.
void expectDamBreakWithinSpeedBound(const std::string& set, const std::string& what) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 8\n"
           "[[shape]]\nkind = \"box\"\nx = 0.125\ny = 0.25\nwidth = 0.25\nheight = 0.5\n",
           {set});
  const double bound = std::sqrt(10 * l.params.number("k"));
  const double fastest = checkEveryStep(l, 600, bound, what);
  std::printf("[   INFO   ] %s: t = %.3f s, fastest %.3g domain/s\n", what.c_str(), l.sim().time(), fastest);
}

}  // namespace

// The step at the acoustic limit itself (safety 1: dt = dx / c, c at the densest cell): the
// dam break of 32^2 for 600 steps (0.7 s: the surge reaches the far wall). Bound as above
// (measured 6.3).
TEST(PicFlipPhysics, HardCaseStepAtTheAcousticLimit) { expectDamBreakWithinSpeedBound("safety=1", "safety 1"); }

// Gravity 10 x (98.1 domain/s^2) on the same dam break: the column hits the far wall in about
// 0.1 s. 600 steps (0.3 s). Bound: sqrt(10 k) again; the free fall over the whole box, sqrt(2 g) =
// 14 domain/s, is within it (measured 16).
TEST(PicFlipPhysics, HardCaseTenTimesGravity) { expectDamBreakWithinSpeedBound("gravity=98.1", "gravity 10x"); }

// 512 particles in one cell (64 times the fill; rho0 = 1): the splat sees a spike of density
// rho_max ~ 7 that the pressure throws apart, and the auto step follows. They must spread, stay
// in the box and finite. Bound: the EOS (gamma = 1) is that of an isothermal gas down to rho0,
// where the clamp stops pushing, and a gas expanding from rho_max to rho0 reaches c ln(rho_max /
// rho0) (the simple rarefaction wave; c = sqrt(k / rho0) = 14: 28 domain/s for rho_max = 7.25,
// measured 31); twice that plus the free fall through the box, sqrt(2 g).
TEST(PicFlipPhysics, HardCaseAllParticlesInOneCell) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 8\nrest_density = \"manual\"\nrho0 = 1\n"
           "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 0.25\nheight = 0.25\n",
           {});
  const int n = l.n();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> in(0, 1);
  Points x(512, 2), u = Points::Zero(512, 2);
  for (int p = 0; p < 512; ++p) x(p, 0) = (16 + in(rng)) / float(n), x(p, 1) = (16 + in(rng)) / float(n);
  l.sim().setParticles(x, u);
  l.step();
  const double rhoMax = double(l.sim().readGrid().density.maxCoeff());
  const double c = std::sqrt(l.params.number("k") / l.params.number("rho0"));
  const double bound = 2 * c * std::log(rhoMax / l.params.number("rho0")) + std::sqrt(2 * kG);
  const double fastest = checkEveryStep(l, 600, bound, "one cell");
  const long most = mostInOneCell(l.x(), n);
  std::printf("[   INFO   ] one cell: rho_max %.3g, t = %.3f s, fastest %.3g domain/s (bound %.3g), most in a cell at the end %ld\n",
              rhoMax, l.sim().time(), fastest, bound, most);
  // They spread: after 600 steps no cell holds a quarter of them.
  EXPECT_LT(most, 128) << "the clump did not spread";
}

// Particles placed on the walls and in the corners (the limit of what setParticles accepts),
// thrown at the walls at 20 domain/s: after one step each is off the wall, strictly inside the
// box (the move's clamp keeps kWallGap cells; a clamp to [0, 1] itself would leave them on it).
TEST(PicFlipPhysics, ParticlesOnTheWallsAreMovedOffThem) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 8\nrest_density = \"manual\"\nrho0 = 1\n"
           "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 0.25\nheight = 0.25\n",
           {});
  const float on[8][4] = {{0, 0.5f, -20, 0}, {1, 0.5f, 20, 0}, {0.5f, 0, 0, -20}, {0.5f, 1, 0, 20},
                          {0, 0, -20, -20},  {1, 1, 20, 20},   {0, 1, -20, 20},   {1, 0, 20, -20}};
  Points x(8, 2), u(8, 2);
  for (int p = 0; p < 8; ++p) x(p, 0) = on[p][0], x(p, 1) = on[p][1], u(p, 0) = on[p][2], u(p, 1) = on[p][3];
  l.sim().setParticles(x, u);
  for (int s = 0; s < 3; ++s) {
    l.step();
    const Points after = l.x();
    ASSERT_EQ(after.rows(), 8);
    for (int p = 0; p < 8; ++p)
      EXPECT_TRUE(after(p, 0) > 0 && after(p, 0) < 1 && after(p, 1) > 0 && after(p, 1) < 1)
          << "step " << s << ": particle " << p << " from (" << on[p][0] << ", " << on[p][1] << ") is at (" << after(p, 0) << ", "
          << after(p, 1) << ")";
  }
}

// ---- the move: the midpoint rule ------------------------------------------------------------

// The box filled (32^2, 8 a cell), no gravity, every particle given a solid rotation about the
// centre, omega = 100 rad/s, and one step of dt = 0.002 s (omega dt = a = 0.2): the splat of a
// linear velocity is that velocity (up to the seeding's jitter, which averages out over the
// ring), the uniform fill has no pressure gradient away from the walls, so each particle moves
// through a solid rotation. Exactly, a rotation keeps every radius. Euler's step x + dt u(x)
// multiplies r^2 by 1 + a^2 (+4 %); the midpoint rule's by 1 + a^4 / 4 (+0.04 %). Over the
// ring 0.1 < r < 0.3 (its splat 3 cells from the walls), the mean of r'^2 / r^2 - 1 must be below
// 1 % (a quarter of Euler's growth, 25 x the midpoint's: room for the splat's noise).
TEST(PicFlipPhysics, TheMoveFollowsASolidRotationToSecondOrder) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 8\n"
           "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 1.0\nheight = 1.0\n",
           {"gravity=0", "timestep=manual", "dt=0.002"});
  const double omega = 100, a = omega * 0.002;
  const Points x0 = l.x();
  Points u(x0.rows(), 2);
  for (Eigen::Index p = 0; p < x0.rows(); ++p) u(p, 0) = float(-omega * (x0(p, 1) - 0.5)), u(p, 1) = float(omega * (x0(p, 0) - 0.5));
  l.sim().setParticles(x0, u);
  l.step();
  ASSERT_NEAR(l.sim().dt(), 0.002, 1e-9);
  const Points x1 = l.x();
  double growth = 0;
  long ring = 0;
  for (Eigen::Index p = 0; p < x0.rows(); ++p) {
    const double r0 = std::hypot(x0(p, 0) - 0.5, x0(p, 1) - 0.5);
    if (r0 < 0.1 || r0 > 0.3) continue;
    growth += (std::pow(x1(p, 0) - 0.5, 2) + std::pow(x1(p, 1) - 0.5, 2)) / (r0 * r0) - 1, ++ring;
  }
  ASSERT_GT(ring, 1000);
  growth /= double(ring);
  std::printf("[   INFO   ] solid rotation, one step of omega dt = %.2f: mean r^2 grew by %.3g (midpoint %.3g, Euler %.3g)\n", a, growth,
              std::pow(a, 4) / 4, a * a);
  EXPECT_LT(std::abs(growth), 0.01) << "the move is not second order (Euler's growth is " << a * a << ")";
}

// ---- mass -------------------------------------------------------------------------------------

// A drop in mid-air (disk of radius 0.15 at y = 0.65, 32^2, 8 a cell): until its bottom comes
// within the kernel's radius (3 cells) of the floor, no splat is cut by a wall, and the grid's
// mass sum rho dx^2 is the particles' mass, N m (kernel integral) dx^2 = N dx^2 / particles_per_
// cell, up to the lattice's quadrature of each particle's kernel (the sum of W over the cell
// centres against its integral: within 0.7 % at radius 3 wherever the particle sits in its cell,
// and these errors average over the particles; 1 % allowed, measured 1.3e-4). The particle count
// is exact. Near a wall the splat loses each disk's share outside the box: a pool 8 cells deep
// on the floor splats 0.2305 of its particles' 0.25 (0.63 cells of its depth, printed). rho_walls
// stands in for that share in the forces only (so the walls push as the missing liquid would);
// no particle carries it, so it is not the liquid's mass and is not counted.
TEST(PicFlipPhysics, SplattedMassIsTheParticlesMassAwayFromWalls) {
  Liquid l("[params]\nresolution = 32\nparticles_per_cell = 8\n"
           "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.65\nradius = 0.15\n",
           {});
  const int n = l.n();
  const double dx = 1.0 / n;
  const size_t n0 = l.sim().particles().size();
  const double expected = double(n0) * dx * dx / l.params.number("particles_per_cell");
  // The fall of its bottom from y = 0.5 to 4 cells above the floor (the kernel's 3 and one for
  // the surface's spread): sqrt(2 (0.5 - 4 dx) / g) = 0.28 s.
  const double tEnd = std::sqrt(2 * (0.5 - 4 * dx) / kG);
  double worst = 0;
  while (l.sim().time() < tEnd) {
    l.step();
    const double gridMass = l.sim().readGrid().density.cast<double>().sum() * dx * dx;
    worst = std::max(worst, std::abs(gridMass / expected - 1));
    ASSERT_EQ(l.sim().particles().size(), n0);
  }
  EXPECT_LT(worst, 0.01) << "the grid's mass is not the particles' mass";
  EXPECT_EQ(l.stat("particles_in_domain"), double(n0));
  EXPECT_NEAR(l.sim().diagnose().mass / expected, 1, 0.01) << "the stats' mass";
  std::printf("[   INFO   ] mid-air drop: %zu particles, grid mass within %.3g of N dx^2 / ppc over %.3f s\n", n0, worst,
              l.sim().time());
  // Resting on the floor, the wall cuts: the mass the pool shows, for the comment above.
  Liquid pool(kPool, {});
  pool.step();
  const double pdx = 1.0 / pool.n();
  const double poolMass = pool.sim().readGrid().density.cast<double>().sum() * pdx * pdx;
  const double poolExpected = double(pool.sim().particles().size()) * pdx * pdx / pool.params.number("particles_per_cell");
  std::printf("[   INFO   ] pool on the floor: grid mass %.4f of the particles' %.4f (%.2f cells of depth missing)\n", poolMass,
              poolExpected, (poolExpected - poolMass) / pdx);
  EXPECT_LT(poolMass, poolExpected) << "a splat cut by the walls cannot hold all the particles' mass";
}

// ---- PIC against FLIP -------------------------------------------------------------------------

// The dam break (dam_break_small at 32^2) for 0.5 s (the surge hits the far wall, climbs it and
// falls back): the mechanical energy sum 1/2 |u_p|^2 + g y_p per unit mass, lost by pure PIC
// (r = 1) and by the paper's r = 0.05, as a share of the energy the column can give: its initial
// energy less that of the same area at rest as a layer over the floor (depth 2 a^2, mean height
// a^2). PIC replaces every particle's velocity by the grid's, averaged over the kernel's disk
// every step: a numerical viscosity FLIP avoids, keeping its own velocity and taking only the
// grid's change. Both lose much (the impact on the far wall, the splat's smoothing, the walls'
// clamp); PIC must lose at least 10 % of the available energy more than r = 0.05 (measured: 67 %
// against 50 %; printed). A blend with r and 1 - r swapped makes "r = 1" pure FLIP and "r = 0.05"
// nearly PIC, and the order flips.
TEST(PicFlipPhysics, PurePicLosesMoreEnergyThanFlip) {
  double loss[2];
  const char* rs[2] = {"r=1", "r=0.05"};
  const double restHeight = kA * kA;  // the column's area 2 a^2 as a layer of depth 2 a^2 over the floor
  for (int k = 0; k < 2; ++k) {
    Liquid l(chapterScene("dam_break_small.toml"), {"resolution=32", rs[k]});
    const Points x0 = l.x();
    const double e0 = energyPerMass(x0, l.u(), kG);
    const double available = e0 - double(x0.rows()) * kG * restHeight;
    l.runUntil(0.5);
    loss[k] = (e0 - energyPerMass(l.x(), l.u(), kG)) / available;
  }
  std::printf("[   INFO   ] energy lost over 0.5 s, of the available: pure PIC %.3f, r = 0.05 %.3f\n", loss[0], loss[1]);
  EXPECT_GT(loss[1], 0) << "r = 0.05 gained energy";
  EXPECT_LT(loss[0], 1) << "pure PIC lost more than the column had to give";
  EXPECT_GT(loss[0], loss[1] + 0.1) << "pure PIC did not lose measurably more than r = 0.05";
}

// ---- determinism --------------------------------------------------------------------------------

// The rasterizer splat adds in primitive order (the blending order GL defines), so a run is a
// function of its seed: the same seed gives the same positions bit for bit after 100 steps, a
// different seed (another jitter of the seeding) does not.
TEST(PicFlipPhysics, FixedSeedReproducesARunBitForBit) {
  const std::vector<std::string> sets = {"method=rasterizer", "resolution=32"};
  auto run = [&](std::uint64_t seed) {
    Liquid l(chapterScene("dam_break_small.toml"), sets, seed);
    for (int s = 0; s < 100; ++s) l.step();
    return l.x();
  };
  const Points a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.rows(), b.rows());
  EXPECT_TRUE((a == b).all()) << "the same seed gave another run";
  EXPECT_FALSE(a.rows() == c.rows() && (a == c).all()) << "another seed gave the same run";
}

// ---- the dam break against Martin & Moyce (1952) ------------------------------------------------

namespace {
// Their figure 3 for n^2 = 2 (validation.md): T = t sqrt(2 g / a), Z = x_front / a. The box is 4a
// wide, so only the points with Z < 3.5 (the front half a column short of the far wall, before
// it piles up there) are compared.
struct MartinMoyce {
  double T, Z;
};
const MartinMoyce kMartinMoyce[] = {{0.832, 1.217}, {1.219, 1.474}, {1.997, 2.292}, {2.547, 2.995}, {3.345, 4.134}};
}  // namespace

// dam_break_small (64^2, a = 0.25, 8 particles a cell), stepped to each of the table's times; the
// front measured as the chapter documents it (surgeFront, band a/4) and here from its definition.
// Tolerance 10 % of Z: the front is known to a cell or so at 64^2 (1/64 = 6 % of a, so 5 % of Z
// at the first point, 2 % at the last); the model has no friction on the floor and no gate to
// lift (both slow the experiment's front, most at early times), and published WCSPH and MPS
// dam breaks run ahead of Martin & Moyce by 5-10 % for the same reasons. Measured at 64^2: +2.0,
// +3.8, +1.0, -0.8 % (printed). Gravity counted twice puts Z sqrt(2) = 41 % ahead at the same T;
// the unclamped paper form (a gas) reaches the far wall by T = 0.8 (Z = 3.96 against 1.22).
TEST(PicFlipPhysics, DamBreakFrontFollowsMartinAndMoyce) {
  Liquid l(chapterScene("dam_break_small.toml"), {});
  ASSERT_EQ(l.n(), 64);
  const double scale = std::sqrt(2 * l.params.number("gravity") / kA);
  for (const auto& m : kMartinMoyce) {
    if (m.Z > 3.5) continue;
    l.runUntil(m.T / scale);
    const Points x = l.x();
    const double T = l.sim().time() * scale;
    const double z = frontHere(x, kA / 4) / kA;
    EXPECT_NEAR(surgeFront(x, kA / 4), frontHere(x, kA / 4), 1e-6) << "surgeFront is not the 99th percentile";
    std::printf("[   INFO   ] dam break: T = %.3f  Z = %.3f  (Martin & Moyce %.3f, %+.1f %%)\n", T, z, m.Z, 100 * (z / m.Z - 1));
    EXPECT_NEAR(z, m.Z, 0.1 * m.Z) << "at T = " << T;
  }
}
