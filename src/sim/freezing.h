// The freezing robot (Trautman & Krause 2010; docs/metrics.md#freezing): the time a robot stands
// although a collision-free path to its goal exists, and who stood when a trial ended in a
// deadlock or a timeout. "A path exists" is decided on the robot's static grid (the reference
// path's: 10 cm cells, docs/metrics.md#efficiency) with every other agent's current disc blocked,
// by the planners' own A* (planning/global_planners/astar.h) over 8-connected cells.
#pragma once

#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "common/types.h"
#include "planning/cost_models/cost_model.h"
#include "planning/global_planners/astar.h"
#include "planning/grid.h"
#include "planning/human_estimate.h"

namespace hrisim {

struct FreezingConfig {
  // A standing robot's path check is repeated at this period while it keeps standing (each
  // verdict holds until then): 2 Hz, a fifth of E5's replanning rate, so a long wait costs a few
  // searches per simulated second.
  double check_period_s = 0.5;
};

// Whether a robot could drive from `from` to `goal` now: A* on `grid` (static geometry blocked
// where a cell centre lies within r − half a cell diagonal, the reachability grid of
// docs/architecture.md#trial-outcomes) with every other agent's disc blocked the same way, where
// a cell centre lies within r + r_other − half a cell diagonal of its centre. Like the no_path
// proof, a "no" is sure (no continuous path of the robot's disc exists) and a "yes" may pass a
// gap up to a half diagonal (7 cm) narrower than the robot.
class PathCheck {
 public:
  PathCheck(std::shared_ptr<const OccupancyGrid> grid, double robot_radius_m);
  bool PathExists(Vec2 from_m, Vec2 goal_m, std::span<const HumanEstimate> others);

 private:
  std::shared_ptr<const OccupancyGrid> grid_;
  double disc_inflation_m_;  // added to each other agent's radius
  std::unique_ptr<GlobalPlanner> planner_;
  CostLayer layer_;
};

// One robot's freezing time: per physics step, the step counts when the robot stands (speed
// below v_stop with its goal open) and the latest path check, made when it began standing and
// repeated every check_period_s while it stands, found a path.
class FreezingMeter {
 public:
  explicit FreezingMeter(FreezingConfig config = {}) : config_(config) {}
  // `check` runs the path check (called only when a verdict is due).
  template <typename Check>
  void Observe(double t_s, double dt_s, bool standing, Check&& check) {
    if (!standing) {
      have_verdict_ = false;
      return;
    }
    if (!have_verdict_ || t_s - verdict_t_s_ >= config_.check_period_s - 1e-9) {
      path_exists_ = check();
      verdict_t_s_ = t_s;
      have_verdict_ = true;
    }
    if (path_exists_) freezing_s_ += dt_s;
  }
  double freezing_s() const { return freezing_s_; }

 private:
  FreezingConfig config_;
  bool have_verdict_ = false;
  bool path_exists_ = false;
  double verdict_t_s_ = -std::numeric_limits<double>::infinity();
  double freezing_s_ = 0.0;
};

}  // namespace hrisim
