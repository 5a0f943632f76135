#include "agents/go_to_goal.h"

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

std::function<std::unique_ptr<RobotController>()> PrepareGoToGoal(const ConfigNode& params, const AgentContext& context) {
  if (context.goals.empty()) params.Fail("controller go_to_goal needs a 'goal' or 'goals'");
  params.CheckKeys({"type", "goal_tolerance_m", "align_threshold_rad", "heading_gain", "approach_gain_per_s"});
  GoToGoalConfig c;
  c.goal_tolerance_m = params.GetDouble("goal_tolerance_m", c.goal_tolerance_m);
  c.align_threshold_rad = params.GetDouble("align_threshold_rad", c.align_threshold_rad);
  c.heading_gain = params.GetDouble("heading_gain", c.heading_gain);
  c.approach_gain_per_s = params.GetDouble("approach_gain_per_s", c.approach_gain_per_s);
  return [c, goals = context.goals] { return std::make_unique<GoToGoal>(c, goals); };
}

}  // namespace hrisim
