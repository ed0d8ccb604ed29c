// Chapter 01's program as a user runs it: the README check (one Zalesak revolution with
// MacCormack, dumped, and its error computed here from dye.npy alone), and bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>

#include "app/files.h"
#include "gl/paths.h"
#include "support/csv.h"
#include "support/png.h"
#include "support/run_command.h"

namespace fs = std::filesystem;
using sf::test::readText;
using sf::test::runCommand;

namespace {
const std::string kProgram = sf::test::program("ch01_advection");
const std::string kZalesak = (sf::sourceRoot() / "chapters/01_advection/scenes/zalesak.toml").string();

// Zalesak's slotted disk from validation.md, written out here independently of the chapter's
// shapes.cpp: the unit square, centre (0.5, 0.75), radius 0.15, a slot 0.05 wide centred on
// x = 0.5 from the disk's bottom up to y = 0.85. Sampled at the cell centres.
std::vector<float> zalesak(int n) {
  std::vector<float> g(size_t(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const bool disk = std::hypot(x - 0.5, y - 0.75) <= 0.15;
      const bool slot = std::abs(x - 0.5) < 0.025 && y < 0.85;
      g[size_t(j) * n + i] = disk && !slot ? 1.0f : 0.0f;
    }
  return g;
}

double l1(const std::vector<float>& a, const std::vector<float>& b, int n) {
  double sum = 0;
  for (size_t k = 0; k < a.size(); ++k) sum += std::abs(double(a[k]) - b[k]);
  return sum / (double(n) * n);
}

// "one period (T = ...) = N steps" as the program prints it.
long periodSteps(const std::string& output) {
  std::smatch m;
  if (!std::regex_search(output, m, std::regex(R"(one period \(T = [^)]*\) = (\d+) steps)"))) return -1;
  return std::stol(m[1]);
}
}  // namespace

TEST(Cli, ZalesakRevolutionDumpMatchesAnIndependentExactSolution) {
  const int n = 128;  // the scene's 256 would take longer than a test should
  const std::string common = kProgram + " --headless --scene " + kZalesak + " --set scheme=maccormack --set resolution=128";
  const auto probe = runCommand(common + " --steps 0");
  ASSERT_EQ(probe.exitCode, 0) << probe.output;
  const long steps = periodSteps(probe.output);
  // 2 pi s at cfl 1: the corner cell centres turn at |u| = 0.70, so dt <= dx / 0.70.
  ASSERT_EQ(steps, 565) << probe.output;

  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand("cd " + dir.string() + " && " + common + " --steps " + std::to_string(steps) +
                            " --dump out/ --stats stats.csv");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto dye = sf::app::readNpy(dir / "out/dye.npy");
  ASSERT_EQ(dye.shape, (std::vector<size_t>{size_t(n), size_t(n)}));
  const std::vector<float> exact = zalesak(n);
  const double error = l1(dye.data, exact, n);
  // The disk covers 0.058 of the square; after 565 steps MacCormack has blurred its edge by a
  // few cells (measured L1 0.037; semi-Lagrangian: 0.061). Not blank, not blown up, clearly
  // better than semi-Lagrangian's.
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 0.05) << "L1 error of the MacCormack revolution";
  double mass = 0, mass0 = 0;
  for (size_t k = 0; k < exact.size(); ++k) mass += dye.data[k], mass0 += exact[k];
  EXPECT_NEAR(mass / mass0, 1.0, 0.02) << "the disk is still there";

  // The program's own exact field is the same disk, and its stats say the same error.
  const auto own = sf::app::readNpy(dir / "out/exact.npy");
  EXPECT_EQ(own.data, exact);
  for (const char* name : {"dye", "u", "v", "exact"})
    EXPECT_NE(readText(dir / "out/fields.json").find(std::string("\"name\": \"") + name + "\""), std::string::npos) << name;
  const sf::test::Csv stats = sf::test::readCsv(dir / "stats.csv");
  EXPECT_EQ(stats.numbers("step").back(), double(steps));
  EXPECT_EQ(stats.numbers("period_steps").back(), double(steps));
  EXPECT_NEAR(stats.numbers("l1_error").back(), error, 1e-6) << "l1_error column";
}

TEST(Cli, TranslationStatsAreTheSceneVelocity) {
  // A uniform flow of (0.3, -0.4): |u| = 0.5 in every cell, and no divergence.
  const fs::path dir = sf::test::scratchDir();
  const auto r = runCommand(kProgram + " --headless --set flow=translation --set translation_u=0.3 --set translation_v=-0.4"
                                       " --set resolution=32 --steps 5 --stats " + (dir / "s.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv stats = sf::test::readCsv(dir / "s.csv");
  const auto step = stats.numbers("step"), t = stats.numbers("t"), dt = stats.numbers("dt"), speed = stats.numbers("max_speed"),
             cfl = stats.numbers("cfl"), energy = stats.numbers("kinetic_energy"), divergence = stats.numbers("divergence_l2"),
             mass = stats.numbers("mass"), drift = stats.numbers("mass_drift");
  ASSERT_EQ(step.size(), 6u);
  const double dx = 1.0 / 32;
  for (size_t n = 0; n < step.size(); ++n) {
    SCOPED_TRACE("row " + std::to_string(n));
    // 0.3 and -0.4 are stored in fp32 (relative error 3e-8); the CSV keeps 9 digits.
    EXPECT_NEAR(speed[n], 0.5, 1e-7);
    EXPECT_NEAR(cfl[n], speed[n] * dt[n] / dx, 1e-8);
    EXPECT_LE(cfl[n], 1 + 1e-8) << "the cfl parameter's bound (default 1)";
    // ½ |u|² over the unit square: the flow's energy (the dye weighs nothing).
    EXPECT_NEAR(energy[n], 0.125, 1e-7);
    // A uniform flow has no divergence, even at the clamped edges: exactly 0 up to fp32 noise.
    EXPECT_LT(divergence[n], 1e-6);
    EXPECT_NEAR(t[n], n == 0 ? 0.0 : t[n - 1] + dt[n], 1e-9);
    EXPECT_NEAR(drift[n], (mass[n] - mass[0]) / mass[0], 1e-8);
  }
}

TEST(Cli, SchemeIsSetFromTheCommandLineAndBadValuesAreRefused) {
  const auto ok = runCommand(kProgram + " --headless --steps 2 --set scheme=bfecc --set resolution=32");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set scheme=upwind", {"maccormack"});
  sf::test::expectRefused(kProgram + " --headless --steps 1 --set cfl=20", {"cfl"});
}

TEST(Cli, DescribeListsTheSchemesPassesAndFieldsAndExitsZero) {
  const auto plain = runCommand(kProgram + " --describe --set scheme=semi-lagrangian --set resolution=32");
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_NE(plain.output.find("1. velocity  reads 0 texels a cell\n  2. advect  reads 9 texels a cell\n"), std::string::npos) << plain.output;
  // dye twice (ping-pong) and the 2-channel velocity, at 32^2 in fp32: (2 + 2) * 32 * 32 * 4 bytes.
  EXPECT_NE(plain.output.find("total: 3 fields, 16384 bytes"), std::string::npos) << plain.output;
  EXPECT_EQ(plain.output.find("forward"), std::string::npos) << plain.output;
  const auto bfecc = runCommand(kProgram + " --describe --set scheme=bfecc --set resolution=32");
  ASSERT_EQ(bfecc.exitCode, 0) << bfecc.output;
  for (const char* field : {"forward ", "backward ", "compensated "}) EXPECT_NE(bfecc.output.find(field), std::string::npos) << field;
  EXPECT_NE(bfecc.output.find("total: 6 fields, 28672 bytes"), std::string::npos) << "+ 3 one-channel fields\n" << bfecc.output;
}

TEST(Cli, UnknownShapeKindIsReportedAtItsLine) {
  const fs::path scene = sf::test::scratchFile("shape.toml", "[params]\nflow = \"rotation\"\n\n[[shape]]\nkind = \"triangle\"\n");
  sf::test::expectRefused(kProgram + " --headless --steps 1 --scene " + scene.string(), {scene.string() + ":5:", "slotted_disk"});
}

TEST(Cli, EveryShippedSceneRuns) {
  for (const auto& e : fs::directory_iterator(sf::sourceRoot() / "chapters/01_advection/scenes")) {
    const auto r = runCommand(kProgram + " --headless --steps 3 --set resolution=32 --scene " + e.path().string());
    EXPECT_EQ(r.exitCode, 0) << e.path() << "\n" << r.output;
    EXPECT_GT(periodSteps(r.output), 0) << r.output;
  }
}

// --learner names the learner's files the run's programs use: advect.glsl always, maccormack.glsl
// only when the scheme builds the MacCormack pass.
TEST(Cli, LearnerRunNamesTheLearnersFilesInUse) {
  const std::string inUse = "01_advection: --learner: yours: ";
  const auto plain = runCommand(kProgram + " --headless --learner --steps 1");
  EXPECT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_NE(plain.output.find(inUse + "exercises/01_advection/advect.glsl (01.1)\n"), std::string::npos) << plain.output;

  const auto mac = runCommand(kProgram + " --headless --learner --steps 1 --set scheme=maccormack");
  EXPECT_EQ(mac.exitCode, 0) << mac.output;
  EXPECT_NE(mac.output.find(inUse + "exercises/01_advection/advect.glsl (01.1), exercises/01_advection/maccormack.glsl (01.2)\n"),
            std::string::npos)
      << mac.output;

  const auto reference = runCommand(kProgram + " --headless --steps 1");
  EXPECT_EQ(reference.output.find("--learner"), std::string::npos) << reference.output;
}

// A learner's file that is gone is an error naming it, not the reference answer in its place.
TEST(Cli, LearnerTreeMissingAnExerciseFileExitsTwoNamingIt) {
  const fs::path tree = sf::test::scratchDir();
  fs::copy(sf::sourceRoot() / "shaders", tree / "shaders", fs::copy_options::recursive);
  fs::copy(sf::sourceRoot() / "exercises", tree / "exercises", fs::copy_options::recursive);
  fs::remove(tree / "exercises/01_advection/maccormack.glsl");
  const std::string run = "SF_ROOT='" + tree.string() + "' " + kProgram + " --headless --learner --steps 1";

  sf::test::expectRefused(run + " --set scheme=maccormack", {(tree / "exercises/01_advection/maccormack.glsl").string() + " is missing", "exercise 01.2"});
  // Without MacCormack no program includes it: nothing stands in for it, and the run goes on.
  const auto semiLagrangian = runCommand(run);
  EXPECT_EQ(semiLagrangian.exitCode, 0) << semiLagrangian.output;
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
  // The top-right corner of the default scene holds no dye: lib/colormap.glsl's diverging(0.5), grey 0.865.
  const unsigned char* c = p.at(p.width - 1, 0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(int(c[k]), 221, 2) << "channel " << k << ": an empty cell is not the map's middle";
}
