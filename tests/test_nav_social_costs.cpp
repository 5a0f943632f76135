// Shapes of the social cost functions and ContextCost's φ (thesis §2.5, §3.2.4.2, §3.3.3).
#include <gtest/gtest.h>

#include <cmath>

#include "planning/social_costs.h"

namespace hrisim {
namespace {

constexpr double kDeg = kPi / 180.0;

HumanEstimate Standing(Vec2 p, double yaw_rad) {
  HumanEstimate h;
  h.position_m = p;
  h.yaw_rad = yaw_rad;
  return h;
}

HumanEstimate Walking(Vec2 p, Vec2 v) {
  HumanEstimate h;
  h.position_m = p;
  h.velocity_mps = v;
  h.yaw_rad = std::atan2(v.y(), v.x());
  return h;
}

TEST(NavSocialCosts, SafetyPeaksAtTheHumanDecaysAndVanishes) {
  const HumanEstimate h = Standing({1.0, 2.0}, 0.0);
  const SafetyParams params;
  EXPECT_DOUBLE_EQ(SafetyCost(h, h.position_m, params), 1.0);
  double previous = 1.0;
  for (double d = 0.1; d < params.cutoff_m; d += 0.1) {
    const double c = SafetyCost(h, h.position_m + Vec2(0.0, d), params);
    EXPECT_LT(c, previous) << d;
    EXPECT_GT(c, 0.0) << d;
    previous = c;
  }
  EXPECT_EQ(SafetyCost(h, h.position_m + Vec2(params.cutoff_m, 0.0), params), 0.0);
  EXPECT_EQ(SafetyCost(h, h.position_m + Vec2(5.0, 5.0), params), 0.0);
  // Isotropic: the same at the same distance in any direction.
  EXPECT_NEAR(SafetyCost(h, h.position_m + Vec2(0.6, 0.0)), SafetyCost(h, h.position_m + Vec2(0.0, -0.6)), 1e-12);
}

TEST(NavSocialCosts, VisibilityIsHigherBehindAStandingHumanThanInFront) {
  const HumanEstimate h = Standing({0.0, 0.0}, 0.0);  // facing +x
  const VisibilityParams params;
  EXPECT_EQ(VisibilityCost(h, {1.0, 0.0}, params), 0.0) << "in the field of view";
  EXPECT_EQ(VisibilityCost(h, {0.6, 0.35}, params), 0.0) << "30° off axis, inside 45°";
  const double behind = VisibilityCost(h, {-1.0, 0.0}, params);
  const double side = VisibilityCost(h, {0.0, 1.0}, params);
  EXPECT_GT(behind, side);
  EXPECT_GT(side, 0.0);
  EXPECT_GT(VisibilityCost(h, {-0.5, 0.0}, params), behind) << "decays with distance";
  EXPECT_EQ(VisibilityCost(h, {-params.cutoff_m - 0.01, 0.0}, params), 0.0);
  EXPECT_LE(VisibilityCost(h, {-1e-3, 0.0}, params), 1.0);
  // Turning the human turns the cost.
  const HumanEstimate turned = Standing({0.0, 0.0}, kPi);
  EXPECT_EQ(VisibilityCost(turned, {-1.0, 0.0}, params), 0.0);
  EXPECT_NEAR(VisibilityCost(turned, {1.0, 0.0}, params), behind, 1e-12);
}

// HANP's shapes (Sisbot et al. 2007 as implemented in Move3D): visibility jumps to a quarter of
// its maximum at the edge of the ±45° field of view, is half of it at the side, falls with
// cos²(π d / 2R); safety is a steep bell that is negligible beyond ≈ 1 m.
TEST(NavSocialCosts, ShapesFollowHanp) {
  const HumanEstimate h = Standing({0.0, 0.0}, 0.0);  // facing +x
  const VisibilityParams v;
  const double behind = VisibilityCost(h, {-1e-6, 0.0}, v);
  EXPECT_NEAR(behind, 1.0, 1e-6);
  const Vec2 edge = 0.5 * Vec2(std::cos(46 * kDeg), std::sin(46 * kDeg));
  EXPECT_NEAR(VisibilityCost(h, edge, v) / std::pow(std::cos(0.5 * kPi * 0.5 / v.cutoff_m), 2), 0.26, 0.01);
  EXPECT_NEAR(VisibilityCost(h, {0.0, 1e-6}, v), 0.5, 0.01) << "at the side";
  EXPECT_NEAR(VisibilityCost(h, {-1.0, 0.0}, v), 0.5, 1e-9) << "cos²(π/4) at half the radius";
  const SafetyParams s;
  EXPECT_DOUBLE_EQ(SafetyCost(h, {0.0, 0.0}, s), 1.0);
  EXPECT_NEAR(SafetyCost(h, {0.5, 0.0}, s), 0.090, 0.002);
  const StaticCostParams st;
  EXPECT_LT(SafetyCost(h, {1.0, 0.0}, s), st.zero_below) << "HANP ignores it beyond ≈ 1 m";
  // Behind the person visibility outweighs safety from ≈ 0.6 m on.
  EXPECT_GT(st.visibility_weight * VisibilityCost(h, {-0.8, 0.0}, v), SafetyCost(h, {-0.8, 0.0}, s));
}

TEST(NavSocialCosts, HiddenZoneCostsOnlyWhereAnObstacleHidesTheCell) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {4, 4}, 0.1);
  for (int y = 15; y < 25; ++y) grid.occluding[grid.Index({20, y})] = 1;  // wall x ∈ [2.0, 2.1]
  const HumanEstimate h = Standing({1.0, 2.0}, 0.0);
  const HiddenZoneParams params;
  const double hidden_near = HiddenZoneCost(h, {2.45, 2.0}, grid, params);
  const double hidden_far = HiddenZoneCost(h, {3.05, 2.0}, grid, params);
  EXPECT_GT(hidden_near, 0.0);
  EXPECT_GT(hidden_near, hidden_far) << "decays with distance from the human";
  EXPECT_GT(hidden_far, 0.0);
  EXPECT_EQ(HiddenZoneCost(h, {1.0, 3.45}, grid, params), 0.0) << "same distance, in the open";
  EXPECT_EQ(HiddenZoneCost(h, {1.0 + params.range_m + 0.05, 2.0}, grid, params), 0.0) << "beyond range";
  // Without the wall nothing is hidden.
  const OccupancyGrid open = MakeEmptyGrid({0, 0}, {4, 4}, 0.1);
  EXPECT_EQ(HiddenZoneCost(h, {2.45, 2.0}, open, params), 0.0);
}

TEST(NavSocialCosts, PredictiveCostLiesAheadOfAWalkerAndBehindAStander) {
  const PredictiveParams params;
  const HumanEstimate walker = Walking({0.0, 0.0}, {0.5, 0.0});
  EXPECT_DOUBLE_EQ(PredictiveCost(walker, {0.0, 0.0}, params), 1.0);
  const double ahead = PredictiveCost(walker, {1.0, 0.0}, params);
  const double behind = PredictiveCost(walker, {-1.0, 0.0}, params);
  const double beside = PredictiveCost(walker, {0.0, 1.0}, params);
  EXPECT_GT(ahead, 0.3);
  EXPECT_GT(ahead, 10 * behind);
  EXPECT_GT(ahead, beside);
  EXPECT_GT(PredictiveCost(walker, {0.5, 0.0}, params), ahead) << "decays ahead";
  EXPECT_EQ(PredictiveCost(walker, {PredictiveCostRange(walker, params) + 0.01, 0.0}, params), 0.0);
  // Faster walkers reach further ahead.
  EXPECT_GT(PredictiveCost(Walking({0, 0}, {1.0, 0.0}), {1.5, 0.0}, params),
            PredictiveCost(Walking({0, 0}, {0.2, 0.0}), {1.5, 0.0}, params));

  const HumanEstimate stander = Standing({0.0, 0.0}, 0.0);  // facing +x
  EXPECT_GT(PredictiveCost(stander, {-0.8, 0.0}, params), PredictiveCost(stander, {0.8, 0.0}, params));
  EXPECT_EQ(PredictiveCost(stander, {4.0, 0.0}, params), 0.0);
}

TEST(NavSocialCosts, ContextFactorFollowsSpecNotPrintedEquation) {
  const ContextParams params;                                     // d_low 1 m, d_high 2 m, α_max 80°
  const HumanEstimate walker = Walking({0.0, 0.0}, {-0.2, 0.0});  // walks towards −x
  const Vec2 head_on = {1.0, 0.0};                                // a robot heading +x meets it head-on
  EXPECT_NEAR(ContextAngle(walker, head_on), 0.0, 1e-12);
  EXPECT_NEAR(ContextAngle(walker, {0.0, 1.0}), kPi / 2, 1e-12);
  EXPECT_NEAR(ContextAngle(walker, {-1.0, 0.0}), kPi, 1e-12);

  // Standing: no heading → 1 whatever the direction.
  const HumanEstimate stander = Standing({0.0, 0.0}, 0.0);
  EXPECT_EQ(ContextFactor(stander, {-0.5, 0.0}, {0.0, 1.0}, params), 1.0);
  EXPECT_EQ(ContextFactor(stander, {-1.5, 3.0}, {-1.0, 0.0}, params), 1.0);

  // d_p ≤ d_low head-on → 1 (a point on the projected path, and one 0.9 m beside it).
  EXPECT_EQ(ContextFactor(walker, {-1.5, 0.0}, head_on, params), 1.0);
  EXPECT_EQ(ContextFactor(walker, {-1.5, 0.9}, head_on, params), 1.0);
  // α ≥ α_max → 0 even on the path.
  const Vec2 at_80 = {std::cos(80 * kDeg), std::sin(80 * kDeg)};
  EXPECT_EQ(ContextFactor(walker, {-1.5, 0.0}, at_80, params), 0.0);
  EXPECT_EQ(ContextFactor(walker, {-1.5, 0.0}, {0.0, -1.0}, params), 0.0);
  // d_p ≥ d_high → 0 even head-on. Behind the walker d_p is the distance to the walker itself.
  EXPECT_EQ(ContextFactor(walker, {-1.5, 2.0}, head_on, params), 0.0);
  EXPECT_EQ(ContextFactor(walker, {2.5, 0.0}, head_on, params), 0.0);
  EXPECT_EQ(ContextFactor(walker, {0.8, 0.0}, head_on, params), 1.0);
  EXPECT_NEAR(ContextFactor(walker, {1.5, 0.0}, head_on, params), 0.5, 1e-12);
  EXPECT_NEAR(ProjectedPathDistance(walker, {1.5, 0.0}), 1.5, 1e-12);
  EXPECT_NEAR(ProjectedPathDistance(walker, {-3.0, 1.2}), 1.2, 1e-12);

  // The erratum: at d_p = d_low and α = α_max / 2 the text gives 0.5, the printed Eq. 3.5 gives 0.
  const Vec2 at_40 = {std::cos(40 * kDeg), std::sin(40 * kDeg)};
  EXPECT_NEAR(ContextFactor(walker, {-1.5, 1.0}, at_40, params), 0.5, 1e-9);
  EXPECT_NEAR(ContextFactor(walker, {-1.5, 1.5}, head_on, params), 0.5, 1e-12);

  // Monotone in between: non-increasing in d_p and in α, and strictly inside the open ranges.
  double previous = 2.0;
  for (double d = 0.0; d <= 2.2; d += 0.05) {
    const double phi = ContextFactor(walker, {-1.5, d}, at_40, params);
    EXPECT_LE(phi, previous + 1e-12) << d;
    if (d > 1.0 + 1e-9 && d < 2.0 - 1e-9) {
      EXPECT_LT(phi, previous) << d;
    }
    previous = phi;
  }
  previous = 2.0;
  for (double a = 0.0; a <= 90.0; a += 2.5) {
    const double phi = ContextFactor(walker, {-1.5, 0.3}, {std::cos(a * kDeg), std::sin(a * kDeg)}, params);
    EXPECT_LE(phi, previous + 1e-12) << a;
    if (a > 0.0 && a < 80.0 - 1e-9) {
      EXPECT_LT(phi, previous) << a;
    }
    EXPECT_GE(phi, 0.0);
    EXPECT_LE(phi, 1.0);
    previous = phi;
  }
}

TEST(NavSocialCosts, StaticSocialCostIsTheMaxOfItsFunctions) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {4, 4}, 0.1);
  for (int y = 0; y < 40; ++y) grid.occluding[grid.Index({25, y})] = 1;
  const HumanEstimate h = Standing({2.0, 2.0}, 0.0);
  const StaticCostParams params;
  for (const Vec2& p : {Vec2(2.3, 2.0), Vec2(1.2, 2.1), Vec2(2.8, 2.5), Vec2(3.0, 1.0), Vec2(0.2, 0.2)}) {
    double expected =
        std::max({SafetyCost(h, p, params.safety), params.visibility_weight * VisibilityCost(h, p, params.visibility),
                  params.hidden_weight * HiddenZoneCost(h, p, grid, params.hidden)});
    if (expected < params.zero_below) expected = 0.0;
    EXPECT_DOUBLE_EQ(StaticSocialCost(h, p, grid, params), expected) << p.transpose();
  }
  EXPECT_GT(params.hidden_weight * HiddenZoneCost(h, {2.8, 2.5}, grid, params.hidden),
            SafetyCost(h, {2.8, 2.5}, params.safety))
      << "the test must exercise the hidden-zone branch";
}

}  // namespace
}  // namespace hrisim
