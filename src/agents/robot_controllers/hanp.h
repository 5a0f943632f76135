// The thesis' navigation stack as a robot controller: perception → human tracking → HANP
// global planner (cost model by name) → dynamic plan execution (Fig 3.9) → velocity adaptation
// (mode by name) → waypoint follower. Goals are visited in order.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/robot_agent.h"
#include "agents/others_tracker.h"
#include "common/params.h"
#include "execution/plan_execution.h"
#include "planning/social_planner.h"

namespace hrisim {

struct HanpConfig {
  ExecutionConfig execution;
  double perception_noise_m =
      0.0;  // sd of Gaussian noise on observed positions (docs/models.md#dithering; the thesis used ground truth, §4.2)
  double speed_jitter =
      0.0;  // per-trial max speed factor uniform in [1 - j, 1 + j] (§3.3.1 natural dithering; docs/models.md#dithering)
  // The navigation process starts a uniform [0, j) s late (no plan, no motion before): "natural
  // dithering in the process starting times" (§3.3.1), of the robot as of the scripted agents.
  double start_jitter_s = 0.0;
  // "fixed" or "after_plan": execution.replan_clock (docs/models.md#plan-execution).
  std::string replan_clock = "fixed";
  double robot_radius_m = kB21Radius_m;
  double max_speed_mps = kDefaultMaxSpeed_mps;  // from the agent's limits
  double max_accel_mps2 = kDefaultMaxAccel_mps2;
  HumanTrackerConfig tracker;
  double cell_size_m = GridConfig{}.cell_size_m;  // ε of the planning grid (§3.3.1: 15 cm in E1)
};

// The keys of `controller: {type: hanp, ...}` (and of the task controller's `navigation:`);
// `hrisim list` prints them.
const ParamTable<HanpConfig>& HanpParamTable();

// Builds what one trial's controller needs; shared read-only parts are captured once.
struct HanpShared {
  HanpConfig config;
  std::shared_ptr<const OccupancyGrid> grid;
  SocialPlannerMaker make_optimistic;  // cost_model + planner
  SocialPlannerMaker make_safe;        // safe_cost_model + planner (after a wait timeout, Fig 3.9)
  VelocityModeMaker make_velocity;
};

class HanpController : public RobotController {
 public:
  HanpController(std::shared_ptr<const HanpShared> shared, int self, std::vector<Pose2> goals);
  void Reset(Rng& rng) override;
  BaseCommand Compute(const Perception& perception) override;
  AgentStatus Status() const override;
  void AppendMetrics(AgentMetrics* out) const override;
  const PlanExecutor& executor() const { return executor_; }

 private:
  bool done() const { return next_goal_ >= goals_.size(); }

  std::shared_ptr<const HanpShared> shared_;
  int self_;
  std::vector<Pose2> goals_;
  std::size_t next_goal_ = 0;
  PlanExecutor executor_;
  Rng rng_{0};
  OthersTracker tracker_;
  double max_speed_mps_ = 0.0;
  double last_v_mps_ = 0.0;
  double start_s_ = 0.0;  // this trial's process start (HanpConfig::start_jitter_s)
  ExecutionStats total_;  // over finished goals
  int plan_id_offset_ = 0;
  bool failed_ = false;
};

// What the executor needs from one perception of the robot `me` (hanp and task controllers).
ExecutionInput MakeExecutionInput(const HanpConfig& config, const AgentView& me, double t_s, double command_mps,
                                  double max_speed_mps, std::span<const HumanEstimate> others);

std::function<std::unique_ptr<RobotController>()> PrepareHanp(const ConfigNode& params, const AgentContext& context);
// The navigation part of PrepareHanp without goals: parses the stack's parameters (the keys of
// `controller: {type: hanp, ...}`) and builds the grid and makers. Controllers that choose their
// own goals (agents/robot_controllers/task.h) drive with it.
std::shared_ptr<const HanpShared> PrepareHanpShared(const ConfigNode& params, const AgentContext& context);

}  // namespace hrisim
