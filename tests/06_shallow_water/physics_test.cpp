// Chapter 06 against answers that do not come from its code: a lake at rest over uneven ground
// stays at rest (the well-balanced test), the particles carry the water's volume and the grid
// shows it, a small wave runs at sqrt(g H), the dam breaks follow Ritter's (dry bed) and
// Stoker's (wet bed) exact solutions, and the hard cases (a slope drying out, a wall of water
// thrown at a wall, the largest force for 2,000 steps) stay finite and in the box.
// The twin tests check that the GPU does what shallow_water_cpu.cpp does; these check the physics
// of both, so a mistake made alike in a pass and its twin (mutants.toml, section "physics") is
// caught here.
//
// Every measure is computed here from what the solver reads back (its height, velocity and
// particles), not from the chapter's stats, except where a test checks that a stat agrees. The
// exact dam breaks are the closed forms of shallow_water_cpu.h (ritter, stoker: the formulas of
// book/reference/validation.md, which twin_test.cpp checks against their own conditions);
// ritter_dry_bed.py writes Ritter out again, independently, for the outside check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/session.h"
#include "shallow_water.h"
#include "support/chapter_run.h"
#include "support/gl_environment.h"
#include "support/run_command.h"

using namespace shallow_water;

namespace {

constexpr double kG = 9.81;  // the chapter's default gravity, domain/s^2
constexpr double kWet = 1e-3;  // a cell wetter than this (domain units) holds water

// Chapter 06 as its program runs it (sf::test::ChapterRun), on the scene text given.
struct Pond : sf::test::ChapterRun<ShallowWater> {
  Pond(const std::string& sceneText, const std::vector<std::string>& sets, std::uint64_t seed = 1)
      : ChapterRun(shallow_water::chapter(), sf::app::Scene::load(sf::test::scratchFile("scene.toml", sceneText)), sets, seed) {}
  bool particles() { return sim().variant() == Variant::Particles; }
  double dx() { return sim().dx(); }
};

const char* variantName(Variant v) { return v == Variant::Particles ? "particles" : "eulerian"; }
std::string solverSet(Variant v) { return std::string("solver=") + variantName(v); }

// The mean of h over the rows [j0, j1) at each column: the profile along x of a flow that is the
// same along y.
std::vector<double> rowMean(const Grid& h, int j0, int j1) {
  std::vector<double> mean(size_t(h.cols()), 0.0);
  for (int j = j0; j < j1; ++j)
    for (Eigen::Index i = 0; i < h.cols(); ++i) mean[size_t(i)] += double(h(j, i)) / (j1 - j0);
  return mean;
}
// The middle half of the rows: the dam breaks are one-dimensional there, away from the side
// walls (whose cut of the kernel the wall correction restores only for uniform water).
std::vector<double> middleRows(const Grid& h) {
  const int n = int(h.rows());
  return rowMean(h, n / 4, n - n / 4);
}

// The fastest the grid's new velocity is where there is water.
double wetSpeed(const Grid& h, const Velocity& u) {
  double most = 0;
  for (Eigen::Index j = 0; j < h.rows(); ++j)
    for (Eigen::Index i = 0; i < h.cols(); ++i)
      if (h(j, i) > kWet) most = std::max(most, std::hypot(double(u.u(j, i)), double(u.v(j, i))));
  return most;
}
double particleSpeed(const Points& u) {
  return u.rows() ? std::sqrt(double((u.col(0).square() + u.col(1).square()).maxCoeff())) : 0.0;
}
// The largest |h + b - level| over the wet cells, computed here.
double deviation(const Grid& h, const Grid& b, double level) {
  double most = 0;
  for (Eigen::Index j = 0; j < h.rows(); ++j)
    for (Eigen::Index i = 0; i < h.cols(); ++i)
      if (h(j, i) > kWet) most = std::max(most, std::abs(double(h(j, i)) + double(b(j, i)) - level));
  return most;
}
double sumHeight(const Grid& h, double dx) { return h.cast<double>().sum() * dx * dx; }
// The particles' volume, sum h_p A with A = 1 / particles_across^2, in double.
double carriedVolume(const Points& heights, int across) { return heights.cast<double>().sum() / (double(across) * across); }

// Every particle strictly inside the box.
bool strictlyInside(const Points& x) {
  return ((x.col(0) > 0.0f) && (x.col(0) < 1.0f) && (x.col(1) > 0.0f) && (x.col(1) < 1.0f)).all();
}

// sum_i |h_i - exact(x_i)| dx / h0 over a profile: the L1 error relative to the depth. A profile
// shifted by d along x makes an error of d h0, so this is the shift the error amounts to, in
// domain units (1 / n is a cell).
template <class Exact>
double l1Error(const std::vector<double>& profile, double h0, Exact exact) {
  const double dx = 1.0 / double(profile.size());
  double sum = 0;
  for (size_t i = 0; i < profile.size(); ++i) sum += std::abs(profile[i] - exact((double(i) + 0.5) * dx));
  return sum * dx / h0;
}

}  // namespace

// ---- the lake at rest (well balanced) ---------------------------------------------------------

namespace {
// Two uneven grounds under a lake whose surface is flat at `level`, the ground everywhere under
// it (no shore: a shore is the drying case below). 32^2, particles_across 26 (0.8 a cell, as the
// default's 203 / 256).
struct Lake {
  const char* name;
  const char* ground;
  double level, deepest;  // the surface, and the deepest water: level - min b
};
const Lake kLakes[] = {
    {"bump", "[ground]\nkind = \"bump\"\nx = 0.5\ny = 0.5\nradius = 0.3\npeak = 0.05\n", 0.1, 0.1},
    {"slope", "[ground]\nkind = \"slope\"\nheight = 0.0\nrise = 0.1\n", 0.15, 0.15},
};
std::string lakeScene(const Lake& lake) {
  return std::string("[params]\nresolution = 32\nparticles_across = 26\n") + lake.ground +
         "[water]\nlevel = " + std::to_string(lake.level) + "\n";
}
}  // namespace

// h + b = level and u = 0 at the start; 300 steps later (3.5-5 s: the gravity wave crosses the
// box a dozen times) the lake must still be at rest. Measured every 10th step (printed):
//  - eulerian: the surface is exactly flat in the cells' values, so the central differences of
//    h + b give no force and nothing moves, up to float rounding of h + b (1e-8 of H). Bounds: max
//    |u| below 1e-5 sqrt(g H) and the surface within 1e-5 H of the level (measured: 1e-6 both).
//  - particles: each particle carries h_p = level - b at its seed, and the splat of those heights
//    is their kernel average, with the noise of the jittered lattice at 0.8 particles a cell: what
//    the particles cannot avoid. The first splat shows it: its largest deviation from the level,
//    over the 1,024 cells, must stay below H / 2 (measured 0.27-0.30 H: about 8 % of H per cell,
//    the most of a thousand cells being 3-4 times that). The particles then move to even it out;
//    bounds: over the last 100 steps the deviation below the first splat's (it must not grow),
//    and the grid's speed where wet, at every sample, below (first / H) sqrt(g H), the speed of the
//    water under a wave as high as that noise (measured about half of it). A force that ignores
//    the ground makes the lake run off the slope (h + b falls with x by 0.1 H per 1/10 of the box),
//    walls that keep the kernel's cut let it run into them (0.5 H lower along the walls), both
//    far beyond these.
TEST(ShallowWaterPhysics, LakeAtRestStaysAtRestOverUnevenGround) {
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    for (const auto& lake : kLakes) {
      SCOPED_TRACE(std::string(variantName(variant)) + " over the " + lake.name);
      Pond r(lakeScene(lake), {solverSet(variant)});
      const double H = lake.deepest, scale = std::sqrt(kG * H);
      r.step();
      const Grid& b = r.sim().ground();
      const double first = deviation(r.sim().readHeight(), b, lake.level);
      double worstSpeed = wetSpeed(r.sim().readHeight(), r.sim().readNewVelocity()), worstDev = first, lateDev = 0;
      for (int s = 1; s < 300; ++s) {
        r.step();
        if (s % 10) continue;  // every 10th step: the read-backs cost more than the steps
        const Grid h = r.sim().readHeight();
        const double d = deviation(h, b, lake.level);
        worstSpeed = std::max(worstSpeed, wetSpeed(h, r.sim().readNewVelocity()));
        worstDev = std::max(worstDev, d);
        if (s >= 200) lateDev = std::max(lateDev, d);
      }
      const Grid h = r.sim().readHeight();
      EXPECT_NEAR(r.stat("surface_deviation"), deviation(h, b, lake.level), 1e-5 * H) << "the stats column measures otherwise";
      std::printf("[   INFO   ] lake at rest, %s over the %s: first splat's surface deviation %.3g H; over 300 steps (t = %.2f s) "
                  "deviation up to %.3g H (%.3g H over the last 100), grid speed up to %.3g sqrt(gH)\n",
                  variantName(variant), lake.name, first / H, r.sim().time(), worstDev / H, lateDev / H, worstSpeed / scale);
      if (variant == Variant::Eulerian) {
        EXPECT_LT(worstSpeed, 1e-5 * scale) << "the lake at rest moves";
        EXPECT_LT(worstDev, 1e-5 * H) << "the lake's surface is not flat";
      } else {
        EXPECT_LT(first, 0.5 * H) << "the first splat's surface is not flat";
        EXPECT_LT(lateDev, first) << "the lake's surface deviation grows";
        EXPECT_LT(worstSpeed, first / H * scale) << "the lake at rest moves faster than its noise explains";
      }
    }
  }
}

// ---- volume ------------------------------------------------------------------------------------

// The wet-bed dam break (below) for 0.4 s: the bore runs to the far wall and back. The particles'
// volume sum h_p A is carried: every particle keeps its h_p, so it is the same number bit for bit
// at every step, and so is the count. The grid's volume sum h dx^2 is the splat of those volumes:
// each particle's splat sums to its volume up to the lattice's quadrature of the kernel (within
// 0.7 % for one particle at radius 3, averaging out over many), and the wall correction gives back
// the share the walls cut from water that is uniform across the kernel; where the water's depth
// changes within 3 cells of a wall (the bore arriving) it gives back slightly the wrong share.
// Bound 1 % at every step (measured: printed); a wall correction off or inverted loses the cut
// share, 2-5 % of the volume at 64^2 (the band of 3 cells along the walls). The stats' volume and
// particle_volume agree with these sums. The eulerian variant's continuity is conservative
// (donor-cell fluxes, no flux through a wall): its volume is constant to float rounding, 1e-5
// allowed (the h >= 0 clamp adds water only where a cell would dry, which the wet bed never does).
TEST(ShallowWaterPhysics, VolumeIsCarriedByTheParticlesAndShownByTheGrid) {
  const char* scene = "[params]\nresolution = 64\nparticles_across = 51\n[water]\nlevel = 0.02\n"
                      "[[shape]]\nkind = \"box\"\nx = 0.25\ny = 0.5\nwidth = 0.5\nheight = 1.0\nvalue = 0.08\n";
  const double exactVolume = 0.02 + 0.5 * 0.08;
  {
    Pond r(scene, {});
    const int across = int(r.params.number("particles_across"));
    const ParticleState start = r.sim().readParticles();
    const double carried = carriedVolume(start.heights, across);
    EXPECT_NEAR(carried, exactVolume, 0.01 * exactVolume) << "the seeding's volume is not the scene's";
    double worst = 0;
    while (r.sim().time() < 0.4) {
      r.step();
      const ParticleState p = r.sim().readParticles();
      ASSERT_EQ(p.heights.rows(), start.heights.rows()) << "particles lost at t = " << r.sim().time();
      ASSERT_EQ(carriedVolume(p.heights, across), carried) << "the particles' volume changed at t = " << r.sim().time();
      worst = std::max(worst, std::abs(sumHeight(r.sim().readHeight(), r.dx()) / carried - 1));
    }
    const double gridVolume = sumHeight(r.sim().readHeight(), r.dx());
    EXPECT_NEAR(r.stat("particle_volume"), carried, 1e-6 * carried) << "the stats' particle_volume";
    EXPECT_NEAR(r.stat("volume"), gridVolume, 1e-5 * carried) << "the stats' volume";
    EXPECT_NEAR(r.sim().diagnose().mass, gridVolume, 1e-5 * carried) << "the stats' mass is the volume";
    std::printf("[   INFO   ] volume, particles: carried %.6f (scene %.6f), grid within %.3g of it over %ld steps\n", carried,
                exactVolume, worst, r.sim().steps());
    EXPECT_LT(worst, 0.01) << "the grid's volume is not the particles'";
  }
  {
    Pond r(scene, {"solver=eulerian"});
    r.step();
    const double v0 = sumHeight(r.sim().readHeight(), r.dx());
    double worst = 0;
    while (r.sim().time() < 0.4) {
      r.step();
      worst = std::max(worst, std::abs(sumHeight(r.sim().readHeight(), r.dx()) / v0 - 1));
    }
    std::printf("[   INFO   ] volume, eulerian: %.6f (scene %.6f), within %.3g of it over %ld steps\n", v0, exactVolume, worst,
                r.sim().steps());
    EXPECT_NEAR(v0, exactVolume, 0.01 * exactVolume) << "the initial height's volume is not the scene's";
    EXPECT_LT(worst, 1e-5) << "the eulerian continuity loses or makes water";
  }
}

// ---- the speed of a small wave ---------------------------------------------------------------

// A stripe across y, h = H + A exp(-((x - xc) / w)^2) with H = 0.1, A = 2 % of H, w = 0.06,
// xc = 0.3, at rest on a flat floor (64^2; particles_across 51). It parts into two waves of
// amplitude A / 2 that run at c = sqrt(g H) = 0.99 domain/s, the shallow-water equations having
// no dispersion (a crest of amplitude a runs a little faster, c (1 + 3 a / (2 H)): 1.5 % here).
// The particles' splat has a noise of about 8 % of H a cell (the lake at rest above), 1 % of H
// when averaged over the rows: as large as the wave. So the same lake, the same seed, is run
// without the stripe beside it, with the same fixed dt (5 ms, 0.32 of the wave's CFL limit), and
// the wave is the difference of the two heights, averaged over the rows (the stripe is the same
// along y): the noise, the same in both runs to first order, cancels. The crest right of xc is
// the difference's largest value, refined by a parabola through its neighbours, every step from
// t = 0.15 s (the two waves apart by then: 2.5 w) to 0.4 s (the crest at x = 0.7, ahead of the
// wall's reflection); its speed is the least-squares slope of x against t. Bound: within 10 % of
// c (the issue's); measured: printed. Gravity wrong by a factor k moves it by sqrt(k): half
// gravity is 29 % slow; the gradient over one cell instead of two (dx for 2 dx), 41 % fast.
TEST(ShallowWaterPhysics, SmallWaveRunsAtSqrtGH) {
  const double H = 0.1, A = 0.02 * H, w = 0.06, xc = 0.3, c = std::sqrt(kG * H);
  const char* scene = "[params]\nresolution = 64\nparticles_across = 51\ntimestep = \"manual\"\ndt = 0.005\n[water]\nlevel = 0.1\n";
  auto stripe = [&](double x) { return H + A * std::exp(-std::pow((x - xc) / w, 2)); };
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    SCOPED_TRACE(variantName(variant));
    Pond wave(scene, {solverSet(variant)}), flat(scene, {solverSet(variant)});
    if (variant == Variant::Particles) {
      ParticleState p = wave.sim().readParticles();
      for (Eigen::Index k = 0; k < p.heights.rows(); ++k) p.heights(k, 0) = float(stripe(p.positions(k, 0)));
      wave.sim().setParticles(p);
    } else {
      const int n = wave.n();
      GridWater water{Grid::Zero(n, n), Velocity{Grid::Zero(n, n), Grid::Zero(n, n)}};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) water.h(j, i) = float(stripe((i + 0.5) / n));
      wave.sim().setGridWater(water);
    }
    std::vector<double> ts, xs;
    double amplitude = 0;
    while (wave.sim().time() < 0.4) {
      wave.step();
      flat.step();
      ASSERT_EQ(wave.sim().time(), flat.sim().time());
      if (wave.sim().time() < 0.15) continue;
      std::vector<double> profile = rowMean(wave.sim().readHeight(), 0, wave.n());
      const std::vector<double> still = rowMean(flat.sim().readHeight(), 0, flat.n());
      for (size_t i = 0; i < profile.size(); ++i) profile[i] -= still[i];
      const double dx = wave.dx();
      size_t best = size_t(std::ceil(xc / dx));
      for (size_t i = best; i + 1 < profile.size(); ++i)
        if (profile[i] > profile[best]) best = i;
      double x = (double(best) + 0.5) * dx;
      if (best > 0 && best + 1 < profile.size()) {
        const double l = profile[best - 1], m = profile[best], rr = profile[best + 1];
        const double curvature = l - 2 * m + rr;
        if (curvature < 0) x += 0.5 * dx * (l - rr) / curvature;
      }
      amplitude = std::max(amplitude, profile[best]);
      ts.push_back(wave.sim().time());
      xs.push_back(x);
    }
    ASSERT_GE(ts.size(), 10u);
    double mt = 0, mx = 0;
    for (size_t k = 0; k < ts.size(); ++k) mt += ts[k] / ts.size(), mx += xs[k] / ts.size();
    double stt = 0, stx = 0;
    for (size_t k = 0; k < ts.size(); ++k) stt += (ts[k] - mt) * (ts[k] - mt), stx += (ts[k] - mt) * (xs[k] - mx);
    const double speed = stx / stt;
    std::printf("[   INFO   ] wave speed, %s: %.4f domain/s over %zu steps (crest %.3f -> %.3f, amplitude up to %.2g H), sqrt(gH) = %.4f "
                "(%+.1f %%)\n",
                variantName(variant), speed, ts.size(), xs.front(), xs.back(), amplitude / H, c, 100 * (speed / c - 1));
    EXPECT_NEAR(speed, c, 0.1 * c) << "the small wave does not run at sqrt(g H)";
  }
}

// ---- the dam breaks ----------------------------------------------------------------------------

namespace {
// The dam at x0 = 0.5 across the whole box, h0 = 0.1 behind it, particles_across 0.8 n; the wet
// bed has 0.02 beyond it ([water] level, the box of 0.08 on top of it behind the dam).
constexpr double kDamX0 = 0.5, kDamH0 = 0.1, kBedH = 0.02;
std::string damScene(int n, bool wet) {
  return "[params]\nresolution = " + std::to_string(n) + "\nparticles_across = " + std::to_string(n * 4 / 5) + "\n" +
         (wet ? "[water]\nlevel = 0.02\n" : "") + "[[shape]]\nkind = \"box\"\nx = 0.25\ny = 0.5\nwidth = 0.5\nheight = 1.0\nvalue = " +
         (wet ? "0.08" : "0.1") + "\n";
}

// What a dry dam break at t shows, against Ritter.
struct RitterRun {
  double t, l1, front, frontExact, leading, ideal;
};
RitterRun ritterRun(Variant variant, int n, double t) {
  Pond r(damScene(n, false), {solverSet(variant)});
  r.runUntil(t);
  RitterRun out;
  out.t = r.sim().time();
  const Grid h = r.sim().readHeight();
  out.l1 = l1Error(middleRows(h), kDamH0, [&](double x) { return ritter(x, out.t, kDamH0, kDamX0, kG).h; });
  out.front = frontX(h, kWet);
  const double c0 = std::sqrt(kG * kDamH0);
  out.frontExact = kDamX0 + (2 * c0 - 3 * std::sqrt(kWet * kG)) * out.t;  // where Ritter's h falls to kWet
  out.ideal = kDamX0 + 2 * c0 * out.t;
  out.leading = variant == Variant::Particles ? double(r.sim().readParticles().positions.col(0).maxCoeff()) : 0;
  EXPECT_NEAR(r.stat("front_x"), out.front, 1e-6) << "the stats' front_x";
  std::printf("[   INFO   ] Ritter, %s at %d^2, t = %.4f: L1 / h0 = %.4f (%.2f cells); front (h > %g) %.4f, Ritter's %.4f (%+.4f)", variantName(variant),
              n, out.t, out.l1, out.l1 * n, kWet, out.front, out.frontExact, out.front - out.frontExact);
  if (variant == Variant::Particles) std::printf("; leading particle %.4f, x0 + 2 c0 t = %.4f (%+.4f)", out.leading, out.ideal, out.leading - out.ideal);
  std::printf("\n");
  return out;
}
}  // namespace

// Ritter at t = 0.2 s: the rarefaction's head at x0 - c0 t = 0.30, the front at x0 + 2 c0 t = 0.90
// (c0 = 0.99), both short of the walls; 64^2, and 32^2 to see the error fall. The height along
// the middle rows against his h; the L1 error relative to h0 is the shift along x the error
// amounts to (l1Error). Measured (printed): particles 1.63 cells at 64^2 (0.0254; 0.0384 at 32^2),
// eulerian 2.22 cells (0.0347; 0.0365 at 32^2).
//  - L1 / h0 below 3 cells at 64^2: the splat spreads each particle over the kernel's radius, 3
//    cells, and the profile is smoothed over that width, most where it bends (the fan's head, the
//    front); the eulerian donor-cell fluxes smear as much.
//  - The front (frontX, wet = 1e-3) behind where Ritter's h falls to 1e-3 (x0 + (2 c0 - 3
//    sqrt(1e-3 g)) t = 0.84), by at most a cell ahead: no water outruns the exact solution.
//    Particles: the front lags, 0.11 at 64^2 (0.13 at 32^2; the CPU twin, 0.07 at 128^2): at
//    t = 0 the splat makes of the dam a slope over the kernel's width, so the front water
//    accelerates at g h0 / (2 l) instead of instantly, and each front particle keeps its whole
//    h_p, so a thin edge needs them far apart. Bound 0.15 behind; and the leading particle no
//    farther than x0 + 2 c0 t (the exact solution's fastest water) plus a cell, no more than 0.25
//    behind it (measured 0.20). Eulerian: 0.19 behind at 64^2 and 0.20 at 32^2: it does not
//    converge. Chapter 02's donor-cell flux through a face moves at the mean of the two cells'
//    velocities, and a dry cell's is zero, so the water enters the dry floor at half its speed
//    and piles up into a bore there. Bound 0.25 behind (a quarter of the box; a front that
//    stalls stays at x0 + a few cells, 0.3 behind).
//  - Particles converge: at 64^2 the L1 error below 0.8 of 32^2's and the front's lag below
//    32^2's.
// Gravity halved (the forces' and the twin's alike) puts Ritter's front 0.1 behind and the L1
// error of the exact solutions alone at 2.2 cells; counted twice, 0.14 ahead.
TEST(ShallowWaterPhysics, DryDamBreakFollowsRitter) {
  const double t = 0.2;
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    SCOPED_TRACE(variantName(variant));
    const RitterRun fine = ritterRun(variant, 64, t), coarse = ritterRun(variant, 32, t);
    const double dx = 1.0 / 64;
    EXPECT_LT(fine.l1, 3 * dx) << "the dry dam break is not Ritter's";
    EXPECT_LT(fine.front, fine.frontExact + dx) << "the wet front outruns Ritter's";
    EXPECT_GT(fine.front, fine.frontExact - (variant == Variant::Particles ? 0.15 : 0.25)) << "the wet front lags Ritter's too far";
    if (variant == Variant::Particles) {
      EXPECT_LT(fine.leading, fine.ideal + dx) << "a particle outran Ritter's front";
      EXPECT_GT(fine.leading, fine.ideal - 0.25) << "the particles' front lags Ritter's too far";
      EXPECT_LT(fine.l1, 0.8 * coarse.l1) << "the particles' error does not fall with the resolution";
      EXPECT_LT(fine.frontExact - fine.front, coarse.frontExact - coarse.front) << "the particles' front's lag does not fall with the resolution";
    }
  }
}

// Stoker at t = 0.25 s (h_l = 0.1, h_r = 0.02; 64^2): the fan from x = 0.25 to 0.47, the middle
// state h_m = 0.0508 up to the bore at x0 + s t = 0.73 (s = 0.939), all short of the walls.
//  - The L1 error along the middle rows, relative to h_l, below 3 cells as for Ritter: the bore is
//    a jump the splat (and the eulerian fluxes) spread over a few cells, and the fan is smoothed
//    as Ritter's is (measured: particles 1.93, eulerian 1.74 cells).
//  - The middle state: the mean height over the middle half of its span against h_m, within 10 %
//    (measured: particles -7 %, eulerian +7 %: the splat's and the fluxes' smoothing of the fan
//    and the bore reach into a span only 16 cells long).
//  - The bore: where the height, coming from the right, first exceeds (h_m + h_r) / 2, within 3
//    cells of Stoker's (the splat and the fluxes spread it over about that; measured: particles
//    0.7 cells behind, eulerian 2.6). The bore's speed s is proportional to sqrt(g): half the
//    gravity puts it 0.07 (4.5 cells) behind, twice 0.1 ahead.
TEST(ShallowWaterPhysics, WetDamBreakFollowsStoker) {
  const double t = 0.25;
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    SCOPED_TRACE(variantName(variant));
    Pond r(damScene(64, true), {solverSet(variant)});
    r.runUntil(t);
    const double tNow = r.sim().time();
    const std::vector<double> profile = middleRows(r.sim().readHeight());
    const double dx = 1.0 / double(profile.size());
    auto exact = [&](double x) { return stoker(x, tNow, kDamH0, kBedH, kDamX0, kG); };
    const double l1 = l1Error(profile, kDamH0, [&](double x) { return exact(x).h; });
    // The middle state's span, read from the exact solution: the cells where it is h_m.
    const double hm = exact(kDamX0 + 0.4 * tNow).h;  // xi = 0.4: between the fan's end (-0.14) and the bore (0.94)
    double from = 1, to = 0;
    for (size_t i = 0; i < profile.size(); ++i) {
      const double x = (double(i) + 0.5) * dx;
      if (std::abs(exact(x).h - hm) < 1e-9) from = std::min(from, x), to = std::max(to, x);
    }
    ASSERT_LT(from, to) << "no middle state in the exact solution";
    double sum = 0;
    int count = 0;
    for (size_t i = 0; i < profile.size(); ++i) {
      const double x = (double(i) + 0.5) * dx;
      if (x > from + 0.25 * (to - from) && x < to - 0.25 * (to - from)) sum += profile[i], ++count;
    }
    ASSERT_GT(count, 0);
    const double measuredHm = sum / count;
    // The bore: from the right wall leftwards, the first crossing of (h_m + h_r) / 2.
    const double half = 0.5 * (hm + kBedH);
    double bore = 0;
    for (size_t i = profile.size() - 1; i > 0; --i)
      if (profile[i - 1] > half && profile[i] <= half) {
        bore = (double(i) - 0.5) * dx + dx * (profile[i - 1] - half) / (profile[i - 1] - profile[i]);
        break;
      }
    const double boreExact = to;  // the last cell of the middle state: the bore lies within a cell after it
    double boreAt = boreExact;
    while (exact(boreAt).h > half) boreAt += 1e-4;  // the exact jump, to 1e-4
    std::printf("[   INFO   ] Stoker, %s at t = %.4f: L1 / h0 = %.4f (%.2f cells); middle state %.4f, Stoker's h_m %.4f (%+.1f %%) "
                "over x in [%.3f, %.3f]; bore at %.4f, Stoker's %.4f (%+.4f)\n",
                variantName(variant), tNow, l1, l1 / dx, measuredHm, hm, 100 * (measuredHm / hm - 1), from, to, bore, boreAt, bore - boreAt);
    EXPECT_LT(l1, 3 * dx) << "the wet dam break is not Stoker's";
    EXPECT_NEAR(measuredHm, hm, 0.1 * hm) << "the middle state is not Stoker's";
    EXPECT_NEAR(bore, boreAt, 3 * dx) << "the bore is not where Stoker's is";
  }
}

// ---- hard cases: every step finite, every particle in the box --------------------------------

namespace {
// The fastest a hard case moved: the grid's new velocity where wet, the particles' own.
struct Fastest {
  double grid = 0, particles = 0;
};
// What every step of a hard case must keep: h and u finite, h >= 0, the grid no faster than
// `gridBound` where wet; the particles (read back every 5th step and after the last: the
// read-back costs more than a step, and a particle that leaves the box or turns non-finite
// stays so, the move clamping every position into the box) all there, strictly inside the box,
// finite and no faster than `particleBound`. `eachStep` sees h after every step.
Fastest checkEveryStep(Pond& r, int steps, double gridBound, double particleBound, const std::string& what,
                       const std::function<void(const Grid&)>& eachStep = nullptr) {
  const bool particles = r.particles();
  const Eigen::Index n0 = particles ? Eigen::Index(r.sim().readParticles().positions.rows()) : 0;
  Fastest fastest;
  for (int s = 0; s < steps; ++s) {
    r.step();
    const Grid h = r.sim().readHeight();
    const Velocity u = r.sim().readNewVelocity();
    bool finite = h.isFinite().all() && u.u.isFinite().all() && u.v.isFinite().all() && std::isfinite(r.sim().dt());
    bool inside = true, count = true;
    const double v = wetSpeed(h, u);
    double vp = 0;
    if (particles && (s % 5 == 4 || s == steps - 1)) {
      const ParticleState p = r.sim().readParticles();
      count = p.positions.rows() == n0;
      finite = finite && p.positions.isFinite().all() && p.velocities.isFinite().all() && p.heights.isFinite().all();
      inside = strictlyInside(p.positions);
      vp = particleSpeed(p.velocities);
    }
    const bool dry = (h >= 0.0f).all();
    fastest.grid = std::max(fastest.grid, v);
    fastest.particles = std::max(fastest.particles, vp);
    if (!finite || !inside || !count || !dry || !(v <= gridBound) || !(vp <= particleBound)) {
      ADD_FAILURE() << what << ": at step " << s << " (t = " << r.sim().time() << " s) " << (finite ? "" : "non-finite values; ")
                    << (inside ? "" : "a particle left the box; ") << (count ? "" : "particles lost; ")
                    << (dry ? "" : "a negative height; ") << "grid speed " << v << " (bound " << gridBound << "), particles' "
                    << vp << " (bound " << particleBound << ")";
      return fastest;
    }
    if (eachStep) eachStep(h);
  }
  return fastest;
}
}  // namespace

// A layer 0.01 deep over the whole of a slope rising 0.2 across the box (32^2, particles_across
// 26), released: it runs down and gathers against the low wall, and the upper part of the slope
// dries out to h = 0 (the eulerian variant's clamp h >= 0 is what keeps a drying cell from going
// negative; the particles simply leave). 500 steps (about 3 s: the water has run down, hit the
// wall and sloshed). Speed bound sqrt(2 g 0.21) + 2 sqrt(g 0.01): what the water gains falling the
// whole slope from its top surface, plus the dry front's speed of a layer 0.01 deep; an unstable
// step grows without bound. And dried: at the end the upper 40 % of the slope (x > 0.6, 0.08 above the low
// end, while the gathered lake's shore is at x = 0.32) holds less than 5 % of the water (measured:
// printed); a ground force of the wrong sign would pile it there.
TEST(ShallowWaterPhysics, HardCaseSlopeDriesOut) {
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    SCOPED_TRACE(variantName(variant));
    Pond r("[params]\nresolution = 32\nparticles_across = 26\n[ground]\nkind = \"slope\"\nheight = 0.0\nrise = 0.2\n"
          "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 1.0\nheight = 1.0\nvalue = 0.01\n",
          {solverSet(variant)});
    const double bound = std::sqrt(2 * kG * 0.21) + 2 * std::sqrt(kG * 0.01);
    const Fastest fastest = checkEveryStep(r, 500, bound, 3 * bound, std::string("slope drying, ") + variantName(variant));
    const Grid h = r.sim().readHeight();
    const std::vector<double> profile = rowMean(h, 0, r.n());
    double high = 0, all = 0;
    for (size_t i = 0; i < profile.size(); ++i) {
      all += profile[i];
      if ((double(i) + 0.5) / double(profile.size()) > 0.6) high += profile[i];
    }
    std::printf("[   INFO   ] slope drying, %s: %ld steps to t = %.3f s, fastest %.3g domain/s (bound %.3g), particles %.3g, share of the water above x = 0.6 "
                "at the end %.4f\n",
                variantName(variant), r.sim().steps(), r.sim().time(), fastest.grid, bound, fastest.particles, high / all);
    EXPECT_LT(high / all, 0.05) << "the upper slope did not dry out";
  }
}

// A wall of water 0.3 deep (x in [0.05, 0.35], the whole height of the box) thrown at 2 domain/s
// towards the right wall, over a wet bed of 0.02 (32^2, particles_across 26): it hits the wall at
// about 0.3 s, climbs it and falls back. 600 steps (about 2 s). Speed bound u0 + 2 sqrt(g h0) =
// 5.4 domain/s: u + 2 sqrt(g h) is the largest Riemann invariant the flow starts with and, in one
// dimension, no later speed exceeds it (a shock only dissipates).
TEST(ShallowWaterPhysics, HardCaseWallOfWaterHitsAWall) {
  const double h0 = 0.3, u0 = 2;
  for (const auto variant : {Variant::Particles, Variant::Eulerian}) {
    SCOPED_TRACE(variantName(variant));
    Pond r("[params]\nresolution = 32\nparticles_across = 26\n[water]\nlevel = 0.02\n"
          "[[shape]]\nkind = \"box\"\nx = 0.2\ny = 0.5\nwidth = 0.3\nheight = 1.0\nvalue = 0.28\n",
          {solverSet(variant)});
    auto inWall = [](double x) { return x > 0.05 && x < 0.35; };
    if (variant == Variant::Particles) {
      ParticleState p = r.sim().readParticles();
      for (Eigen::Index k = 0; k < p.positions.rows(); ++k)
        if (inWall(p.positions(k, 0))) p.velocities(k, 0) = float(u0);
      r.sim().setParticles(p);
    } else {
      const int n = r.n();
      GridWater water{initialHeightGrid(readWater(r.scene), readGround(r.scene), n), Velocity{Grid::Zero(n, n), Grid::Zero(n, n)}};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          if (inWall((i + 0.5) / n)) water.u.u(j, i) = float(u0);
      r.sim().setGridWater(water);
    }
    const double bound = u0 + 2 * std::sqrt(kG * h0);
    const Fastest fastest = checkEveryStep(r, 600, bound, 3 * bound, std::string("wall of water, ") + variantName(variant));
    std::printf("[   INFO   ] wall of water, %s: %ld steps to t = %.3f s, fastest %.3g domain/s (bound %.3g), particles %.3g\n",
                variantName(variant), r.sim().steps(), r.sim().time(), fastest.grid, bound, fastest.particles);
  }
}

// The largest force the program gives (force_max, the drag's and the keys'), constant, along the
// diagonal, on a lake 0.1 deep (32^2, particles_across 26), for 2,000 steps (12 s). The force is
// uniform: the water feels it as a tilted gravity, piles towards the far corner with its surface
// sloping at f / g and sloshes there. Speed bound sqrt(2 f sqrt 2) + 2 sqrt(g H): what water gains
// sliding the whole diagonal down under f alone, plus the dry front's speed on the lake's depth.
// And the water went where it was pushed: over the last 1,000 steps the centre of its volume lies
// more than 0.05 beyond the middle along x and along y. (A lake tilted by f / g = 0.2 along the
// diagonal without drying would have it 0.12 beyond; the corner drying out moves it farther.)
// A force not applied, or of the wrong sign, leaves it in the middle or puts it in the other corner.
namespace {
void largestForceFor2000Steps(Variant variant) {
  Pond r("[params]\nresolution = 32\nparticles_across = 26\n[water]\nlevel = 0.1\n", {solverSet(variant), "force_period=0"});
  const double f = r.params.number("force_max");
  ASSERT_GT(f, 0);
  r.params.assign("force_x=" + std::to_string(f / std::sqrt(2.0)));
  r.params.assign("force_y=" + std::to_string(f / std::sqrt(2.0)));
  const double bound = std::sqrt(2 * f * std::sqrt(2.0)) + 2 * std::sqrt(kG * 0.1);
  const std::string what = std::string("largest force, ") + variantName(variant);
  const Fastest early = checkEveryStep(r, 1000, bound, 3 * bound, what);
  EXPECT_NEAR(std::hypot(double(r.sim().force().x), double(r.sim().force().y)), f, 1e-3 * f) << "the force is not force_max";
  double cx = 0, cy = 0;
  int samples = 0;
  const Fastest late = checkEveryStep(r, 1000, bound, 3 * bound, what, [&](const Grid& h) {
    const double total = h.cast<double>().sum();
    double sx = 0, sy = 0;
    for (Eigen::Index j = 0; j < h.rows(); ++j)
      for (Eigen::Index i = 0; i < h.cols(); ++i) sx += h(j, i) * (i + 0.5) / h.cols(), sy += h(j, i) * (j + 0.5) / h.rows();
    cx += sx / total, cy += sy / total, ++samples;
  });
  cx /= samples, cy /= samples;
  std::printf("[   INFO   ] largest force %.3g domain/s^2, %s: %ld steps to t = %.3f s, fastest %.3g domain/s (bound %.3g), particles %.3g; "
              "centre of the water over the last 1,000 steps (%.3f, %.3f)\n",
              f, variantName(variant), r.sim().steps(), r.sim().time(), std::max(early.grid, late.grid), bound,
              std::max(early.particles, late.particles), cx, cy);
  EXPECT_GT(cx, 0.55) << "the water was not pushed along x";
  EXPECT_GT(cy, 0.55) << "the water was not pushed along y";
}
}  // namespace

TEST(ShallowWaterPhysics, HardCaseLargestForceFor2000StepsParticles) { largestForceFor2000Steps(Variant::Particles); }
TEST(ShallowWaterPhysics, HardCaseLargestForceFor2000StepsEulerian) { largestForceFor2000Steps(Variant::Eulerian); }
