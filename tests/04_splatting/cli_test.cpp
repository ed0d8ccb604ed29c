// Chapter 04's program as a user runs it: a dumped particle set splatted again here, from the
// paper's formulas written out afresh (not the chapter's twin), must give the dumped density and
// velocity (every method); the stats gain the particle columns; bad input exits with code 2 and the
// reason; the particle view's colour bar is the particles' own colours.
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

#include "gl/paths.h"
#include "support/csv.h"
#include "support/npy.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch04_splatting");

// Eq. 8 of Guay & Vennier 2012, in double: W(r, l) = (e^(1 - r/l) - 1) / (e - 1), 0 from r = l.
double paperW(double r, double l) { return r < l ? (std::exp(1.0 - r / l) - 1.0) / (std::exp(1.0) - 1.0) : 0.0; }
}  // namespace

TEST(Cli, DumpedDensityAndVelocityAreTheSplatOfTheDumpedParticles) {
  const fs::path dir = sf::test::scratchDir();
  const int n = 48;
  const double l = 2.5, m = 0.8;
  for (const char* method : {"rasterizer", "atomics", "gather"}) {
    const fs::path out = dir / method;
    const auto r = runCommand(kProgram + " --headless --steps 6 --set resolution=" + std::to_string(n) + " --set radius=2.5 --set mass=0.8" +
                              " --set flow=vortex --set particles_per_cell=2 --set method=" + method + " --dump " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto x = sf::test::loadNpy(out / "particles_x.npy"), u = sf::test::loadNpy(out / "particles_u.npy");
    const auto density = sf::test::loadNpy(out / "density.npy"), vu = sf::test::loadNpy(out / "u.npy"), vv = sf::test::loadNpy(out / "v.npy");
    ASSERT_EQ(x.shape.size(), 2u);
    ASSERT_EQ(x.shape[1], 2u) << "[N, 2]";
    ASSERT_EQ(u.shape, x.shape);
    ASSERT_GT(x.shape[0], 200u);
    ASSERT_EQ(density.shape, (std::vector<size_t>{size_t(n), size_t(n)}));
    double worstRho = 0, worstU = 0, peak = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        // Cell (i, j)'s centre ((i + 0.5) / n, (j + 0.5) / n); distances in cells.
        double w = 0, wu = 0, wv = 0;
        for (size_t p = 0; p < x.shape[0]; ++p) {
          const double r = std::hypot((i + 0.5) - x.at(p, 0) * n, (j + 0.5) - x.at(p, 1) * n);
          const double k = paperW(r, l);
          w += k, wu += k * u.at(p, 0), wv += k * u.at(p, 1);
        }
        peak = std::max(peak, m * w);
        worstRho = std::max(worstRho, std::abs(density.at(size_t(j), size_t(i)) - m * w));
        // Where the weight is well above the guard (1e-3), u = sum W u / sum W.
        if (w > 1e-2) worstU = std::max({worstU, std::abs(vu.at(size_t(j), size_t(i)) - wu / w), std::abs(vv.at(size_t(j), size_t(i)) - wv / w)});
        else if (w == 0) {
          EXPECT_TRUE(vu.at(size_t(j), size_t(i)) == 0 && vv.at(size_t(j), size_t(i)) == 0) << i << "," << j;
        }
      }
    // float32 sums of up to ~40 terms against double: ~1e-6 of the peak density (~5 here).
    // A velocity is a quotient of two such sums; where w > 1e-2 it is within 1e-4 of the exact.
    EXPECT_LT(worstRho, 1e-4 * peak) << method;
    EXPECT_LT(worstU, 1e-4) << method;
    EXPECT_GT(peak, 1.0) << method << ": the particles made a density";
  }
}

TEST(Cli, StatsCountParticlesInTheDomainAndTheFullestCell) {
  const fs::path dir = sf::test::scratchDir();
  // Translation at (0.5, 0.25) domain/s for 1.2 s moves everything 0.6 east: the slotted disk,
  // x from 0.35 to 0.65 at the start, then spans 0.95 to 1.25, so most particles have left
  // through the east wall and a few remain. At the start all are in, four in every cell.
  const auto r = runCommand(kProgram + " --headless --until 1.2 --set resolution=32 --set flow=translation --set particles_per_cell=4" +
                            " --stats " + (dir / "stats.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto csv = sf::test::readCsv(dir / "stats.csv");
  const auto inDomain = csv.numbers("particles_in_domain"), fullest = csv.numbers("particles_per_cell_max");
  ASSERT_GT(inDomain.size(), 3u);
  EXPECT_GT(inDomain.front(), 100);
  EXPECT_LT(inDomain.back(), inDomain.front()) << "the translation carried some out through the east wall";
  EXPECT_GT(inDomain.back(), 0);
  EXPECT_EQ(fullest.front(), 4) << "four per cell at the start";
  EXPECT_EQ(csv.numbers("nan_count").back(), 0);
}

// ---- bad input ----------------------------------------------------------------------------

TEST(Cli, ZeroOrNegativeRadiusIsBadInput) {
  for (const char* radius : {"0", "-1", "0.5"}) {
    sf::test::expectRefused(kProgram + " --headless --steps 1 --set radius=" + radius, {"radius", "[1, 6]"});
  }
}

TEST(Cli, MoreParticlesThanTheBufferLimitIsBadInput) {
  // A box over the whole domain at 1024^2 and 4 per cell: 4.2 million, twice the limit.
  const std::string scene = sf::test::scratchFile("full.toml", "[[shape]]\nkind = \"box\"\nx = 0.5\ny = 0.5\nwidth = 1\nheight = 1\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene + " --set resolution=1024 --set particles_per_cell=4", {"2097152 particles (the buffer limit)"});
  // (A run within the limit at this size would splat a million particles: seconds, not a test's.)
}

TEST(Cli, AShapeOutsideTheDomainIsBadInputAtItsLine) {
  const std::string scene = sf::test::scratchFile(
      "outside.toml", "[[shape]]\nkind = \"disk\"\nx = 0.5\ny = 0.5\nradius = 0.1\n\n[[shape]]\nkind = \"box\"\nx = 0.9\ny = 0.5\nwidth = 0.4\nheight = 0.2\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene, {"outside.toml:7:", "shape 2 reaches outside the domain", "x from 0.7 to 1.1"});
}

// display = particles with --colorbar: still particles (motion = still, no step taken) are all at
// rest, so every particle's pixel is the bar's left end: the bar follows the part of the
// colormap the points use (its bright part), and that colour stands out from the dark ground.
TEST(Cli, TheParticlesColourBarStartsAtTheColourOfAParticleAtRest) {
  const std::string png = sf::test::scratchDir() + "/particles.png";
  const auto r = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --set motion=still --set display=particles " +
                            "--scale 8 --colorbar --png " + png);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Png p = sf::test::loadPng(png);
  ASSERT_GT(p.height, 512);
  auto sum = [&](int x, int y) { return p.at(x, y)[0] + p.at(x, y)[1] + p.at(x, y)[2]; };
  const int ground = sum(0, 0);  // a corner of the picture: no particle there
  int row = -1;  // the bar's first row: its two ends differ
  for (int y = 512; y < p.height && row < 0; ++y)
    if (std::abs(sum(0, y) - sum(p.width - 1, y)) > 100) row = y;
  ASSERT_GE(row, 0) << "no colour bar under the particles";
  int particles = 0, others = 0;
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < p.width; ++x) {
      if (std::abs(sum(x, y) - ground) < 30) continue;  // the ground
      const bool same = std::abs(p.at(x, y)[0] - p.at(0, row)[0]) + std::abs(p.at(x, y)[1] - p.at(0, row)[1]) +
                            std::abs(p.at(x, y)[2] - p.at(0, row)[2]) <= 3;
      (same ? particles : others) += 1;
    }
  EXPECT_GT(particles, 1000) << "the particles at rest are the bar's left end";
  EXPECT_EQ(others, 0) << "pixels that are neither the ground nor a particle at rest";
  EXPECT_GT(sum(0, row) - ground, 150) << "a particle at rest stands out from the ground";
}

// The diverging map's white middle is zero and its range symmetric (-display_max to display_max),
// as in every chapter that offers it: it used to run from 0 to display_max here, which put an
// empty cell at its blue end.
TEST(Cli, TheDivergingMapIsCentredOnZero) {
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --steps 0 --set resolution=64 --set colormap=diverging --scale 8 --png " +
                            (dir / "diverging.png").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Png p = sf::test::loadPng(dir / "diverging.png");
  // The top-right corner of the default scene holds no density: lib/colormap.glsl's diverging(0.5), grey 0.865.
  const unsigned char* c = p.at(p.width - 1, 0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(int(c[k]), 221, 2) << "channel " << k << ": an empty cell is not the map's middle";
}
