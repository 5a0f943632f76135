// Fig 3.18 (§3.3.1): the evolution of the global plans during one trial with cost model Static —
// first a path in front of the interferer, then ever larger detours in front while the robot
// drives alongside it, then a path behind it. `hrisim reproduce` shows it as the planner's view
// (analysis/planner_view.h, the picture `hrisim costmap` draws) at three moments chosen from the
// trial itself, so they follow the model when it changes:
//   1. the first look whose plan passes in front of the moving interferer;
//   2. of the later looks still in front, the one with the longest plan (the detour grown most);
//   3. the first look after 2 whose plan passes behind.
// Looks are taken once per replanning period of the agent (1 Hz in E1, §3.3.1) from t = 0. The
// trial is the first repetition of the variant whose own record (its adopted plans, trials.csv
// <agent>.first_plan_front and last_plan_behind) also shows the pattern.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "analysis/planner_view.h"
#include "batch/sweep.h"

namespace hrisim {

struct PlanSequenceConfig {
  std::string variant = "static";
  std::string agent = "robot";
  int max_trials = 5;        // repetitions tried in order for one that shows the sequence
  int pixels_per_cell = 10;  // image scale (`hrisim costmap` --pixels-per-cell)
};

struct PlanMoment {
  double t_s = 0.0;
  PassingSide side = PassingSide::kNone;
  double path_length_m = 0.0;
  double plan_cost = 0.0;
  RgbImage image;
};

struct PlanSequence {
  bool found = false;
  std::string note;      // why not found
  std::string trial_id;  // as in trials.csv: <variant>/<point>/<repetition>
  uint64_t seed = 0;
  double period_s = 0.0;  // between looks
  // The trial's own record (trials.csv): adoption time of its first plan behind after one in front.
  double record_first_behind_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<PlanMoment> moments;  // the three above, in time order, when found
};

// Throws ConfigError for an unknown variant or agent; a trial that throws is skipped with its
// message in `note`.
PlanSequence FindPlanSequence(const Sweep& sweep, const PlanSequenceConfig& config);

// DIR/fig3_18_{1,2,3}.png and DIR/fig3_18.csv (moment, t_s, side, path_length_m, plan_cost, png,
// trial_id, seed, look_period_s, record_first_behind_s) for scripts/plots/report.py. Removes earlier ones first;
// writes nothing else when the sequence was not found.
void WritePlanSequence(const std::string& dir, const PlanSequence& sequence);

}  // namespace hrisim
