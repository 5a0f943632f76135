// The periodic corridor (docs/crowds.md#periodic-corridor): a crowd member leaving the band at
// one end re-enters at the other with its lateral position and velocity, and the crowd models
// see their neighbours across the seam as if adjacent. Real trials (MuJoCo, the trial loop) in
// models/worlds/fd_corridor.xml, whose walls run along x in [0, 60] m.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/core.h>

#include "common/periodic.h"
#include "crowd/social_force.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

constexpr double kFrom = 15.0, kTo = 45.0;  // the band inside the corridor's walls

TrialResult RunBand(const std::string& yaml) {
  const Scenario s = test::ScenarioFromYaml(yaml);
  TrialOptions o;
  o.record_trajectory = true;
  TrialResult r = RunTrial(s, 7, o);
  EXPECT_NE(r.outcome, TrialOutcome::kError) << r.message;
  return r;
}

std::string Header(bool periodic, double timeout_s) {
  return fmt::format(
      "world: $WORLDS/fd_corridor.xml\n"
      "timing: {{timeout_s: {}, record_period_s: 0.1}}\n"
      "{}"
      "agents:\n",
      timeout_s, periodic ? fmt::format("periodic: {{axis: x, from_m: {}, to_m: {}}}\n", kFrom, kTo) : "");
}

TEST(PeriodicBand, WrapsPointsAndTakesTheNearestImage) {
  const PeriodicBand b{0, 15.0, 45.0};
  EXPECT_DOUBLE_EQ(b.Wrap(Vec2(45.25, 0.7)).x(), 15.25);
  EXPECT_DOUBLE_EQ(b.Wrap(Vec2(45.25, 0.7)).y(), 0.7);
  EXPECT_DOUBLE_EQ(b.Wrap(Vec2(14.5, -1)).x(), 44.5);
  EXPECT_DOUBLE_EQ(b.Wrap(Vec2(45.0, 0)).x(), 15.0);  // [from, to): the end is the start
  EXPECT_DOUBLE_EQ(b.Wrap(Vec2(20.0, 3)).x(), 20.0);
  EXPECT_NEAR(b.MinImage(Vec2(-29.9, 1)).x(), 0.1, 1e-12);
  EXPECT_NEAR(b.MinImage(Vec2(29.5, 1)).x(), -0.5, 1e-12);
  EXPECT_EQ(b.MinImage(Vec2(29.5, 1)).y(), 1.0);
  const Vec2 small(0.0268, -0.001);  // one step's motion keeps its bits
  EXPECT_EQ(b.MinImage(small), small);
  const PeriodicBand off;
  EXPECT_EQ(off.Wrap(Vec2(100, 0)), Vec2(100, 0));
  EXPECT_EQ(off.MinImage(Vec2(-40, 0)), Vec2(-40, 0));
}

TEST(PeriodicCorridor, PersonWalkingThroughTheSeamKeepsItsSpeedAndLateralPosition) {
  // Off the centre line (the walls pull it sideways a little): through the seam it walks exactly
  // as the same person does over a stretch of the corridor without a band.
  auto walker = [](const std::string& model, double x_m, bool periodic) {
    return RunBand(
        Header(periodic, 8.0) +
        fmt::format("  - {{name: p, kind: human, start: [{}, 0.7, 0], behaviour: {{type: {}, goal: [300, 0.7], "
                    "speed_sd_mps: 0, initial_velocity_mps: [1.34, 0]}}}}\n",
                    x_m, model));
  };
  const PeriodicBand band{0, kFrom, kTo};
  for (const char* model : {"social_force", "orca", "power_law"}) {
    SCOPED_TRACE(model);
    const TrialResult r = walker(model, 42.0, true);
    const TrialResult ref = walker(model, 22.0, false);  // 20 m behind, never wrapping
    ASSERT_GT(r.trajectory.size(), 70u);
    ASSERT_EQ(r.trajectory.size(), ref.trajectory.size());
    bool wrapped = false;
    double previous_x = r.trajectory.front().poses[0].x_m;
    for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
      const TrajectorySample &s = r.trajectory[k], &t = ref.trajectory[k];
      const Pose2 p = s.poses[0];
      EXPECT_GE(p.x_m, kFrom);
      EXPECT_LT(p.x_m, kTo);
      // Within a micrometre: the goal's direction differs by the 20 m (the pull to y = 0.7 is
      // (0.7 − y)/258 against /278 rad), nothing else.
      EXPECT_NEAR(band.MinImage(Vec2(p.x_m - t.poses[0].x_m - 20.0, 0)).x(), 0, 1e-6) << "t " << s.t_s;
      EXPECT_NEAR(p.y_m, t.poses[0].y_m, 1e-6) << "t " << s.t_s;
      EXPECT_NEAR(s.speeds_mps[0], t.speeds_mps[0], 1e-6) << "t " << s.t_s;  // the mean since the last row
      if (k > 0) {
        EXPECT_NEAR(s.speeds_mps[0], 1.34, 0.01) << "t " << s.t_s;
      }
      wrapped = wrapped || p.x_m < previous_x;
      previous_x = p.x_m;
    }
    EXPECT_TRUE(wrapped) << "the person never crossed the seam";
    EXPECT_NEAR(r.agents[0].path_length_m, ref.agents[0].path_length_m, 1e-6);
    EXPECT_NEAR(r.agents[0].path_length_m, 1.34 * 8.0, 0.05);
  }
}

// Two people 0.6 m apart along the corridor, b ahead and 0.15 m to the side, b slower: placed
// across the seam (a at 44.99, b at 15.59) and in the band's middle (a at 29.99, b at 30.59).
// The goals are the same distance ahead of each pair once a has crossed the seam (in its first
// 7 ms): goal_x 300 across the seam, 315 in the middle. (With a at 44.8, 0.15 s before the
// seam, the goal's 30 m farther pull in that time alone moved the pair by up to 24 µm.)
std::string Pair(const std::string& model, double ax, double bx, bool periodic, double goal_x) {
  return Header(periodic, 4.0) +
         fmt::format(
             "  - {{name: a, kind: human, start: [{0}, 0, 0], behaviour: {{type: {2}, goal: [{3}, 0], "
             "preferred_speed_mps: 1.4, speed_sd_mps: 0, initial_velocity_mps: [1.4, 0]}}}}\n"
             "  - {{name: b, kind: human, start: [{1}, 0.15, 0], behaviour: {{type: {2}, goal: [{3}, 0.15], "
             "preferred_speed_mps: 0.8, speed_sd_mps: 0, initial_velocity_mps: [0.8, 0]}}}}\n",
             ax, bx, model, goal_x);
}

TEST(PeriodicCorridor, PeopleAcrossTheSeamInteractAsIfAdjacent) {
  for (const std::string model :
       {"social_force", "social_force, force_model: helbing_molnar1995", "orca", "power_law"}) {
    SCOPED_TRACE(model);
    const TrialResult seam = RunBand(Pair(model, 44.99, 15.59, true, 300));
    const TrialResult middle = RunBand(Pair(model, 29.99, 30.59, true, 315));
    const TrialResult apart = RunBand(Pair(model, 44.99, 15.59, false, 300));  // no band: 29.4 m apart
    ASSERT_EQ(seam.trajectory.size(), middle.trajectory.size());
    const PeriodicBand band{0, kFrom, kTo};
    double largest_effect_m = 0;
    for (std::size_t k = 0; k < seam.trajectory.size(); ++k) {
      const TrajectorySample &s = seam.trajectory[k], &m = middle.trajectory[k], &f = apart.trajectory[k];
      for (int i = 0; i < 2; ++i) {
        // The same motion: positions 15 m apart along the band, speeds and lateral positions
        // equal to a micrometre.
        EXPECT_NEAR(band.MinImage(s.poses[i].position() - m.poses[i].position() - Vec2(15, 0)).norm(), 0, 1e-6)
            << "agent " << i << " t " << s.t_s;
        EXPECT_NEAR(s.speeds_mps[i], m.speeds_mps[i], 1e-6) << "agent " << i << " t " << s.t_s;
      }
      // Without the band they do not meet: the interaction is what differs.
      largest_effect_m = std::max(
          largest_effect_m, std::abs(s.poses[0].y_m - f.poses[0].y_m) + std::abs(s.speeds_mps[0] - f.speeds_mps[0]));
    }
    EXPECT_GT(largest_effect_m, 0.05) << "the pair does not interact: the test could not fail";
  }
}

TEST(PeriodicCorridor, BadKeysNameTheirPlace) {
  auto error = [](const std::string& periodic, const std::string& person = "start: [20, 0, 0]") {
    return test::ConfigErrorOf([&] {
      test::ScenarioFromYaml("world: $WORLDS/fd_corridor.xml\nperiodic: " + periodic +
                             "\nagents:\n  - {name: p, kind: human, " + person +
                             ", behaviour: {type: social_force, goal: [300, 0]}}\n");
    });
  };
  EXPECT_NE(error("{axis: z, from_m: 15, to_m: 45}").find("scenario.yaml:2:18: unknown axis 'z'; expected x or y"),
            std::string::npos)
      << error("{axis: z, from_m: 15, to_m: 45}");
  EXPECT_NE(error("{axis: x, from_m: 15, to_m: 10}").find("scenario.yaml:2:39: to_m must be"), std::string::npos)
      << error("{axis: x, from_m: 15, to_m: 10}");
  const std::string unknown = error("{axis: x, from_m: 15, to_m: 45, wrap: true}");
  EXPECT_NE(unknown.find("scenario.yaml:2:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("wrap"), std::string::npos) << unknown;
  EXPECT_NE(error("{axis: x, from_m: 15}").find("scenario.yaml:2:11"), std::string::npos)
      << error("{axis: x, from_m: 15}");
  EXPECT_NE(error("[x, 15, 45]").find("scenario.yaml:2:11: expected a map"), std::string::npos) << error("[x, 15, 45]");
  // Every pair must meet through one image: a band shorter than twice the range is refused.
  const std::string shorter = error("{axis: x, from_m: 15, to_m: 20}");
  EXPECT_NE(shorter.find("scenario.yaml:4:"), std::string::npos) << shorter;
  EXPECT_NE(shorter.find("shorter than twice this person's neighbour range (3 m)"), std::string::npos) << shorter;
  const std::string outside = error("{axis: x, from_m: 15, to_m: 45}", "start: [50, 0, 0]");
  EXPECT_NE(outside.find("outside the periodic band [15, 45) m"), std::string::npos) << outside;
}

}  // namespace
}  // namespace hrisim

namespace hrisim {
namespace {

// The fundamental diagram's causes (docs/human-validation.md, "Why the models miss in the
// periodic band"): the net force on one walker of the periodic band's co-moving lattice (every
// neighbour within the 3 m range at one velocity), from hrisim's own force functions.
Vec2 LatticeForce(double rho, bool helbing2000) {
  const int rows = std::max(1, std::min(8, static_cast<int>(std::lround(4.0 * std::sqrt(rho)))));
  const double dy = 4.0 / rows;
  const double dx = 30.0 / std::max(1L, std::lround(30.0 / (1.0 / (rho * dy))));
  const Vec2 v(1.34, 0);
  const SocialForceParams p;
  const double cos_fov = std::cos(0.5 * p.fov_deg * kPi / 180.0);
  Vec2 f = Vec2::Zero();  // the mean over one walker of each row
  for (int mine = 0; mine < rows; ++mine)
    for (int row = 0; row < rows; ++row)
      for (int col = -20; col <= 20; ++col) {
        const Vec2 r = Vec2(0, dy * (mine - row)) - Vec2(col * dx, 0);  // from the neighbour to me
        if (r.norm() < 1e-9 || r.norm() > 3.0) continue;
        if (helbing2000) {
          f += BodyForce(r, v, v, 0.5, p.body);
          continue;
        }
        const Vec2 f_ab = PedestrianRepulsion(r, v, p.step_s, p.ped_strength_m2ps2, p.ped_range_m);
        f += ViewWeight(Vec2::UnitX(), -f_ab, cos_fov, p.out_of_view_weight) * f_ab;
      }
  return f / rows;
}

TEST(FundamentalDiagramCause, LatticeForcesCancelForHelbing2000AndPushForwardForHelbingMolnar) {
  for (double rho : {0.5, 1.0, 1.5, 2.0}) {
    SCOPED_TRACE(rho);
    // Isotropic and velocity-free: the neighbour ahead and its twin behind cancel exactly.
    EXPECT_NEAR(LatticeForce(rho, true).x(), 0.0, 1e-9);
    // β's ellipse reaches forward onto whoever walks ahead of β: the net force is forwards.
    EXPECT_GT(LatticeForce(rho, false).x(), 0.0);
  }
  EXPECT_NEAR(LatticeForce(1.0, false).x(), 0.21, 0.01);  // the figures the doc gives
  EXPECT_NEAR(LatticeForce(2.0, false).x(), 0.56, 0.01);
}

}  // namespace
}  // namespace hrisim
