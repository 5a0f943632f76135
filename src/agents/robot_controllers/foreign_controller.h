// A robot controller whose decisions come from outside hrisim (docs/external-planners.md): a
// process spoken to in JSON lines (`external`, agents/robot_controllers/external.cpp) or a shared
// library behind the C ABI of include/hrisim_planner.h (`plugin`, agents/robot_controllers/plugin.cpp).
// What both share lives here: the robot's goals (reached within goal_tolerance_m, in order), what
// it perceives of the others (OthersTracker, as hanp sees them), the static map (the occupancy
// grid of planning/grid.h at the scenario's map_cell_size_m) and a path reply followed by hanp's own
// local planner (velocity mode + PathFollower). A planner's failure is an exception: the trial
// ends as `error` with the trial, the step and what was wrong (sim/trial.cpp); the sweep goes on.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "agents/others_tracker.h"
#include "agents/robot_controllers/registry.h"
#include "agents/robot_agent.h"
#include "common/params.h"
#include "planning/grid.h"
#include "execution/path_follower.h"
#include "execution/velocity_modes/velocity_mode.h"

namespace hrisim {

// The parameters both controllers share (the keys of `controller: {type: external | plugin}`).
struct ForeignConfig {
  double goal_tolerance_m = 0.05;  // the waypoint tolerance of §3.3.1 (5 cm), as go_to_goal's
  // The static map sent once per trial; 0 sends none. 10 cm: fine enough for a 0.26 m robot
  // radius, small enough to send (E1's room: 4 800 cells).
  double map_cell_size_m = 0.1;
  double perception_noise_m = 0.0;  // sd of Gaussian noise on observed positions, as hanp's
  HumanTrackerConfig tracker;       // velocities of the others: hanp's linear fit (§4.2)
  PathFollowerConfig follower;      // path replies: hanp's follower with its defaults (§3.3.1)
};

// The shared keys, for the two controllers' tables (`hrisim list robot_controllers`).
std::vector<Param<ForeignConfig>> ForeignParams();

// A shared key as a key of a controller's own config holding a ForeignConfig at `member`.
template <typename Outer>
Param<Outer> LiftForeignParam(const Param<ForeignConfig>& p, ForeignConfig Outer::*member) {
  Param<Outer> out{p.name, p.unit, p.description, nullptr,
                   [show = p.show, member](const Outer& o) { return show(o.*member); }};
  if (p.read) out.read = [read = p.read, member](const ConfigNode& n, Outer& o) { read(n, o.*member); };
  return out;
}

// The controller's `config` map as JSON text ("{}" without one): scalars become numbers,
// booleans and null where YAML reads them so, strings otherwise (quoted ones always).
std::string ConfigJson(const ConfigNode& params);

// What the planner is told of one other agent, as the robot perceives it.
struct ForeignOther {
  std::string name;
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();
  double yaw_rad = 0.0;
  double radius_m = 0.0;
  bool is_human = false;
};

// One control step's state.
struct ForeignState {
  long step = 0;  // control steps since the trial started, from 0
  double t_s = 0.0;
  Pose2 pose;
  Vec2 velocity_mps = Vec2::Zero();
  double speed_mps = 0.0;  // along the heading
  std::size_t goal_index = 0;
  std::vector<ForeignOther> others;  // every other agent, in the world's order
};

// What does not change during a trial.
struct ForeignTrial {
  std::string scenario;
  std::string robot;
  uint64_t seed = 0;
  Pose2 start;
  std::vector<Pose2> goals;
  double radius_m = 0.0;
  double control_period_s = 0.05;
  RobotLimits limits;
  const OccupancyGrid* map = nullptr;  // null when map_cell_size_m is 0
};

// A planner's answer: (v, ω), or a path for hrisim's local planner; and, optionally, what it
// intends (shown, never followed). Without an intent the last one declared stays shown.
struct ForeignReply {
  bool has_path = false;
  double v_mps = 0.0;
  double omega_radps = 0.0;
  std::vector<Vec2> path_m;
  bool has_intent = false;
  AgentIntent intent;
};

// An intent's limits (docs/external-planners.md#intent): a longer text is cut at a character
// boundary, more points are refused.
constexpr std::size_t kMaxIntentTextBytes = 200;
constexpr std::size_t kMaxIntentPoints = 10000;

// The checks every reply of either kind passes before it drives the robot at `robot_m`
// (docs/external-planners.md "Failures"): finite numbers, a path with points, none of them
// farther than 10 km from the robot; an intent's points the same, at most kMaxIntentPoints of
// them. Cuts an intent's text to kMaxIntentTextBytes, invalid UTF-8 and control characters
// replaced. Throws std::runtime_error saying what is wrong.
void CheckForeignReply(ForeignReply* r, Vec2 robot_m);
// An `external` planner's answer to a step (one line of protocol v1) as a reply, unchecked;
// throws std::runtime_error ("malformed reply: ...", the planner's own error) as a trial would
// end on it. The parser the fuzz target runs (tests/fuzz/parse_one.h).
ForeignReply ParseStepReplyLine(const std::string& line);

// The outside planner, one per trial's controller. Each throws on failure (its text names what
// was wrong; the trial adds where).
class ForeignPlanner {
 public:
  virtual ~ForeignPlanner() = default;
  virtual void Begin(const ForeignTrial& trial) = 0;
  virtual ForeignReply Step(const ForeignTrial& trial, const ForeignState& state) = 0;
  virtual void End(std::string_view outcome) = 0;
};

// Read-only, shared by every trial of one scenario configuration.
struct ForeignShared {
  ForeignConfig config;
  ForeignTrial trial;  // everything but scenario and seed, filled at Begin
  std::shared_ptr<const OccupancyGrid> map;
  VelocityModeMaker make_velocity;
  int self = -1;
  std::vector<std::string> names;  // every agent's, in the world's order
};

// Parses the shared keys of `params` (the caller's table parses its own with them) and builds
// the map and velocity mode. `config` has been parsed already.
std::shared_ptr<ForeignShared> PrepareForeignShared(const ConfigNode& params, const AgentContext& context,
                                                    const ForeignConfig& config, const char* type);

class ForeignController : public RobotController {
 public:
  ForeignController(std::shared_ptr<const ForeignShared> shared, std::unique_ptr<ForeignPlanner> planner);
  ~ForeignController() override;
  void Reset(Rng& rng) override;
  void Begin(const TrialInfo& trial) override;
  void End(std::string_view outcome) override;
  // Observe, the planner's Step on what was observed, then Answer.
  BaseCommand Compute(const Perception& perception) override;
  // Compute in two halves, for a driver that decides between them (in_process.h): what the
  // planner is told at this control tick (the others tracked, the goal advanced; false once the
  // last goal is reached), and the command from its reply. The next Compute uses this
  // observation instead of observing again, so a tick is observed once either way.
  bool Observe(const Perception& perception);
  const ForeignState& state() const { return state_now_; }
  const ForeignTrial& trial() const { return trial_; }
  AgentStatus Status() const override {
    return {.has_goal = !shared_->trial.goals.empty(),
            .done = done(),
            .plan = &follower_.path(),
            .plan_id = paths_,
            .intent = intent_id_ >= 0 ? &intent_ : nullptr,
            .intent_id = intent_id_,
            .state = state_};
  }
  void AppendMetrics(AgentMetrics* out) const override;

 private:
  bool done() const { return goal_ >= shared_->trial.goals.size(); }
  BaseCommand Answer(ForeignReply reply, const Perception& perception);

  std::shared_ptr<const ForeignShared> shared_;
  std::unique_ptr<ForeignPlanner> planner_;
  ForeignTrial trial_;
  Rng rng_{0};
  OthersTracker tracker_;
  PathFollower follower_;
  std::unique_ptr<VelocityMode> velocity_;
  std::size_t goal_ = 0;
  long step_ = 0;
  int paths_ = 0;  // path replies that changed the path being followed
  AgentIntent intent_;
  int intent_id_ = -1;  // intents that differed from the one before
  int velocity_replies_ = 0;
  double last_limit_mps_ = 0.0;
  bool begun_ = false, ended_ = false;
  const char* state_ = "idle";
  ForeignState state_now_;  // the last observation (its others' vector reused tick to tick)
  bool observed_ = false;   // Observe ran for the coming Compute ...
  bool open_ = false;       // ... and found a goal open
};

// The registry entries (builtin.cpp): `external` (external.cpp) and `plugin`
// (plugin.cpp).
Registry<RobotControllerFactory>::Entry ExternalControllerEntry();
Registry<RobotControllerFactory>::Entry PluginControllerEntry();

}  // namespace hrisim
