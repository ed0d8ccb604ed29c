// What weak compressibility costs (density_pressure::compressibility, the stats columns
// density_error and mach): checked against states whose answer is known without the solver — a
// uniform gas has none, a bump's error is its amplitude, a uniform flow's Mach number is |u|/c
// with c worked out here from k, gamma and rho0 — and through the program, on the pulse scene.
#include <gtest/gtest.h>

#include <cmath>

#include "density_pressure_cpu.h"
#include "gl/paths.h"
#include "support/csv.h"
#include "support/run_command.h"

using density_pressure::compressibility;
using density_pressure::EquationOfState;
using sf::cpu::Grid;

namespace {
constexpr int kN = 32;
const auto kSound = [](const EquationOfState& eos) { return [eos](double r) { return density_pressure::soundSpeedAt(eos, r); }; };
}  // namespace

TEST(Compressibility, AUniformGasAtRestHasNone) {
  const EquationOfState eos{2.0f, 1.5f, 3, false};
  const auto c = compressibility(Grid::Constant(kN, kN, 1.5f), {Grid::Zero(kN, kN), Grid::Zero(kN, kN)}, 1.5, kSound(eos));
  EXPECT_EQ(c.densityError, 0);
  EXPECT_EQ(c.mach, 0);
}

TEST(Compressibility, ABumpsDensityErrorIsItsAmplitudeAndAFlowsMachIsSpeedOverSound) {
  // k = 2, gamma = 3, rho0 = 1.5: c(rho) = sqrt(dP/drho) = sqrt(k gamma / rho0 (rho/rho0)^(gamma-1)).
  const double k = 2, gamma = 3, rho0 = 1.5, amplitude = 0.2;
  const EquationOfState eos{float(k), float(rho0), int(gamma), false};
  Grid rho = Grid::Constant(kN, kN, float(rho0)), u = Grid::Zero(kN, kN), v = Grid::Zero(kN, kN);
  rho(10, 12) = float(rho0 * (1 + amplitude));
  rho(20, 5) = float(rho0 * (1 - amplitude / 2));  // a thinner cell, smaller than the bump
  EXPECT_NEAR(compressibility(rho, {u, v}, rho0, kSound(eos)).densityError, amplitude, 1e-6);
  // A gas's rarefaction counts as much as its compression: a hole deeper than the bump is the error.
  Grid holed = rho;
  holed(3, 3) = float(rho0 * (1 - 1.5 * amplitude));
  EXPECT_NEAR(compressibility(holed, {u, v}, rho0, kSound(eos)).densityError, 1.5 * amplitude, 1e-6);

  // A uniform flow (0.3, 0.4), |u| = 0.5: fastest relative to sound where the gas is thinnest
  // (gamma > 1 makes sound slower there).
  u.setConstant(0.3f);
  v.setConstant(0.4f);
  const double thin = rho0 * (1 - amplitude / 2);
  const double cThin = std::sqrt(k * gamma / rho0 * std::pow(thin / rho0, gamma - 1));
  EXPECT_NEAR(compressibility(rho, {u, v}, rho0, kSound(eos)).mach, 0.5 / cThin, 1e-5);

  // The liquid: only the cells the mask counts, and only their compression.
  Grid fluid = Grid::Zero(kN, kN);
  fluid(20, 5) = 1;  // the thin cell alone: no compression at all
  EXPECT_EQ(compressibility(rho, {u, v}, rho0, kSound(eos), fluid, true).densityError, 0);
  fluid(10, 12) = 1;
  EXPECT_NEAR(compressibility(rho, {u, v}, rho0, kSound(eos), fluid, true).densityError, amplitude, 1e-6);
}

TEST(Compressibility, UnderThePressureClampAThinCellTakesTheSoundOfRestDensity) {
  // With the clamp, sound vanishes below rho0 (P is flat there): the cell's Mach number is taken
  // with c at rho0, sqrt(k gamma / rho0), not divided by 0.
  const double k = 200, rho0 = 1;
  const EquationOfState eos{float(k), float(rho0), 1, true};
  const Grid rho = Grid::Constant(kN, kN, 0.5f), u = Grid::Constant(kN, kN, 1.0f), v = Grid::Zero(kN, kN);
  EXPECT_NEAR(compressibility(rho, {u, v}, rho0, kSound(eos)).mach, 1 / std::sqrt(k / rho0), 1e-6);
}

TEST(Compressibility, ThePulsesStatsStartAtItsAmplitudeAndAtRest) {
  // pulse.toml: a bump 10 % above rho0 in a gas at rest; the stats' first row says so.
  const std::string stats = sf::test::scratchDir() + "/stats.csv";
  const auto r = sf::test::runCommand(sf::test::program("ch02_density_pressure") + " --headless --steps 2 --set resolution=64 --scene " +
                                      (sf::sourceRoot() / "chapters/02_density_pressure/scenes/pulse.toml").string() +
                                      " --stats " + stats);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const sf::test::Csv csv = sf::test::readCsv(stats);
  const auto error = csv.numbers("density_error"), mach = csv.numbers("mach"), speed = csv.numbers("max_speed");
  const auto sound = csv.numbers("sound_speed");
  EXPECT_NEAR(error[0], 0.1, 0.01) << "the bump's peak, sampled at the nearest cell centre";
  EXPECT_EQ(mach[0], 0);
  // Once it moves: no faster than its fastest cell over the slowest sound (c at rho0 here, gamma 1).
  EXPECT_GT(mach[2], 0);
  EXPECT_LE(mach[2], speed[2] / sound[2] + 1e-6);
}
