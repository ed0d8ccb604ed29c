// The realtime factor (app/realtime.h): simulated seconds per wall second, fed by hand — no
// clock, so the figures are exact. N steps of dt in T wall seconds give N dt / T overall; the
// recent figure forgets steps older than its window but never the last one.
#include <gtest/gtest.h>

#include "app/realtime.h"

using sf::app::RealtimeMeter;

TEST(Realtime, NStepsOfDtInTWallSecondsGiveNDtOverT) {
  RealtimeMeter meter;
  EXPECT_EQ(meter.overall(), 0) << "no step yet";
  EXPECT_EQ(meter.recent(), 0);
  const int n = 40;
  const double dt = 0.004, wall = 0.002;  // each step 2 ms of wall time: twice real time
  for (int k = 0; k < n; ++k) meter.add(dt, wall);
  EXPECT_DOUBLE_EQ(meter.overall(), n * dt / (n * wall));
  EXPECT_DOUBLE_EQ(meter.overall(), 2.0);
}

TEST(Realtime, TheRecentFactorForgetsStepsOlderThanItsWindow) {
  RealtimeMeter meter(1.0);
  for (int k = 0; k < 10; ++k) meter.add(0.01, 0.5);   // 5 s at a fiftieth of real time
  for (int k = 0; k < 20; ++k) meter.add(0.01, 0.05);  // then 1 s at a fifth
  EXPECT_NEAR(meter.recent(), 0.2, 1e-12) << "the last second holds only the fast steps";
  EXPECT_NEAR(meter.overall(), 0.3 / 6.0, 1e-12) << "overall: 0.3 simulated s in 6 wall s";
  meter.add(1.0, 4.0);  // one step longer than the window: it alone is recent
  EXPECT_NEAR(meter.recent(), 0.25, 1e-12);
  meter.reset();
  EXPECT_EQ(meter.overall(), 0);
  EXPECT_EQ(meter.recent(), 0);
}
