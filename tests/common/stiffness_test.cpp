// Stiffness from the budget (app/stiffness.h), on a model whose every figure the test computes
// by hand: c = sqrt(k) (rho0 = 1, gamma = 1), dt(k) = safety min(dx / c, other), the shape of
// chapter 02's dt = auto with the advective and viscous limits folded into `other`.
#include <gtest/gtest.h>

#include <cmath>

#include "app/stiffness.h"

using sf::app::chooseStiffness;
using sf::app::StiffnessChoice;
using sf::app::StiffnessClock;
using sf::app::StiffnessModel;

namespace {

constexpr double kDx = 1.0 / 64, kSafety = 0.5, kFrame = 1.0 / 60;

StiffnessModel model(double other, double speedScale = 0) {
  StiffnessModel m;
  m.kMin = 1e-4;
  m.kMax = 1e4;
  m.dtAt = [other](double k) { return kSafety * std::min(kDx / std::sqrt(k), other); };
  m.soundAt = [](double k) { return std::sqrt(k); };
  m.speedScale = speedScale;
  return m;
}

}  // namespace

TEST(Stiffness, TheChosenKGivesTheDtTheBudgetNeedsAndNoStifferOne) {
  const double cost = 1e-3;  // 16 whole steps in a frame of 1/60 s
  const StiffnessChoice c = chooseStiffness(cost, kFrame, model(1.0));
  EXPECT_EQ(c.stepsPerFrame, 16);
  const double needed = kFrame / 16;
  EXPECT_NEAR(c.dtNeeded, needed, 1e-15);
  // safety dx / sqrt(k) = needed  =>  k = (safety dx / needed)^2
  const double k = std::pow(kSafety * kDx / needed, 2);
  EXPECT_NEAR(c.k, k, 1e-9 * k);
  EXPECT_EQ(c.bound, StiffnessChoice::Bound::Budget);
  EXPECT_GE(c.dt, needed * (1 - 1e-12)) << "the dt fits the budget";
  EXPECT_GE(16 * c.dt, kFrame * (1 - 1e-12)) << "16 steps of it cover a frame";
  EXPECT_GE(c.dt / cost, 1 - 1e-9) << "real time";
  EXPECT_TRUE(c.realtime());
  EXPECT_NEAR(c.c, std::sqrt(k), 1e-9 * std::sqrt(k));
  EXPECT_LT(model(1.0).dtAt(k * 1.001), needed) << "a stiffer k would not fit";
}

TEST(Stiffness, AStepDearerThanAFrameNeedsADtOfItsOwnCost) {
  const double cost = 0.05;  // three frames' worth: one step a frame, dt at least its cost
  const StiffnessChoice c = chooseStiffness(cost, kFrame, model(1.0));
  EXPECT_EQ(c.stepsPerFrame, 0);
  EXPECT_DOUBLE_EQ(c.dtNeeded, cost);
  EXPECT_NEAR(c.k, std::pow(kSafety * kDx / cost, 2), 1e-9 * std::pow(kSafety * kDx / cost, 2));
  EXPECT_GE(c.dt, cost * (1 - 1e-12));
}

TEST(Stiffness, NeverBelowTheFloorWhereTheSoundWouldBeSlowerThanTheFlow) {
  const double speed = 10;  // Mach 1 at c = 10: k = 100, stiffer than the budget's 56.25
  const StiffnessChoice c = chooseStiffness(1e-3, kFrame, model(1.0, speed));
  EXPECT_NEAR(c.kFloor, speed * speed, 1e-9 * speed * speed);
  EXPECT_NEAR(c.k, 100, 1e-7);
  EXPECT_GE(c.c, speed * (1 - 1e-12)) << "Mach <= 1";
  EXPECT_EQ(c.bound, StiffnessChoice::Bound::Floor);
  EXPECT_FALSE(c.realtime()) << "the floor costs the real time: dt = safety dx / 10 < the cost";
  EXPECT_NEAR(c.expectedFactor, kSafety * kDx / 10 / 1e-3, 1e-9);
  for (double cost : {1e-6, 1e-4, 1e-3, 1e-2, 1.0})
    EXPECT_GE(chooseStiffness(cost, kFrame, model(1.0, speed)).c, speed * (1 - 1e-12)) << cost;
}

TEST(Stiffness, RespectsTheOtherLimitsAndTheRange) {
  // The advective/viscous limit 1 ms caps dt (times safety) below the 1.04 ms the budget asks:
  // no k is soft enough; the stiffest with that dt is where the acoustic limit meets it,
  // dx / sqrt(k) = 1e-3, k = 244.
  const StiffnessChoice capped = chooseStiffness(1e-3, kFrame, model(1e-3));
  EXPECT_EQ(capped.bound, StiffnessChoice::Bound::Limits);
  const double meet = std::pow(kDx / 1e-3, 2);
  EXPECT_NEAR(capped.k, meet, 1e-6 * meet);
  EXPECT_LE(capped.dt, kSafety * 1e-3 * (1 + 1e-12)) << "never past the other limits";
  EXPECT_FALSE(capped.realtime());
  // A free step: the stiffest k of the range.
  const StiffnessChoice cheap = chooseStiffness(1e-8, kFrame, model(1.0));
  EXPECT_EQ(cheap.bound, StiffnessChoice::Bound::Stiffest);
  EXPECT_DOUBLE_EQ(cheap.k, 1e4);
  // A dear step whose dt would need a k below the range: the softest k there is, kMin.
  const StiffnessChoice dear = chooseStiffness(10.0, kFrame, model(1e3));
  EXPECT_NEAR(dear.k, 1e-4, 1e-4 * 1e-8);
  for (double cost : {1e-8, 1e-5, 1e-3, 0.1, 10.0}) {
    const StiffnessChoice c = chooseStiffness(cost, kFrame, model(1e-3, 2));
    EXPECT_GE(c.k, 1e-4) << cost;
    EXPECT_LE(c.k, 1e4) << cost;
    EXPECT_LE(c.dt, kSafety * 1e-3 * (1 + 1e-12)) << cost;
    EXPECT_DOUBLE_EQ(c.dt, model(1e-3).dtAt(c.k)) << "the dt reported is the solver's own at that k";
  }
}

TEST(Stiffness, TheClockChoosesAfterTheWarmUpThenAtMostOnceASecondAndOnlyOnAChange) {
  StiffnessClock clock(1.0, 0.1, 4);
  double cost = 0;
  clock.add(0.5);  // the first step compiles shaders: skipped
  for (int k = 0; k < 3; ++k) clock.add(0.002);
  EXPECT_FALSE(clock.due(0.1, kFrame, &cost)) << "three steps measured, four wanted";
  clock.add(0.002);
  ASSERT_TRUE(clock.due(0.1, kFrame, &cost));
  EXPECT_DOUBLE_EQ(cost, 0.002) << "the first step's 0.5 s is not in the mean";
  clock.add(0.004);
  EXPECT_FALSE(clock.due(0.6, kFrame, &cost)) << "half a second since the last look";
  EXPECT_TRUE(clock.due(1.2, kFrame, &cost)) << "the cost doubled";
  EXPECT_DOUBLE_EQ(cost, 0.004);
  clock.add(0.0041);
  EXPECT_FALSE(clock.due(2.3, kFrame, &cost)) << "the cost moved by 2.5 %: no new choice";
  clock.add(0.0041);
  EXPECT_TRUE(clock.due(3.4, 1.0 / 30, &cost)) << "the budget changed";
  EXPECT_FALSE(clock.due(5.0, 1.0 / 30, &cost)) << "no step since";
}
