#include "execution/plan_execution.h"

#include <algorithm>

#include "common/geometry.h"
#include "planning/social_planner.h"

namespace hrisim {

const char* ExecutionStateName(ExecutionState s) {
  switch (s) {
    case ExecutionState::kIdle:
      return "idle";
    case ExecutionState::kMoving:
      return "moving";
    case ExecutionState::kWaiting:
      return "waiting";
    case ExecutionState::kSafe:
      return "safe";
    case ExecutionState::kDone:
      return "done";
    case ExecutionState::kFailed:
      return "failed";
  }
  return "?";
}

ExecutionStats& operator+=(ExecutionStats& a, const ExecutionStats& b) {
  a.plans += b.plans;
  a.plan_failures += b.plan_failures;
  a.plan_changes += b.plan_changes;
  a.waits += b.waits;
  a.safe_replans += b.safe_replans;
  if (a.first_side == PassingSide::kNone) a.first_side = b.first_side;
  if (b.last_side != PassingSide::kNone) a.last_side = b.last_side;
  a.plans_front += b.plans_front;
  a.plans_behind += b.plans_behind;
  if (a.first_behind_s < 0) a.first_behind_s = b.first_behind_s;
  return a;
}

void AppendExecutionMetrics(const ExecutionStats& s, std::vector<std::pair<std::string, double>>* out) {
  out->emplace_back("plans", s.plans);
  out->emplace_back("plan_failures", s.plan_failures);
  out->emplace_back("plan_changes", s.plan_changes);
  out->emplace_back("conflict_waits", s.waits);
  out->emplace_back("safe_replans", s.safe_replans);
}

PlanExecutor::PlanExecutor(ExecutionConfig config, std::shared_ptr<const OccupancyGrid> grid, SocialPlanner optimistic,
                           SocialPlanner safe, std::unique_ptr<VelocityMode> velocity)
    : config_(config),
      grid_(std::move(grid)),
      optimistic_(std::move(optimistic)),
      safe_(std::move(safe)),
      velocity_(std::move(velocity)),
      follower_(config.follower) {}

void PlanExecutor::Reset(uint64_t seed, Vec2 goal_m) {
  rng_ = Rng(seed);
  goal_m_ = goal_m;
  state_ = ExecutionState::kIdle;
  stats_ = {};
  safe_mode_ = false;
  pending_ = false;
  pending_safe_ = false;
  next_request_s_ = -1e9;
  no_plan_since_s_ = -1.0;
  plan_id_ = 0;
  follower_.Clear();
  velocity_->Reset();
}

void PlanExecutor::Request(const ExecutionInput& in, bool safe) {
  SocialPlanner& planner = safe ? safe_ : optimistic_;
  if (planner.draws_ties()) planner.SetTieDraw((rng_.Next() & 1) != 0);
  pending_plan_ = planner.Plan(*grid_, in.others, in.pose.position(), goal_m_);
  ++stats_.plans;
  pending_side_ = pending_plan_.found() ? PlanPassingSide(pending_plan_.path_m, in.others) : PassingSide::kNone;
  pending_ = true;
  adopt_at_s_ = in.t_s + std::max(0.0, rng_.Normal(config_.latency_mean_s, config_.latency_jitter_s));
  if (config_.replan_clock == ReplanClock::kFixed) next_request_s_ = in.t_s + config_.replan_period_s;
  pending_safe_ = safe;
}

void PlanExecutor::Adopt(const ExecutionInput& in) {
  pending_ = false;
  // From the moment the plan was ready, not the control tick that adopts it: the planner runs
  // beside the control loop, so the 50 ms ticks add no delay of their own to its cycle.
  if (config_.replan_clock == ReplanClock::kAfterPlan)
    next_request_s_ = adopt_at_s_ + std::max(0.0, config_.replan_period_s - config_.latency_mean_s);
  if (!pending_plan_.found()) {
    ++stats_.plan_failures;
    if (no_plan_since_s_ < 0) no_plan_since_s_ = in.t_s;
    return;
  }
  no_plan_since_s_ = -1.0;
  if (pending_safe_ && !safe_mode_) safe_until_s_ = in.t_s + config_.safe_hold_s;
  safe_mode_ = pending_safe_;
  if (follower_.has_path() && MaxDeviation(pending_plan_.path_m, follower_.Remaining(in.pose)) > config_.plan_change_m)
    ++stats_.plan_changes;
  if (pending_side_ != PassingSide::kNone) {
    if (stats_.first_side == PassingSide::kNone) stats_.first_side = pending_side_;
    if (pending_side_ == PassingSide::kBehind && stats_.plans_front > 0 && stats_.first_behind_s < 0)
      stats_.first_behind_s = in.t_s;
    stats_.last_side = pending_side_;
    ++(pending_side_ == PassingSide::kFront ? stats_.plans_front : stats_.plans_behind);
  }
  // The plan was computed from where the robot was at request time; it has moved on since.
  follower_.SetPath(std::move(pending_plan_.path_m));
  ++plan_id_;
}

FollowCommand PlanExecutor::Step(const ExecutionInput& in) {
  FollowCommand stop;
  blocker_ = -1;
  if (state_ == ExecutionState::kDone || state_ == ExecutionState::kFailed) return stop;
  if ((in.pose.position() - goal_m_).norm() < config_.follower.waypoint_tolerance_m) {
    state_ = ExecutionState::kDone;
    stop.goal_reached = true;
    return stop;
  }
  if (pending_ && in.t_s >= adopt_at_s_) Adopt(in);
  if (no_plan_since_s_ >= 0 && in.t_s - no_plan_since_s_ > config_.fail_timeout_s) {
    state_ = ExecutionState::kFailed;
    stats_.failure = pending_plan_.failure.empty() ? "no plan" : pending_plan_.failure;
    return stop;
  }
  if (!pending_ && (!follower_.has_path() || in.t_s >= next_request_s_ - 1e-9))
    Request(in, safe_mode_ && in.t_s < safe_until_s_);
  if (!follower_.has_path()) return stop;  // the first plan is still being computed
  if (state_ == ExecutionState::kIdle) state_ = safe_mode_ ? ExecutionState::kSafe : ExecutionState::kMoving;

  // Conflict monitoring (Fig 3.9). A safe plan never crosses a human, so it is only followed.
  const std::vector<Vec2> remaining = follower_.Remaining(in.pose);
  bool blocked = false;
  if (!safe_mode_) {
    const Conflict c = ClassifyConflict(remaining, goal_m_, in.robot_radius_m, in.others, config_.conflict);
    blocked = c.kind == ConflictKind::kGoal || c.kind == ConflictKind::kPath ||
              (config_.wait_on_potential_conflict && c.kind == ConflictKind::kPotentialFuture);
    if (blocked) blocker_ = c.agent;
  }
  // While a safe plan is being computed the robot keeps waiting where it is.
  if (blocked || (pending_ && pending_safe_ && !safe_mode_)) {
    if (state_ != ExecutionState::kWaiting) {
      state_ = ExecutionState::kWaiting;
      wait_since_s_ = in.t_s;
      ++stats_.waits;
    } else if (in.t_s - wait_since_s_ > config_.wait_timeout_s && !pending_) {
      ++stats_.safe_replans;
      Request(in, true);  // give up the optimistic plan: plan around the blocker
      wait_since_s_ = in.t_s;
    }
    command_mps_ = 0.0;
    return stop;
  }
  if (state_ == ExecutionState::kWaiting && !safe_mode_ && !pending_) Request(in, false);  // clear: replan
  state_ = safe_mode_ ? ExecutionState::kSafe : ExecutionState::kMoving;

  VelocityInput v;
  v.pose = in.pose;
  v.speed_mps = in.speed_mps;
  v.command_mps = command_mps_;
  v.max_speed_mps = in.max_speed_mps;
  v.max_accel_mps2 = in.max_accel_mps2;
  v.robot_radius_m = in.robot_radius_m;
  v.remaining_m = &remaining;
  v.humans = in.others;
  command_mps_ = velocity_->SpeedLimit(v);
  return follower_.Compute(in.pose, command_mps_);
}

}  // namespace hrisim
