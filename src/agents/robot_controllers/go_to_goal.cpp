#include "agents/robot_controllers/go_to_goal.h"

namespace hrisim {

GoToGoal::GoToGoal(GoToGoalConfig config, std::vector<Pose2> goals) : config_(config), goals_(std::move(goals)) {}

BaseCommand GoToGoal::Compute(const Perception& p) {
  const Pose2& self = p.agents[p.self].pose;
  while (next_ < goals_.size() && (goals_[next_].position() - self.position()).norm() < config_.goal_tolerance_m)
    ++next_;
  if (done()) return {};
  const Vec2 to_goal = goals_[next_].position() - self.position();
  const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - self.yaw_rad);
  BaseCommand c;
  c.omega_radps = config_.heading_gain * error;
  if (std::abs(error) < config_.align_threshold_rad)
    c.v_mps = config_.approach_gain_per_s * to_goal.norm();  // RobotAgent caps it
  return c;
}

const ParamTable<GoToGoalConfig>& GoToGoalParamTable() {
  using C = GoToGoalConfig;
  static const ParamTable<C> table{
      ParamField("goal_tolerance_m", &C::goal_tolerance_m, "m", "a goal counts as reached within this"),
      ParamField("align_threshold_rad", &C::align_threshold_rad, "rad",
                 "drive only when the heading error is below this"),
      ParamField("heading_gain", &C::heading_gain, "1/s", "ω = gain · heading error"),
      ParamField("approach_gain_per_s", &C::approach_gain_per_s, "1/s", "v = gain · distance, capped by the limits")};
  return table;
}

std::function<std::unique_ptr<RobotController>()> PrepareGoToGoal(const ConfigNode& params,
                                                                  const AgentContext& context) {
  if (context.goals.empty()) params.Fail("controller go_to_goal needs a 'goal' or 'goals'");
  GoToGoalConfig c;
  GoToGoalParamTable().Parse(params, &c);
  return [c, goals = context.goals] { return std::make_unique<GoToGoal>(c, goals); };
}

// The entry registered in builtin.cpp.
Registry<RobotControllerFactory>::Entry GoToGoalControllerEntry() {
  return {"go_to_goal", "turn towards the next goal, then drive (no planner; checks the loop end to end)",
          GoToGoalParamTable().Describe(), PrepareGoToGoal};
}

}  // namespace hrisim
