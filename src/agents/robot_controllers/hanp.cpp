#include "agents/robot_controllers/hanp.h"
#include "planning/social_planner.h"
#include "execution/velocity_modes/registry.h"

#include <limits>

#include <fmt/core.h>

namespace hrisim {

HanpController::HanpController(std::shared_ptr<const HanpShared> shared, int self, std::vector<Pose2> goals)
    : shared_(shared),
      self_(self),
      goals_(std::move(goals)),
      executor_(shared->config.execution, shared->grid, shared->make_optimistic(), shared->make_safe(),
                shared->make_velocity()),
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
  start_s_ = c.start_jitter_s > 0 ? rng_.Uniform(0.0, c.start_jitter_s) : 0.0;  // last: earlier draws unchanged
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
  if (p.t_s < start_s_) return {};
  FollowCommand f =
      executor_.Step(MakeExecutionInput(shared_->config, p.agents[self_], p.t_s, last_v_mps_, max_speed_mps_, others));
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

AgentStatus HanpController::Status() const {
  return {.has_goal = !goals_.empty(),
          .done = done(),
          .failed = failed_,
          .plan = &executor_.path(),
          .plan_id = plan_id_offset_ + executor_.plan_id(),
          .state = ExecutionStateName(executor_.state()),
          .velocity_phase = VelocityPhaseName(executor_.velocity_phase()),
          .waiting_for = OtherAgentIndex(executor_.blocker(), self_)};
}

void HanpController::AppendMetrics(AgentMetrics* metrics) const {
  std::vector<std::pair<std::string, double>>* out = &metrics->values;
  ExecutionStats all = total_;
  if (!done()) all += executor_.stats();  // at its last goal the executor's stats went into total_
  AppendExecutionMetrics(all, out);
  out->emplace_back("execution_failed", failed_ ? 1.0 : 0.0);
  // Fig 3.18's pattern: did the first plan crossing a moving human's line pass in front of it, and
  // the last one behind? 1 / 0, NaN when no plan crossed one.
  const auto is = [](PassingSide s, PassingSide want) {
    return s == PassingSide::kNone ? std::numeric_limits<double>::quiet_NaN() : (s == want ? 1.0 : 0.0);
  };
  out->emplace_back("first_plan_front", is(all.first_side, PassingSide::kFront));
  out->emplace_back("last_plan_behind", is(all.last_side, PassingSide::kBehind));
  out->emplace_back("plans_front", all.plans_front);
  out->emplace_back("plans_behind", all.plans_behind);
  out->emplace_back("first_behind_s",
                    all.first_behind_s >= 0 ? all.first_behind_s : std::numeric_limits<double>::quiet_NaN());
}

const ParamTable<HanpConfig>& HanpParamTable() {
  using C = HanpConfig;
  auto e = [](auto get) {
    return [get](C & c) -> auto& { return get(c.execution); };
  };
  static const ParamTable<C> table{
      ParamComponent<C>("cost_model", "optimistic", "the cost model of periodic planning (hrisim list cost_models)"),
      ParamComponent<C>("safe_cost_model", "static",
                        "the cost model after a wait timeout: the blocker is a long-term obstacle (Fig 3.9)"),
      ParamComponent<C>("planner", "astar", "the global planner (hrisim list global_planners)"),
      ParamComponent<C>("velocity_mode", "projection",
                        "velocity adaptation along the path (hrisim list velocity_modes)"),
      ParamField("cell_size_m", &C::cell_size_m, "m", "ε of the planning grid (§3.3.1: 15 cm)"),
      ParamRate<C>("replan_rate_hz", e([](ExecutionConfig& x) -> double& { return x.replan_period_s; }),
                   "periodic replanning (1 Hz in E1, 10 Hz in E5, §3.3.1, §3.4)"),
      ParamAt<C>("latency_s", e([](ExecutionConfig& x) -> double& { return x.latency_mean_s; }), "s",
                 "time a plan takes before it is adopted (§3.3.1: ≈ 300 ms)"),
      ParamAt<C>("latency_jitter_s", e([](ExecutionConfig& x) -> double& { return x.latency_jitter_s; }), "s",
                 "sd of the latency (not in the thesis)"),
      ParamField("replan_clock", &C::replan_clock, "",
                 "fixed: plans start every 1/replan_rate_hz; after_plan: the planner idles 1/replan_rate_hz − "
                 "latency_s after each plan is ready, so each plan's time shifts the later ones (§3.2.5.1)"),
      ParamAt<C>("wait_timeout_s", e([](ExecutionConfig& x) -> double& { return x.wait_timeout_s; }), "s",
                 "Fig 3.9's wait time-out before a safe plan"),
      ParamAt<C>("safe_hold_s", e([](ExecutionConfig& x) -> double& { return x.safe_hold_s; }), "s",
                 "how long a safe plan is kept before planning optimistically again"),
      ParamAt<C>("fail_timeout_s", e([](ExecutionConfig& x) -> double& { return x.fail_timeout_s; }), "s",
                 "give up when no plan is found for this long"),
      ParamAt<C>("wait_on_potential_conflict",
                 e([](ExecutionConfig& x) -> bool& { return x.wait_on_potential_conflict; }), "",
                 "E2 strategy B: also wait on a potential future conflict (§3.2.5)"),
      ParamAt<C>("plan_change_m", e([](ExecutionConfig& x) -> double& { return x.plan_change_m; }), "m",
                 "a new plan leaving the old one by more than this counts as a plan change"),
      ParamAt<C>("occupancy_length_m", e([](ExecutionConfig& x) -> double& { return x.conflict.occupancy_length_m; }),
                 "m", "l of the immediate occupancy path T_l (Eq. 3.1; 1.2 m in E2)"),
      ParamAt<C>("conflict_horizon_s", e([](ExecutionConfig& x) -> double& { return x.conflict.horizon_s; }), "s",
                 "linear projection of the others for potential conflicts (Fig 3.8)"),
      ParamAt<C>("waypoint_tolerance_m",
                 e([](ExecutionConfig& x) -> double& { return x.follower.waypoint_tolerance_m; }), "m",
                 "waypoint tolerance of the follower (5 cm, §3.3.1)"),
      ParamAt<C>("lookahead_m", e([](ExecutionConfig& x) -> double& { return x.follower.lookahead_m; }), "m",
                 "pure-pursuit look-ahead distance"),
      ParamDegrees<C>("turn_in_place_deg",
                      e([](ExecutionConfig& x) -> double& { return x.follower.turn_in_place_rad; }),
                      "heading error above which the robot stops and turns"),
      ParamAt<C>("heading_kp", e([](ExecutionConfig& x) -> double& { return x.follower.heading_kp; }), "1/s",
                 "turning gain in place and at very low speed"),
      ParamField("perception_noise_m", &C::perception_noise_m, "m",
                 "sd of Gaussian noise on observed positions (natural dithering)"),
      ParamField("speed_jitter", &C::speed_jitter, "", "per-trial max speed factor uniform in [1 − j, 1 + j]"),
      ParamField("start_jitter_s", &C::start_jitter_s, "s",
                 "the navigation process starts uniform [0, j) s late: dithering of process start times (§3.3.1)"),
      ParamAt<C>(
          "tracker_window_s", [](C& c) -> double& { return c.tracker.window_s; }, "s",
          "human velocity: linear fit over this window (§3.3.3)"),
  };
  return table;
}

std::shared_ptr<const HanpShared> PrepareHanpShared(const ConfigNode& params, const AgentContext& context) {
  auto shared = std::make_shared<HanpShared>();
  HanpConfig& c = shared->config;
  HanpParamTable().Parse(params, &c);
  const ExecutionConfig& e = c.execution;
  if (e.latency_mean_s < 0 || e.latency_jitter_s < 0) params.Fail("latency_s and latency_jitter_s must be >= 0");
  if (e.wait_timeout_s <= 0 || e.fail_timeout_s <= 0) params.Fail("wait_timeout_s and fail_timeout_s must be positive");
  if (c.start_jitter_s < 0) params["start_jitter_s"].Fail("start_jitter_s must be >= 0");
  if (c.replan_clock == "fixed") {
    c.execution.replan_clock = ReplanClock::kFixed;
  } else if (c.replan_clock == "after_plan") {
    c.execution.replan_clock = ReplanClock::kAfterPlan;
  } else {
    params["replan_clock"].Fail(fmt::format("replan_clock is '{}'; expected fixed or after_plan", c.replan_clock));
  }
  if (c.perception_noise_m < 0 || c.speed_jitter < 0 || c.speed_jitter >= 1)
    params.Fail("perception_noise_m must be >= 0 and speed_jitter in [0, 1)");
  if (c.cell_size_m < 0.01 || c.cell_size_m > 1.0) params["cell_size_m"].Fail("cell_size_m must be in [0.01, 1]");
  c.robot_radius_m = context.radius_m;
  c.max_speed_mps = context.max_speed_mps;
  c.max_accel_mps2 = context.max_accel_mps2;

  GridConfig grid;
  grid.cell_size_m = c.cell_size_m;
  grid.inflation_m = context.radius_m;
  shared->grid = std::make_shared<const OccupancyGrid>(RasterizeStatic(context.world->model(), grid));
  const CostModelContext model_context{context.radius_m};
  const ConfigNode planner = ChildOrDefault(params, "planner", "astar");
  shared->make_optimistic =
      PrepareSocialPlanner(ChildOrDefault(params, "cost_model", "optimistic"), planner, model_context);
  shared->make_safe = PrepareSocialPlanner(ChildOrDefault(params, "safe_cost_model", "static"), planner, model_context);
  shared->make_velocity = PrepareVelocityMode(ChildOrDefault(params, "velocity_mode", "projection"));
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
      params.Fail(
          fmt::format("goal {} ({:.2f}, {:.2f}) is off the map or inside an inflated obstacle", k, g.x(), g.y()));
  }
  const int self = context.index;
  std::vector<Pose2> goals = context.goals;
  return [shared, self, goals] { return std::make_unique<HanpController>(shared, self, goals); };
}

// The entry registered in builtin.cpp.
Registry<RobotControllerFactory>::Entry HanpControllerEntry() {
  return {"hanp", "the thesis' stack: tracking → HANP planner → plan execution (Fig 3.9) → velocity mode → follower",
          HanpParamTable().Describe(), PrepareHanp};
}

}  // namespace hrisim
