// Chapter 02's program as a user runs it: every shipped scene runs and says its sound speed and
// dt limits, the stats carry the chapter's columns, and bad input (a jet or bump outside the
// box, rho0 <= 0, a negative viscosity, a manual dt <= 0) exits 2 with the reason.
#include <filesystem>
#include <gtest/gtest.h>

#include "gl/paths.h"
#include "support/csv.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch02_density_pressure");

// Runs the program for one step with `args`, expecting exit 2 and `reason` in what it printed.
void expectRefused(const std::string& args, const std::string& reason) {
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set resolution=16 " + args, {reason});
}
}  // namespace

TEST(Cli, EveryShippedSceneRunsAndSaysItsLimits) {
  int scenes = 0;
  for (const auto& e : fs::directory_iterator(sf::sourceRoot() / "chapters/02_density_pressure/scenes")) {
    const auto r = runCommand(kProgram + " --headless --steps 3 --set resolution=32 --scene " + e.path().string());
    EXPECT_EQ(r.exitCode, 0) << e.path() << "\n" << r.output;
    EXPECT_NE(r.output.find("dt limits: acoustic dx/c"), std::string::npos) << r.output;
    ++scenes;
  }
  EXPECT_EQ(scenes, 3) << "pulse, jet, taylor_green";
}

TEST(Cli, StatsCarryTheSoundSpeedTheLimitsAndTheCheckerboardIndicator) {
  const fs::path dir = sf::test::scratchDir();
  // k = 12, gamma = 1, rho0 = 3: c = sqrt(12 / 3) = 2 domain/s; 32 cells: dx/c = 1/64 s.
  const auto r = runCommand(kProgram + " --headless --steps 4 --set resolution=32 --set k=12 --set gamma=1 --set rho0=3"
                                       " --set nu=0.01 --stats " + (dir / "s.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv stats = sf::test::readCsv(dir / "s.csv");
  const auto c = stats.numbers("sound_speed"), acoustic = stats.numbers("dt_acoustic"), viscous = stats.numbers("dt_viscous"),
             advective = stats.numbers("dt_advective"), binding = stats.numbers("dt_binding"), dt = stats.numbers("dt"),
             over = stats.numbers("dt_over_limit");
  ASSERT_EQ(c.size(), 5u);
  for (size_t n = 0; n < c.size(); ++n) {
    SCOPED_TRACE("row " + std::to_string(n));
    EXPECT_NEAR(c[n], 2.0, 1e-6);
    EXPECT_NEAR(stats.numbers("sound_speed_max")[n], 2.0, 1e-6) << "gamma = 1: the same at every density";
    EXPECT_NEAR(acoustic[n], 1.0 / 64, 1e-9);
    EXPECT_NEAR(viscous[n], (1.0 / 1024) / (4 * 0.01), 1e-9);  // dx^2 / (4 nu) = 0.0244 s
    EXPECT_GT(advective[n], acoustic[n]) << "the pulse is slow: sound binds";
    EXPECT_EQ(binding[n], 0.0) << "0 = acoustic";
    EXPECT_NEAR(dt[n], 0.5 * acoustic[n], 1e-9) << "dt = auto = 0.5 x the smallest";
    EXPECT_NEAR(over[n], 0.5, 1e-6);
  }
  for (const char* column : {"density_min", "density_max", "checkerboard_density", "checkerboard_pressure", "mass_drift"})
    EXPECT_EQ(stats.numbers(column).size(), 5u) << column;
}

TEST(Cli, AcousticLimitTakesTheFastestSoundInTheGrid) {
  // gamma = 3: c(rho) = c rho/rho0, and the pulse starts at 1.1 rho0 in its middle, so the
  // fastest sound is 1.1 c at step 0. k = 4, rho0 = 3: c = 2 domain/s.
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --steps 2 --set resolution=32 --set k=4 --set gamma=3 --set rho0=3 --stats " +
                            (dir / "s.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv stats = sf::test::readCsv(dir / "s.csv");
  // The bump's peak cell centre is not exactly at its centre: (1 - (r/R)^2)^2 with r = dx/sqrt(2)
  // off, 0.08 = 2.56 cells: 1 + 0.1 (1 - 0.076)^2 = 1.0854, so 2.171 within 1e-3.
  EXPECT_NEAR(stats.numbers("sound_speed_max")[0], 2.171, 1e-3);
  EXPECT_NEAR(stats.numbers("dt_acoustic")[0], (1.0 / 32) / stats.numbers("sound_speed_max")[0], 1e-9);
  EXPECT_NEAR(stats.numbers("sound_speed")[0], 2.0, 1e-9);
}

TEST(Cli, BadInputExitsTwoWithTheReason) {
  expectRefused("--set rho0=0", "rho0 = 0 is out of range");
  expectRefused("--set rho0=-1", "rho0 = -1 is out of range");
  expectRefused("--set nu=-0.001", "nu = -0.001 is out of range");
  expectRefused("--set timestep=manual --set dt=0", "a manual time step must be > 0");
  expectRefused("--set timestep=manual --set dt=-0.01", "dt = -0.01 is out of range");
  expectRefused("--set gamma=2", "1|3|5|7");

  const fs::path jet = sf::test::scratchFile("jet.toml", "[[jet]]\nx = 1.2\ny = 0.5\nradius = 0.05\nu = 0.3\n");
  expectRefused("--scene " + jet.string(), jet.string() + ":2:5: jet centre (1.2, 0.5) lies outside the box");
  const fs::path bump = sf::test::scratchFile("bump.toml", "[[bump]]\nx = 0.5\ny = -0.1\nradius = 0.1\n");
  expectRefused("--scene " + bump.string(), bump.string() + ":3:5: bump centre (0.5, -0.1) lies outside the box");
  const fs::path box = sf::test::scratchFile("box.toml", "[[box]]\nx = 0.5\ny = 1.5\nwidth = 0.1\nheight = 0.1\n");
  expectRefused("--scene " + box.string(), box.string() + ":3:5: box centre (0.5, 1.5) lies outside the box");
  const fs::path radius = sf::test::scratchFile("radius.toml", "[[jet]]\nx = 0.1\ny = 0.5\nradius = 0\n");
  expectRefused("--scene " + radius.string(), "'radius' must be above zero");
  const fs::path typo = sf::test::scratchFile("typo.toml", "[[bump]]\nx = 0.5\ny = 0.5\nradus = 0.1\n");
  expectRefused("--scene " + typo.string(), "radius");
  const fs::path section = sf::test::scratchFile("section.toml", "[taylor_gren]\namplitude = 0.1\n");
  expectRefused("--scene " + section.string(), "taylor_green");
}

TEST(Cli, ManualDtIsUsedAndAnAutoDtIgnoresIt) {
  const fs::path dir = sf::test::scratchDir();
  const auto manual = runCommand(kProgram + " --headless --steps 2 --set resolution=16 --set timestep=manual --set dt=0.1"
                                            " --stats " + (dir / "m.csv").string());
  ASSERT_EQ(manual.exitCode, 0) << manual.output;
  // dx/c = 1/16 s: 0.1 s is 1.6 times the acoustic limit, which the status line says.
  EXPECT_NE(manual.output.find("EXCEEDS the acoustic limit by 1.6x"), std::string::npos) << manual.output;
  EXPECT_NEAR(sf::test::readCsv(dir / "m.csv").numbers("dt").back(), 0.1, 1e-12);
  const auto automatic = runCommand(kProgram + " --headless --steps 1 --set resolution=16 --set dt=0");
  EXPECT_EQ(automatic.exitCode, 0) << "dt = 0 is only wrong when it is used\n" << automatic.output;
}

// The projection is an effect: a scene or --set switches it on, --describe marks its passes with
// its name, and a scene naming an effect the chapter does not offer fails at its line with the
// list of those it does.
TEST(Cli, TheProjectionIsAnEffectAndAnUnknownOneFailsAtItsLine) {
  const std::string scene = sf::test::scratchFile("projection.toml", "effects = [\"projection\"]\n[params]\njacobi = 3\n");
  const auto on = runCommand(kProgram + " --headless --describe --set resolution=16 --scene " + scene);
  ASSERT_EQ(on.exitCode, 0) << on.output;
  for (const char* pass : {"divergence  (projection)", "jacobi  (projection)", "project  (projection)"})
    EXPECT_NE(on.output.find(pass), std::string::npos) << pass << " in:\n" << on.output;
  const auto off = runCommand(kProgram + " --headless --describe --set resolution=16");
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("(projection)"), std::string::npos) << "off by default:\n" << off.output;

  const std::string unknown = sf::test::scratchFile("unknown.toml", "effects = [\"projection\", \"smoke\"]\n");
  expectRefused("--scene " + unknown, unknown + ":1:26: unknown effect 'smoke' (did you mean 'projection'?)");
  expectRefused("--scene " + unknown, "this chapter's effects: projection");
}
