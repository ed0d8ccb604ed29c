// The window's real-time pace (app/pace.h), on a fake clock: each step costs a fixed wall time,
// so what a frame takes and where the run stands are figures the test computes.
#include <gtest/gtest.h>

#include <cmath>

#include "app/pace.h"

using sf::app::Pace;

namespace {

constexpr double kFrame = 1.0 / 60;

struct PacedRun {
  double wall = 0, simulated = 0;
  int frames = 0;
};

// `frames` frames of a run whose steps are `dt` long and cost `cost` wall seconds each; a frame
// that ends early waits out its 1/60 s, as the window does.
PacedRun pace(Pace& p, int frames, double dt, double cost, bool* wasBehind = nullptr) {
  PacedRun r;
  p.restart(0, 0);
  for (int f = 0; f < frames; ++f, ++r.frames) {
    const double start = r.wall;
    p.beginFrame(start, r.simulated, kFrame);
    for (int steps = 0; p.stepMore(start, r.wall, r.simulated, dt, kFrame, steps); ++steps) {
      r.simulated += dt;
      r.wall += cost;
    }
    p.endFrame(start, r.simulated, kFrame);
    if (wasBehind && p.behind(r.wall)) *wasBehind = true;
    r.wall = std::max(r.wall, start + kFrame);
  }
  return r;
}

}  // namespace

TEST(Pace, AFrameTakesTheStepsThatBringTheRunToTheTimeItIsShown) {
  Pace p;
  p.restart(0, 0);
  // dt = 4 ms: the frame is shown at 1/60 s; the 4th step ends at 16 ms, a 5th would centre at 18 ms.
  int steps = 0;
  double simulated = 0;
  while (p.stepMore(0, 0, simulated, 0.004, kFrame, steps)) simulated += 0.004, ++steps;
  EXPECT_EQ(steps, 4);
  EXPECT_FALSE(p.stepMore(0, 0, 0.2, 0.004, kFrame, 0)) << "a run ahead of the clock waits";
}

TEST(Pace, ACheapRunKeepsLevelWithTheClock) {
  Pace p;
  bool behind = false;
  const PacedRun r = pace(p, 120, 0.004, 1e-4, &behind);  // two seconds of frames
  EXPECT_NEAR(r.simulated, r.wall, 0.004) << "within one step of the wall time";
  EXPECT_FALSE(behind);
}

TEST(Pace, ADearRunFallsBehindDropsItsDebtAndSaysSo) {
  Pace p;
  bool behind = false;
  // Each step costs 10 ms for 4 ms of flow: two steps a frame (the second starts within the
  // budget), 8 ms simulated per 20 ms frame.
  const PacedRun r = pace(p, 60, 0.004, 0.010, &behind);
  EXPECT_TRUE(behind);
  EXPECT_NEAR(r.simulated / r.wall, 0.008 / 0.020, 0.01) << "a factor of 0.4, not a race to catch up";
  EXPECT_LT(p.target(r.wall) - r.simulated, 2 * kFrame + 0.02) << "the debt stays about a frame, not growing";
  EXPECT_FALSE(p.behind(r.wall + 1.5)) << "a second after the last drop it is no longer behind";
}

TEST(Pace, AStallBetweenFramesIsDroppedNotRacedAfter) {
  // Half a second passes outside the stepping (the first frame's shaders compiling, a stalled
  // machine); steps are cheap, so a pace that kept that debt would take it back at once and run
  // ahead of the clock the test measures from the frame after the stall.
  Pace p;
  p.restart(0, 0);
  const double dt = 0.004, cost = 1e-5, stall = 0.5;
  double wall = stall, simulated = 0;
  p.beginFrame(wall, simulated, kFrame);
  EXPECT_TRUE(p.behind(wall)) << "the stall counts as falling behind";
  const double from = wall;
  for (int f = 0; f < 60; ++f) {
    const double start = wall;
    p.beginFrame(start, simulated, kFrame);
    for (int steps = 0; p.stepMore(start, wall, simulated, dt, kFrame, steps); ++steps) simulated += dt, wall += cost;
    p.endFrame(start, simulated, kFrame);
    wall = std::max(wall, start + kFrame);
  }
  EXPECT_NEAR(simulated, wall - from, kFrame + dt) << "level with the clock from the stall on, not " << stall << " s ahead";
}
