// The time series' speed (TrajectorySample::speeds_mps, timeseries/<trial>.csv's
// <agent>.speed_mps, docs/results-browser.md#what-the-time-series-record-for-it) is the mean
// speed since the previous sample. It was the last physics step's finite difference: the walking
// model ends its walk with a step of up to goal_tolerance_m (5 cm) onto its goal, and over a
// 2 ms step that read 25 m/s whenever the arrival step was a sampled one (issue 28; E5's
// context trial 3, its person arriving at t = 9.0 s).
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "agents/human_behaviours/walking.h"
#include "batch/sweep.h"
#include "fixture.h"
#include "sim/trial.h"

namespace hrisim {
namespace {

double Extra(const AgentResult& a, const std::string& name) {
  for (const auto& [key, value] : a.extra)
    if (key == name) return value;
  return std::nan("");
}

TEST(TimeseriesSpeed, AWalkingPersonsArrivalStaysWithinItsMaxSpeedOnE5) {
  const Sweep sweep = LoadSweep(test::SourceDir() + "/scenarios/e5-lab-crossing.yaml");
  constexpr int kTrials = 6;  // per variant; context's trial 3 arrives on a sampled step
  int arrivals_on_a_sample = 0;
  for (const SweepConfiguration& c : sweep.configurations) {
    const Scenario& s = c.scenario;
    const auto human = std::find_if(s.agents.begin(), s.agents.end(),
                                    [](const AgentConfig& a) { return a.kind == AgentKind::kHuman; }) -
                       s.agents.begin();
    ASSERT_LT(static_cast<std::size_t>(human), s.agents.size());
    for (int k = 0; k < kTrials; ++k) {
      TrialOptions options;
      options.record_trajectory = true;
      const TrialResult r = RunTrial(s, TrialSeed(s.seed, c.variant, c.point_text, k), options);
      const std::string trial = c.variant + " trial " + std::to_string(k);
      ASSERT_EQ(r.outcome, TrialOutcome::kSuccess) << trial;
      const AgentResult& person = r.agents[human];
      // The walking model's top speed: max_speed_factor × its preferred speed (docs/human-model.md;
      // E5 leaves the factor at its default).
      const double max_mps = WalkingHumanConfig{}.max_speed_factor * Extra(person, "preferred_speed_mps");
      ASSERT_TRUE(std::isfinite(max_mps)) << trial;
      for (std::size_t j = 1; j < r.trajectory.size(); ++j) {
        const TrajectorySample& t = r.trajectory[j];
        EXPECT_LE(t.speeds_mps[human], max_mps) << trial << " at t = " << t.t_s << " s";
        if (std::abs(t.t_s - person.time_to_goal_s) < 1e-9) ++arrivals_on_a_sample;
      }
      // Mean speeds over the samples' intervals add up to the path length trials.csv reports (for
      // an agent that arrived by the last sample: the trial may end between two).
      for (std::size_t i = 0; i < s.agents.size(); ++i) {
        if (!(r.agents[i].time_to_goal_s <= r.trajectory.back().t_s)) continue;
        double walked_m = 0.0;
        for (std::size_t j = 1; j < r.trajectory.size(); ++j)
          walked_m += r.trajectory[j].speeds_mps[i] * (r.trajectory[j].t_s - r.trajectory[j - 1].t_s);
        EXPECT_NEAR(walked_m, r.agents[i].path_length_m, 1e-9 * std::max(1.0, walked_m))
            << trial << " " << s.agents[i].name;
      }
    }
  }
  // Without one the test would not reach the case it is for: pick trials whose person arrives on
  // a sampled step (the time series' row at its time_to_goal_s).
  EXPECT_GE(arrivals_on_a_sample, 1) << "no trial's person arrived on a sampled step";
}

}  // namespace
}  // namespace hrisim
