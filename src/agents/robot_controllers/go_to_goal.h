// Minimal controller that proves the loop end to end (not from the thesis; docs/models.md#go_to_goal): turn towards the
// next goal, then drive while steering on the heading error; the real planners come behind the same interface.
#pragma once

#include <functional>

#include "agents/robot_agent.h"
#include "common/params.h"

namespace hrisim {

struct GoToGoalConfig {
  double goal_tolerance_m = 0.05;    // the waypoint tolerance of §3.3.1 (5 cm)
  double align_threshold_rad = 0.2;  // drive only when the heading error is below this
  double heading_gain = 2.0;         // omega = gain * heading error [1/s]
  double approach_gain_per_s = 1.0;  // v = gain * distance, capped by the robot's speed limit
};

const ParamTable<GoToGoalConfig>& GoToGoalParamTable();

class GoToGoal : public RobotController {
 public:
  GoToGoal(GoToGoalConfig config, std::vector<Pose2> goals);
  BaseCommand Compute(const Perception& perception) override;
  AgentStatus Status() const override { return {.has_goal = !goals_.empty(), .done = done()}; }

 private:
  bool done() const { return next_ >= goals_.size(); }

  GoToGoalConfig config_;
  std::vector<Pose2> goals_;
  std::size_t next_ = 0;
};

std::function<std::unique_ptr<RobotController>()> PrepareGoToGoal(const ConfigNode& params,
                                                                  const AgentContext& context);

}  // namespace hrisim
