#include "agents/hanp_controller.h"

#include <fmt/core.h>

namespace hrisim {

HanpController::HanpController(std::shared_ptr<const HanpShared> shared, int self, std::vector<Pose2> goals)
    : shared_(shared),
      self_(self),
      goals_(std::move(goals)),
      executor_(shared->config.execution, shared->grid, shared->make_optimistic(), shared->make_safe(),
                shared->planner, shared->make_velocity()),
      tracker_(shared->config.tracker, shared->config.perception_noise_m) {}

void HanpController::Reset(Rng& rng) {
  rng_ = Rng(rng.Next());  // own stream: latency, noise and speed draws never shift the others'
  const HanpConfig& c = shared_->config;
  max_speed_mps_ = Jittered(c.max_speed_mps, c.speed_jitter, rng_);
  next_goal_ = 0;
  tracker_.Reset();
  total_ = {};
  plan_id_offset_ = 0;
  failed_ = false;
  last_v_mps_ = 0.0;
  if (!goals_.empty()) executor_.Reset(rng_.Next(), goals_.front().position());
}

ExecutionInput MakeExecutionInput(const HanpConfig& c, const AgentView& me, double t_s, double command_mps,
                                  double max_speed_mps, std::span<const HumanEstimate> others) {
  ExecutionInput in;
  in.t_s = t_s;
  in.pose = me.pose;
  in.speed_mps = me.velocity_mps.dot(Heading(me.pose.yaw_rad));
  in.command_mps = command_mps;
  in.max_speed_mps = max_speed_mps;
  in.max_accel_mps2 = c.max_accel_mps2;
  in.robot_radius_m = c.robot_radius_m;
  in.others = others;
  return in;
}

BaseCommand HanpController::Compute(const Perception& p) {
  if (done() || failed_) return {};
  const std::vector<HumanEstimate>& others = tracker_.Observe(p, self_, rng_);
  FollowCommand f = executor_.Step(
      MakeExecutionInput(shared_->config, p.agents[self_], p.t_s, last_v_mps_, max_speed_mps_, others));
  if (executor_.state() == ExecutionState::kFailed) failed_ = true;
  if (executor_.state() == ExecutionState::kDone) {
    total_ += executor_.stats();
    plan_id_offset_ += executor_.plan_id();
    if (++next_goal_ < goals_.size()) executor_.Reset(rng_.Next(), goals_[next_goal_].position());
    f = {};
  }
  last_v_mps_ = f.v_mps;
  return {f.v_mps, f.omega_radps};
}

void HanpController::AppendMetrics(std::vector<std::pair<std::string, double>>* out) const {
  ExecutionStats all = total_;
  if (!done()) all += executor_.stats();  // at its last goal the executor's stats went into total_
  AppendExecutionMetrics(all, out);
  out->emplace_back("execution_failed", failed_ ? 1.0 : 0.0);
}

namespace {

// `cost_model: NAME` or `cost_model: {type: NAME, social_scale: ...}`.
std::function<std::unique_ptr<CostModel>()> PrepareCostModel(const ConfigNode& n, double robot_radius_m) {
  CostModelParams params;
  params.robot_radius_m = robot_radius_m;
  std::string name;
  if (n.IsScalar()) {
    name = n.AsString();
  } else {
    n.CheckKeys({"type", "social_scale", "human_cell_cost", "predictive_lookahead_s", "predictive_sigma_m"});
    name = n["type"].AsString();
    params.social_scale = n.GetDouble("social_scale", params.social_scale);
    params.human_cell_cost = n.GetDouble("human_cell_cost", params.human_cell_cost);
    params.predictive.lookahead_s = n.GetDouble("predictive_lookahead_s", params.predictive.lookahead_s);
    params.predictive.sigma_m = n.GetDouble("predictive_sigma_m", params.predictive.sigma_m);
  }
  try {
    MakeCostModel(name, params);  // fails now, at load, for an unknown name
  } catch (const std::invalid_argument& e) {
    n.Fail(e.what());
  }
  return [name, params] { return MakeCostModel(name, params); };
}

}  // namespace

std::shared_ptr<const HanpShared> PrepareHanpShared(const ConfigNode& params, const AgentContext& context) {
  params.CheckKeys({"type", "cost_model", "safe_cost_model", "cell_size_m", "replan_rate_hz", "latency_s",
                    "latency_jitter_s", "wait_timeout_s", "safe_hold_s", "fail_timeout_s", "wait_on_potential_conflict",
                    "occupancy_length_m", "conflict_horizon_s", "velocity_mode", "perception_noise_m", "speed_jitter",
                    "waypoint_tolerance_m", "lookahead_m", "turn_in_place_deg", "heading_kp", "tracker_window_s",
                    "plan_change_m"});
  auto shared = std::make_shared<HanpShared>();
  HanpConfig& c = shared->config;
  ExecutionConfig& e = c.execution;
  const double replan_rate_hz = params.GetDouble("replan_rate_hz", 1.0 / e.replan_period_s);
  if (replan_rate_hz <= 0) params["replan_rate_hz"].Fail("replan_rate_hz must be positive");
  e.replan_period_s = 1.0 / replan_rate_hz;
  e.latency_mean_s = params.GetDouble("latency_s", e.latency_mean_s);
  e.latency_jitter_s = params.GetDouble("latency_jitter_s", e.latency_jitter_s);
  e.wait_timeout_s = params.GetDouble("wait_timeout_s", e.wait_timeout_s);
  e.safe_hold_s = params.GetDouble("safe_hold_s", e.safe_hold_s);
  e.fail_timeout_s = params.GetDouble("fail_timeout_s", e.fail_timeout_s);
  e.wait_on_potential_conflict = params.GetBool("wait_on_potential_conflict", e.wait_on_potential_conflict);
  e.plan_change_m = params.GetDouble("plan_change_m", e.plan_change_m);
  e.conflict.occupancy_length_m = params.GetDouble("occupancy_length_m", e.conflict.occupancy_length_m);
  e.conflict.horizon_s = params.GetDouble("conflict_horizon_s", e.conflict.horizon_s);
  e.follower.waypoint_tolerance_m = params.GetDouble("waypoint_tolerance_m", e.follower.waypoint_tolerance_m);
  e.follower.lookahead_m = params.GetDouble("lookahead_m", e.follower.lookahead_m);
  e.follower.turn_in_place_rad = params.GetDouble("turn_in_place_deg", e.follower.turn_in_place_rad * 180.0 / kPi) * kPi / 180.0;
  e.follower.heading_kp = params.GetDouble("heading_kp", e.follower.heading_kp);
  if (e.latency_mean_s < 0 || e.latency_jitter_s < 0) params.Fail("latency_s and latency_jitter_s must be >= 0");
  if (e.wait_timeout_s <= 0 || e.fail_timeout_s <= 0) params.Fail("wait_timeout_s and fail_timeout_s must be positive");
  c.perception_noise_m = params.GetDouble("perception_noise_m", 0.0);
  c.speed_jitter = params.GetDouble("speed_jitter", 0.0);
  if (c.perception_noise_m < 0 || c.speed_jitter < 0 || c.speed_jitter >= 1)
    params.Fail("perception_noise_m must be >= 0 and speed_jitter in [0, 1)");
  c.tracker.window_s = params.GetDouble("tracker_window_s", c.tracker.window_s);
  c.robot_radius_m = context.radius_m;
  c.max_speed_mps = context.max_speed_mps;
  c.max_accel_mps2 = context.max_accel_mps2;

  GridConfig grid;
  grid.cell_size_m = params.GetDouble("cell_size_m", grid.cell_size_m);
  if (grid.cell_size_m < 0.01 || grid.cell_size_m > 1.0) params["cell_size_m"].Fail("cell_size_m must be in [0.01, 1]");
  grid.inflation_m = context.radius_m;
  shared->grid = std::make_shared<const OccupancyGrid>(RasterizeStatic(context.world->model(), grid));
  shared->make_optimistic = PrepareCostModel(params.Has("cost_model") ? params["cost_model"] : ConfigNode{YAML::Node("optimistic"), params.file, params.path + ".cost_model"}, context.radius_m);
  shared->make_safe = PrepareCostModel(params.Has("safe_cost_model") ? params["safe_cost_model"] : ConfigNode{YAML::Node("static"), params.file, params.path + ".safe_cost_model"}, context.radius_m);
  shared->make_velocity = PrepareVelocityMode(params.Has("velocity_mode") ? params["velocity_mode"] : ParseYamlString("{type: projection}", *params.file));
  return shared;
}

std::function<std::unique_ptr<RobotController>()> PrepareHanp(const ConfigNode& params, const AgentContext& context) {
  if (context.goals.empty()) params.Fail("controller hanp needs a 'goal' or 'goals'");
  std::shared_ptr<const HanpShared> shared = PrepareHanpShared(params, context);
  // Goals on occupied cells can never be reached: say so now, not after a timeout.
  for (std::size_t k = 0; k < context.goals.size(); ++k) {
    Cell cell;
    const Vec2 g = context.goals[k].position();
    if (!WorldToCell(*shared->grid, g, &cell) || shared->grid->occupied[shared->grid->Index(cell)])
      params.Fail(fmt::format("goal {} ({:.2f}, {:.2f}) is off the map or inside an inflated obstacle", k, g.x(), g.y()));
  }
  const int self = context.index;
  std::vector<Pose2> goals = context.goals;
  return [shared, self, goals] {
    return std::make_unique<HanpController>(shared, self, goals);
  };
}

}  // namespace hrisim
