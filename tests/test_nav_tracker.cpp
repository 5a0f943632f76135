// Human velocity from a least-squares fit over the recent positions (§4.2; docs/models.md#human-tracking).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planning/human_tracker.h"

namespace hrisim {
namespace {

TEST(NavHumanTracker, FitsTheVelocityOfAStraightWalk) {
  HumanTracker tracker;
  EXPECT_TRUE(tracker.empty());
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.1 * k;
    tracker.Observe(t, Vec2(1.5, 4.0) + t * Vec2(0.0, -0.2), -kPi / 2);
  }
  const HumanEstimate e = tracker.Estimate();
  EXPECT_NEAR(e.velocity_mps.x(), 0.0, 1e-9);
  EXPECT_NEAR(e.velocity_mps.y(), -0.2, 1e-9);
  EXPECT_TRUE(e.position_m.isApprox(Vec2(1.5, 3.4)));
  EXPECT_NEAR(e.yaw_rad, -kPi / 2, 1e-12);
  EXPECT_TRUE(e.moving());
}

TEST(NavHumanTracker, UsesOnlyTheWindowAndSmoothsNoise) {
  HumanTrackerConfig cfg;
  cfg.window_s = 1.0;
  HumanTracker tracker(cfg);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  Vec2 p(0.0, 0.0);
  for (int k = 0; k < 100; ++k) {  // 5 s walking +x at 1 m/s, then 5 s at 0.5 m/s along +y
    const double t = 0.1 * k;
    const Vec2 v = t < 5.0 ? Vec2(1.0, 0.0) : Vec2(0.0, 0.5);
    if (k > 0) p += 0.1 * v;
    tracker.Observe(t, p + Vec2(noise(rng), noise(rng)), 0.0);
  }
  const HumanEstimate e = tracker.Estimate();
  EXPECT_NEAR(e.velocity_mps.x(), 0.0, 0.05) << "samples older than the window are forgotten";
  EXPECT_NEAR(e.velocity_mps.y(), 0.5, 0.05);
}

TEST(NavHumanTracker, StandingIsZeroAndTimeGoingBackRestarts) {
  HumanTracker tracker;
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.005);
  for (int k = 0; k < 20; ++k) tracker.Observe(0.05 * k, Vec2(2.0 + noise(rng), 1.0 + noise(rng)), 1.0);
  HumanEstimate e = tracker.Estimate();
  EXPECT_EQ(e.velocity_mps, Vec2::Zero()) << "jitter below min_speed_mps is standing";
  EXPECT_FALSE(e.moving());
  EXPECT_DOUBLE_EQ(e.yaw_rad, 1.0);

  tracker.Observe(0.0, Vec2(5.0, 5.0), 0.0);  // a new trial
  e = tracker.Estimate();
  EXPECT_EQ(e.position_m, Vec2(5.0, 5.0));
  EXPECT_EQ(e.velocity_mps, Vec2::Zero()) << "one sample has no velocity";
  tracker.Observe(0.5, Vec2(5.5, 5.0), 0.0);
  EXPECT_NEAR(tracker.Estimate().velocity_mps.x(), 1.0, 1e-9);
}

}  // namespace
}  // namespace hrisim
