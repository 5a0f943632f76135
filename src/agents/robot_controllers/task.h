// A robot that achieves pick-and-place goals (thesis chapter 4, §3.2.6): the sequencer and
// action selector of src/tasks decide which action next; this controller is their process
// modules — it drives to the action's pose with the HANP stack (the same perception → tracker →
// global planner → plan execution → follower chain as HanpController), turns to face the
// surface, stands still for the pick or place duration and moves the item with idealized
// grippers in MuJoCo. Scenario type `task`; E3's planner-driven "human" H is one too.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/robot_controllers/hanp.h"
#include "tasks/action_cost.h"
#include "tasks/grippers.h"
#include "tasks/sequencer.h"
#include "tasks/task_metrics.h"
#include "planning/social_planner.h"

namespace hrisim {

struct TaskRobotConfig {
  // Listing 5.2 re-selects once per second ("wait-time 1") while the robot moves.
  double selection_period_s = 1.0;
  // Pick and place take time: base at rest, arms busy (not interruptible, Listing 5.2's valve).
  // Not in the thesis; its Gazebo arms took tens of seconds (§4.2.1: at 30 s the robot was
  // still "in the process of picking up the item at location B").
  double pick_duration_s = 10.0;
  double place_duration_s = 10.0;
  double duration_jitter_s =
      0.0;  // each pick/place lasts uniform [d, d + jitter) (§3.3.1 natural dithering; docs/models.md#dithering)
  double grasp_failure_probability = 0.0;  // per pick, from the trial's seed (docs/models.md#task-layer: only if asked)
  double failure_recovery_s = 2.0;         // FAILURE → reset after this long (Listing 5.2 :retry)
  double align_tolerance_rad = 0.1;        // facing the surface within this before manipulating
  double align_kp = 2.0;                   // [1/s] turn-in-place gain
  GripperConfig grippers;
  std::vector<std::string> sequence_classes;  // e.g. B-G-A-G, B-A-G, A-B-G (Fig 4.8)
};

struct TaskRobotShared {
  TaskRobotConfig config;
  std::shared_ptr<const HanpShared> navigation;
  ActionSelectorMaker make_selector;       // `action_selector` (tasks/action_selectors/action_selector.h)
  SocialPlannerMaker make_action_planner;  // rates actions by γ (Listing 4.1 line 17)
  std::vector<TaskGoal> goals;             // in the plan's order
  const World* world = nullptr;
};

class TaskRobotController : public RobotController {
 public:
  TaskRobotController(std::shared_ptr<const TaskRobotShared> shared, int self);
  void Reset(Rng& rng) override;
  BaseCommand Compute(const Perception& perception) override;
  void Actuate(mjData* d, double t_s, double dt_s) override;
  AgentStatus Status() const override;
  // Numbers, and the sequence of locations with its class as text.
  void AppendMetrics(AgentMetrics* out) const override;

  const Sequencer& sequencer() const { return sequencer_; }
  const TaskLog& log() const { return log_; }
  const Hands& hands() const { return grippers_.hands(); }

 private:
  enum class Phase { kIdle, kDriving, kBlocked, kAligning, kManipulating, kRecovering, kDone };

  void Observe(const Perception& p);
  void Select(const Perception& p);
  void StartDriving(const Pose2& target);
  const char* StateName() const;
  void Fail(const std::string& why, double t_s);
  void Finish(const GripperOutcome& outcome, double t_s);
  void AccumulateStats();

  std::shared_ptr<const TaskRobotShared> shared_;
  int self_;
  AgentHandle handle_;
  Sequencer sequencer_;
  PlanExecutor executor_;
  PathCostEstimator estimator_;
  StaticLegCost legs_;  // the later legs of a completion (ActionRating::kCompletion)
  Grippers grippers_;
  TaskLog log_;
  Rng rng_{0};
  OthersTracker tracker_;

  Phase phase_ = Phase::kIdle;
  std::optional<TaskAction> action_;  // what the process modules are doing
  double next_select_s_ = 0.0;
  double manipulate_until_s_ = 0.0;
  bool manipulation_requested_ = false;
  double recover_until_s_ = 0.0;
  bool was_waiting_ = false;
  int wait_episodes_ = 0;
  int grasp_failures_ = 0;
  double max_speed_mps_ = 0.0;
  double last_v_mps_ = 0.0;
  double last_t_s_ = -1.0;
  ExecutionStats total_;  // over finished executor runs
  int plan_id_offset_ = 0;
};

// The keys of `controller: {type: task, ...}`; `hrisim list` prints them.
const ParamTable<TaskRobotConfig>& TaskRobotParamTable();

std::function<std::unique_ptr<RobotController>()> PrepareTaskRobot(const ConfigNode& params,
                                                                   const AgentContext& context);

}  // namespace hrisim
