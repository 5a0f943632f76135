// Dynamic plan execution (thesis §3.2.4.4, Fig 3.9; docs/models.md#plan-execution): periodic (optimistic) replanning,
// stop and wait on a conflict, after a wait timeout a safe plan that treats the blocking agent
// as a long-term obstacle, failure when the goal stays blocked. Plans take effect after their
// (sampled) computation time, as on the thesis' robots (≈ 300 ms per plan), whose timing
// differences broke symmetric swaying in E2 (§3.2.5.1).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/rng.h"
#include "planning/social_planner.h"
#include "execution/conflict.h"
#include "planning/cost_models/cost_model.h"
#include "planning/grid.h"
#include "execution/path_follower.h"
#include "execution/velocity_modes/velocity_mode.h"

namespace hrisim {

// When the next periodic plan starts (docs/models.md#plan-execution).
enum class ReplanClock {
  // On a fixed grid: 1/replan_rate_hz after the previous plan started, whatever it took. Two
  // robots that start together then look at the world at the same instants for the whole trial.
  kFixed,
  // The planner loop idles replan_period − latency_mean after each plan is ready: on average
  // one plan per period, but every plan's own computation time shifts all later ones, so two
  // robots' planning instants drift apart (§3.2.5.1: "variances in planning duration of the
  // individual robots").
  kAfterPlan,
};

struct ExecutionConfig {
  double replan_period_s = 1.0;    // E1: 1 Hz (§3.3.1); E5: 0.1 s (§3.4: 10 Hz)
  double latency_mean_s = 0.3;     // §3.3.1: "about 300 ms per global plan"
  double latency_jitter_s = 0.05;  // sd of the latency; not in the thesis
  ReplanClock replan_clock = ReplanClock::kFixed;
  // Fig 3.9 "wait time-out"; not quantified in the thesis. Longer than E1's interferer needs to
  // cross the robot's area of conflict at 0.2 m/s (≈ 5 s), so waiting for a passing human does
  // not turn into a detour.
  double wait_timeout_s = 10.0;
  // How long a safe plan (after a wait timeout) is kept before planning optimistically again:
  // the blocker is a "long-term obstacle" for this long.
  double safe_hold_s = 10.0;
  double fail_timeout_s = 60.0;             // give up when no plan is found for this long
  bool wait_on_potential_conflict = false;  // E2 strategy B: the yielding robot also waits (§3.2.5)
  // A new path counts as a plan change when it leaves the previous one by more than this.
  double plan_change_m = 0.15;
  ConflictConfig conflict;
  PathFollowerConfig follower;
};

enum class ExecutionState { kIdle, kMoving, kWaiting, kSafe, kDone, kFailed };
const char* ExecutionStateName(ExecutionState s);

struct ExecutionStats {
  int plans = 0;          // plans computed
  int plan_failures = 0;  // plans that found no path
  int plan_changes = 0;   // adopted plans that differ from the one they replace
  int waits = 0;          // conflict waits started
  int safe_replans = 0;   // wait timeouts that led to safe planning
  std::string failure;    // why execution failed
  // Passing side (PlanPassingSide) of the adopted plans relative to the nearest moving human at
  // request time: of the first and the last plan that crossed its line, and how many did which.
  PassingSide first_side = PassingSide::kNone;
  PassingSide last_side = PassingSide::kNone;
  int plans_front = 0;
  int plans_behind = 0;
  double first_behind_s = -1.0;  // adoption time of the first plan behind after one in front; −1 none
};

// Sums the counts; the first side stays a's unless a has none, the last becomes b's unless b has none.
ExecutionStats& operator+=(ExecutionStats& a, const ExecutionStats& b);
// The counts as metric columns: plans, plan_failures, plan_changes, conflict_waits, safe_replans.
void AppendExecutionMetrics(const ExecutionStats& s, std::vector<std::pair<std::string, double>>* out);

struct ExecutionInput {
  double t_s = 0.0;
  Pose2 pose;
  double speed_mps = 0.0;
  double command_mps = 0.0;  // the last commanded forward speed
  double max_speed_mps = kDefaultMaxSpeed_mps;
  double max_accel_mps2 = kDefaultMaxAccel_mps2;
  double robot_radius_m = kB21Radius_m;
  std::span<const HumanEstimate> others;
};

class PlanExecutor {
 public:
  // `optimistic` plans while humans move, `safe` after a wait timeout (Fig 3.9).
  PlanExecutor(ExecutionConfig config, std::shared_ptr<const OccupancyGrid> grid, SocialPlanner optimistic,
               SocialPlanner safe, std::unique_ptr<VelocityMode> velocity);

  void Reset(uint64_t seed, Vec2 goal_m);
  FollowCommand Step(const ExecutionInput& in);

  ExecutionState state() const { return state_; }
  const ExecutionStats& stats() const { return stats_; }
  const std::vector<Vec2>& path() const { return follower_.path(); }
  int plan_id() const { return plan_id_; }  // increments with every adopted plan
  // The other (index into the last Step's `others`) whose conflict the robot waits for; −1 when
  // it does not wait for a conflict (a trial's outcome message names it, docs/metrics.md#outcome-messages).
  int blocker() const { return blocker_; }
  VelocityPhase velocity_phase() const { return velocity_->phase(); }
  const OccupancyGrid& grid() const { return *grid_; }
  // The planner that produced the current plan (for the cost-map picture).
  const SocialPlanner& last_planner() const { return safe_mode_ ? safe_ : optimistic_; }

 private:
  void Request(const ExecutionInput& in, bool safe);
  void Adopt(const ExecutionInput& in);

  ExecutionConfig config_;
  std::shared_ptr<const OccupancyGrid> grid_;
  SocialPlanner optimistic_;
  SocialPlanner safe_;
  std::unique_ptr<VelocityMode> velocity_;
  PathFollower follower_;
  Rng rng_{0};
  Vec2 goal_m_ = Vec2::Zero();
  ExecutionState state_ = ExecutionState::kIdle;
  ExecutionStats stats_;
  bool safe_mode_ = false;
  // The plan being "computed": found at request time, adopted at adopt_at_s.
  bool pending_ = false;
  bool pending_safe_ = false;
  PlanResult pending_plan_;
  PassingSide pending_side_ = PassingSide::kNone;  // of pending_plan_, against the humans at request time
  double adopt_at_s_ = 0.0;
  double next_request_s_ = -1e9;  // the periodic clock's next plan (ReplanClock)
  double wait_since_s_ = 0.0;
  double no_plan_since_s_ = -1.0;
  double safe_until_s_ = 0.0;
  int plan_id_ = 0;
  int blocker_ = -1;
  double command_mps_ = 0.0;
};

}  // namespace hrisim
