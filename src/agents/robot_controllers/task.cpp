#include "agents/robot_controllers/task.h"
#include "planning/social_planner.h"
#include "tasks/action_selectors/registry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/core.h>

namespace hrisim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Sequencer MakeSequencer(const TaskRobotShared& shared, LegCostFn leg) {
  std::unique_ptr<ActionSelector> selector = shared.make_selector(std::move(leg));
  SequencerConfig s;
  s.reselect_while_running = selector->revises_while_running();
  return Sequencer(std::move(selector), s);
}

}  // namespace

TaskRobotController::TaskRobotController(std::shared_ptr<const TaskRobotShared> shared, int self)
    : shared_(shared),
      self_(self),
      handle_(shared->world->agents()[self]),
      sequencer_(MakeSequencer(*shared, nullptr)),
      executor_(shared->navigation->config.execution, shared->navigation->grid, shared->navigation->make_optimistic(),
                shared->navigation->make_safe(), shared->navigation->make_velocity()),
      estimator_(shared->navigation->grid, shared->make_action_planner.model(), shared->make_action_planner.planner()),
      legs_(shared->navigation->grid, shared->make_action_planner.model(), shared->make_action_planner.planner()),
      grippers_(&shared->world->items(), shared->config.grippers),
      log_(static_cast<int>(shared->goals.size())),
      tracker_(shared->navigation->config.tracker, shared->navigation->config.perception_noise_m) {}

void TaskRobotController::Reset(Rng& rng) {
  rng_ = Rng(rng.Next());  // own stream: latency and manipulation draws never shift the others'
  sequencer_ = MakeSequencer(
      *shared_, [this](const Pose2& from, const Pose2& to) { return legs_.Cost(from.position(), to.position()); });
  for (const TaskGoal& g : shared_->goals) sequencer_.AddGoal(g);
  // The reactive plan above is the only monitor (§4.1.6): it records when each goal is done.
  sequencer_.set_monitor({[this](const TaskGoal& g) { log_.GoalDone(g.id, last_t_s_); }, nullptr});
  grippers_.Reset();
  log_.Reset(static_cast<int>(shared_->goals.size()));
  tracker_.Reset();
  phase_ = Phase::kIdle;
  action_.reset();
  next_select_s_ = 0.0;
  manipulation_requested_ = false;
  was_waiting_ = false;
  wait_episodes_ = 0;
  grasp_failures_ = 0;
  last_v_mps_ = 0.0;
  last_t_s_ = -1.0;
  total_ = {};
  plan_id_offset_ = 0;
  const HanpConfig& nav = shared_->navigation->config;
  max_speed_mps_ = Jittered(nav.max_speed_mps, nav.speed_jitter, rng_);
  executor_.Reset(rng_.Next(), Vec2::Zero());
}

void TaskRobotController::Observe(const Perception& p) { tracker_.Observe(p, self_, rng_); }

void TaskRobotController::AccumulateStats() {
  total_ += executor_.stats();
  plan_id_offset_ += executor_.plan_id();
}

void TaskRobotController::StartDriving(const Pose2& target) {
  AccumulateStats();
  executor_.Reset(rng_.Next(), target.position());
  phase_ = Phase::kDriving;
}

void TaskRobotController::Select(const Perception& p) {
  estimator_.Begin(p.agents[self_].pose.position(), tracker_.others());
  const ActionCostFn cost = [this](const TaskAction& a) { return estimator_.Cost(a.pose.position()); };
  // The selector's rating: the path cost, and no pick or place where a human stands now (its
  // pose inside the human's collision disc). A safe cost model has no path there anyway; an
  // optimistic one would charge the few cells of the disc like any social cost, as if the robot
  // could pick an item from under the busy person's hands (docs/action-selection.md).
  const double robot_radius_m = shared_->navigation->config.robot_radius_m;
  const ActionCostFn rate = [this, &cost, robot_radius_m](const TaskAction& a) {
    for (const HumanEstimate& h : tracker_.others())
      if ((h.position_m - a.pose.position()).norm() < h.radius_m + robot_radius_m)
        return std::numeric_limits<double>::infinity();
    return cost(a);
  };
  const SequencerDecision d = sequencer_.Cycle(grippers_.hands(), rate);
  using Kind = SequencerDecision::Kind;
  if (d.kind == Kind::kNone || d.kind == Kind::kStop) {
    action_.reset();
    phase_ = Phase::kIdle;
    return;
  }
  // Whatever chose it (the fixed order does not rate), an action whose pose the robot's cost
  // model cannot reach now (safe planning, a human on the spot) is waited for where the robot
  // is: what §3.2.6 saw non-optimistic R do. An optimistic model reaches it "through" the human,
  // so the robot drives on and plan execution stops it at the conflict, near its destination.
  const bool reachable = std::isfinite(cost(d.choice->action));
  if (d.kind == Kind::kStart || d.kind == Kind::kPreempt) {
    // A pre-empted drive is abandoned where it is (Listing 5.2's better-opportunity-failure).
    action_ = d.choice->action;
    if (reachable)
      StartDriving(action_->pose);
    else
      phase_ = Phase::kBlocked;
  } else if (phase_ == Phase::kBlocked && reachable) {
    StartDriving(action_->pose);
  } else if (phase_ == Phase::kDriving && !reachable) {
    phase_ = Phase::kBlocked;
  }
}

void TaskRobotController::Fail(const std::string& why, double t_s) {
  sequencer_.ActionFailed(why);
  action_.reset();
  phase_ = Phase::kRecovering;
  recover_until_s_ = t_s + shared_->config.failure_recovery_s;
}

void TaskRobotController::Finish(const GripperOutcome& outcome, double t_s) {
  if (!outcome.ok) {
    Fail(outcome.why, t_s);
    return;
  }
  log_.ActionDone(*action_, t_s);
  sequencer_.ActionSucceeded();  // a place achieves its goal; the monitor records the time
  action_.reset();
  if (sequencer_.open_goals().empty()) {
    phase_ = Phase::kDone;
    log_.AllDone(t_s);
    return;
  }
  phase_ = Phase::kIdle;
  next_select_s_ = t_s;  // choose the next action now, not at the next tick
}

BaseCommand TaskRobotController::Compute(const Perception& p) {
  const TaskRobotConfig& c = shared_->config;
  const double t = p.t_s;
  const double dt = last_t_s_ >= 0 ? t - last_t_s_ : 0.0;
  last_t_s_ = t;
  Observe(p);
  const AgentView& me = p.agents[self_];
  log_.Moved(me.pose.position());
  if (phase_ == Phase::kDone) return {};
  if (std::optional<GripperOutcome> o = grippers_.TakeOutcome()) Finish(*o, t);
  if (phase_ == Phase::kDone) return {};

  if (phase_ == Phase::kManipulating) {
    if (!manipulation_requested_ && t >= manipulate_until_s_) {
      const TaskGoal* goal = nullptr;
      for (const TaskGoal& g : shared_->goals)
        if (g.id == action_->goal) goal = &g;
      if (!goal) {
        Fail("the action's goal is gone", t);
        return {};
      }
      if (action_->kind == ActionKind::kPick) {
        if (c.grasp_failure_probability > 0 && rng_.Uniform(0.0, 1.0) < c.grasp_failure_probability) {
          ++grasp_failures_;
          Fail("the grasp slipped", t);
          return {};
        }
        grippers_.RequestPick(goal->item, goal->needs_both_hands);
      } else {
        grippers_.RequestPlace(goal->item, goal->place);
      }
      manipulation_requested_ = true;
    }
    return {};
  }
  if (phase_ == Phase::kRecovering) {
    if (t < recover_until_s_) return {};
    sequencer_.Reset();
    phase_ = Phase::kIdle;
    next_select_s_ = t;
  }
  if (t >= next_select_s_ - 1e-9) {
    Select(p);
    next_select_s_ = t + c.selection_period_s;
  }

  // E3's "where R waits": blocked by the selector, or stopped by plan execution (a conflict, or
  // no plan to a goal a human stands on), at this distance from the action's pose.
  const ExecutionState es = executor_.state();
  const bool waiting =
      action_ &&
      (phase_ == Phase::kBlocked ||
       (phase_ == Phase::kDriving &&
        (es == ExecutionState::kWaiting || (es == ExecutionState::kIdle && executor_.stats().plan_failures > 0))));
  if (waiting) log_.Waited(dt, (me.pose.position() - action_->pose.position()).norm());
  if (waiting && !was_waiting_) ++wait_episodes_;
  was_waiting_ = waiting;

  BaseCommand cmd;
  if (phase_ == Phase::kDriving) {
    const FollowCommand f = executor_.Step(
        MakeExecutionInput(shared_->navigation->config, me, t, last_v_mps_, max_speed_mps_, tracker_.others()));
    if (executor_.state() == ExecutionState::kFailed) {
      Fail("navigation: " + executor_.stats().failure, t);
    } else if (executor_.state() == ExecutionState::kDone) {
      phase_ = Phase::kAligning;
    } else {
      cmd = {f.v_mps, f.omega_radps};
    }
  }
  if (phase_ == Phase::kAligning) {
    const double err = WrapAngle(action_->pose.yaw_rad - me.pose.yaw_rad);
    if (std::abs(err) > c.align_tolerance_rad) {
      cmd = {0.0, c.align_kp * err};
    } else {
      const bool pick = action_->kind == ActionKind::kPick;
      const double jitter = c.duration_jitter_s > 0 ? rng_.Uniform(0.0, c.duration_jitter_s) : 0.0;
      manipulate_until_s_ = t + (pick ? c.pick_duration_s : c.place_duration_s) + jitter;
      manipulation_requested_ = false;
      phase_ = Phase::kManipulating;
      cmd = {};
    }
  }
  last_v_mps_ = cmd.v_mps;
  return cmd;
}

void TaskRobotController::Actuate(mjData* d, double /*t_s*/, double /*dt_s*/) {
  grippers_.Apply(d, ReadAgentPose(handle_, d));
}

AgentStatus TaskRobotController::Status() const {
  return {.has_goal = !shared_->goals.empty(),
          .done = phase_ == Phase::kDone,
          .plan = &executor_.path(),
          .plan_id = plan_id_offset_ + executor_.plan_id(),
          .state = StateName(),
          .velocity_phase = VelocityPhaseName(executor_.velocity_phase()),
          .waiting_for = phase_ == Phase::kDriving ? OtherAgentIndex(executor_.blocker(), self_) : -1};
}

const char* TaskRobotController::StateName() const {
  switch (phase_) {
    case Phase::kIdle:
      return "idle";
    case Phase::kDriving:
      return ExecutionStateName(executor_.state());
    case Phase::kBlocked:
      return "blocked";
    case Phase::kAligning:
      return "aligning";
    case Phase::kManipulating:
      return action_ && action_->kind == ActionKind::kPick ? "picking" : "placing";
    case Phase::kRecovering:
      return "recovering";
    case Phase::kDone:
      return "done";
  }
  return "?";
}

void TaskRobotController::AppendMetrics(AgentMetrics* metrics) const {
  std::vector<std::pair<std::string, double>>* out = &metrics->values;
  const std::string seq = log_.sequence();
  const int code = ClassifySequence(seq, shared_->config.sequence_classes);
  out->emplace_back("task_done_s", log_.done_s());
  out->emplace_back("task_distance_m", log_.distance_m());
  out->emplace_back("picks", log_.picks());
  out->emplace_back("places", log_.places());
  out->emplace_back("items_moved", grippers_.items_moved());
  out->emplace_back("intention_switches", sequencer_.preemptions());
  out->emplace_back("action_failures", sequencer_.failures());
  out->emplace_back("grasp_failures", grasp_failures_);
  out->emplace_back("sequence_class", code + 1);  // 1-based index into sequence_classes; 0 = other
  out->emplace_back("wait_s", log_.wait_s());
  out->emplace_back("wait_mean_distance_m", log_.wait_mean_distance_m());
  out->emplace_back("wait_max_distance_m", log_.wait_max_distance_m());
  out->emplace_back("wait_episodes", wait_episodes_);
  ExecutionStats all = total_;
  all += executor_.stats();
  AppendExecutionMetrics(all, out);
  out->emplace_back("selection_plans", estimator_.plans());
  for (std::size_t k = 0; k < shared_->goals.size(); ++k) {
    const std::vector<double>& done = log_.goal_done_s();
    out->emplace_back(fmt::format("done_{}_s", shared_->goals[k].item_name), k < done.size() ? done[k] : kNaN);
  }
  metrics->text.emplace_back("task_sequence", seq);
  metrics->text.emplace_back("task_class", code >= 0 ? shared_->config.sequence_classes[code] : "other");
}

namespace {

// A site name, or {site: NAME, offset_m: [dx, dy]}: the site's approach pose moved in the world
// frame (the label stays the site's name), e.g. to move a location along the counter.
TaskLocation ParseLocation(const ConfigNode& n, const World& world, const OccupancyGrid& grid) {
  if (n.IsMap()) n.CheckKeys({"site", "offset_m"});
  const ConfigNode site_node = n.IsMap() ? n["site"] : n;  // no assignment: YAML::Node's writes through
  Vec2 offset = Vec2::Zero();
  if (n.IsMap()) {
    if (n.Has("offset_m")) {
      const std::vector<double> v = n["offset_m"].AsDoubles();
      if (v.size() != 2) n["offset_m"].Fail("expected [dx_m, dy_m] (world frame)");
      offset = Vec2(v[0], v[1]);
    }
  }
  const std::string site = site_node.AsString();
  if (!world.HasSite(site)) {
    std::string known;
    for (const auto& s : world.SiteNames()) known += (known.empty() ? "" : ", ") + s;
    site_node.Fail(fmt::format("no site '{}' in {}; sites: {}", site, world.config().world_file, known));
  }
  Pose2 pose = world.SitePose(site);
  pose.x_m += offset.x();
  pose.y_m += offset.y();
  Cell cell;
  if (!WorldToCell(grid, pose.position(), &cell) || grid.occupied[grid.Index(cell)])
    n.Fail(fmt::format("approach pose '{}' ({:.2f}, {:.2f}) is off the map or inside an inflated obstacle", site,
                       pose.x_m, pose.y_m));
  return {site, pose};
}

std::vector<std::string> ParseStrings(const ConfigNode& n) {
  if (!n.IsSequence()) n.Fail("expected a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(n.At(i).AsString());
  return out;
}

}  // namespace

const ParamTable<TaskRobotConfig>& TaskRobotParamTable() {
  using C = TaskRobotConfig;
  static const ParamTable<C> table{
      ParamComponent<C>("goals", "(required)",
                        "the plan: [{item, from, to, place_at, place_offset_m}], AT(item, location) (§4.1.5)"),
      ParamComponent<C>("action_selector", "opportunistic", "which action next (hrisim list action_selectors)"),
      ParamComponent<C>("navigation", "{}", "the hanp stack's parameters (hrisim list robot_controllers: hanp)"),
      ParamComponent<C>("action_cost_model", "(navigation's cost_model)",
                        "the cost model that rates actions by γ (§4.1.6)"),
      ParamRate<C>(
          "selection_rate_hz", [](C& c) -> double& { return c.selection_period_s; },
          "re-selection while moving (Listing 5.2: \"wait-time 1\")"),
      ParamField("pick_duration_s", &C::pick_duration_s, "s", "a pick takes this long (not in the thesis)"),
      ParamField("place_duration_s", &C::place_duration_s, "s", "a place takes this long (not in the thesis)"),
      ParamField("duration_jitter_s", &C::duration_jitter_s, "s", "each pick/place lasts uniform [d, d + jitter)"),
      ParamField("grasp_failure_probability", &C::grasp_failure_probability, "", "per pick, from the trial's seed"),
      ParamField("failure_recovery_s", &C::failure_recovery_s, "s",
                 "FAILURE → reset after this long (Listing 5.2 :retry)"),
      ParamDegrees<C>(
          "align_tolerance_deg", [](C& c) -> double& { return c.align_tolerance_rad; },
          "facing the surface within this before manipulating"),
      ParamAt<C>(
          "reach_m", [](C& c) -> double& { return c.grippers.reach_m; }, "m", "how far a hand reaches"),
      ParamComponent<C>("two_handed_kinds", "[plate]", "item kinds that need both hands (§4.1.5)"),
      ParamComponent<C>("sequence_classes", "[]", "sequence classes to report, e.g. [B-G-A-G, B-A-G, A-B-G] (Fig 4.8)"),
  };
  return table;
}

std::function<std::unique_ptr<RobotController>()> PrepareTaskRobot(const ConfigNode& params,
                                                                   const AgentContext& context) {
  if (!context.goals.empty())
    params.Fail(
        "controller task takes its goals from its own 'goals' list (AT(item, location)), not the agent's goal(s)");
  auto shared = std::make_shared<TaskRobotShared>();
  shared->world = context.world;
  TaskRobotConfig& c = shared->config;
  TaskRobotParamTable().Parse(params, &c);
  if (c.pick_duration_s < 0 || c.place_duration_s < 0 || c.duration_jitter_s < 0)
    params.Fail("pick_duration_s, place_duration_s and duration_jitter_s must be >= 0");
  if (c.grasp_failure_probability < 0 || c.grasp_failure_probability >= 1)
    params["grasp_failure_probability"].Fail("grasp_failure_probability must be in [0, 1)");
  if (c.failure_recovery_s < 0) params["failure_recovery_s"].Fail("failure_recovery_s must be >= 0");
  if (c.align_tolerance_rad <= 0) params["align_tolerance_deg"].Fail("align_tolerance_deg must be positive");
  if (c.grippers.reach_m <= 0) params["reach_m"].Fail("reach_m must be positive");
  shared->make_selector = PrepareActionSelector(ChildOrDefault(params, "action_selector", "opportunistic"));
  if (params.Has("sequence_classes")) c.sequence_classes = ParseStrings(params["sequence_classes"]);
  const std::vector<std::string> two_handed =
      params.Has("two_handed_kinds") ? ParseStrings(params["two_handed_kinds"]) : std::vector<std::string>{"plate"};

  const ConfigNode nav = params.Has("navigation") ? params["navigation"] : EmptyMapAt(params);
  if (!nav.IsMap()) nav.Fail("expected a map of navigation parameters (those of controller hanp)");
  shared->navigation = PrepareHanpShared(nav, context);
  if (params.Has("action_cost_model")) {
    shared->make_action_planner = PrepareSocialPlanner(
        params["action_cost_model"], ChildOrDefault(nav, "planner", "astar"), CostModelContext{context.radius_m});
  } else {
    shared->make_action_planner = shared->navigation->make_optimistic;  // the robot's own cost model and planner
  }

  const World& world = *context.world;
  const OccupancyGrid& grid = *shared->navigation->grid;
  const ConfigNode goals = params["goals"];
  if (!goals.IsSequence() || goals.size() == 0) goals.Fail("expected a non-empty list of goals {item, from, to}");
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const ConfigNode g = goals.At(k);
    g.CheckKeys({"item", "from", "to", "place_at", "place_offset_m"});
    TaskGoal goal;
    goal.id = static_cast<int>(k);
    goal.item_name = g["item"].AsString();
    goal.item = world.FindItem(goal.item_name);
    if (goal.item < 0) {
      std::string known;
      for (const ItemHandle& it : world.items()) known += (known.empty() ? "" : ", ") + it.name;
      g["item"].Fail(
          fmt::format("no item '{}' in the scenario; items: {}", goal.item_name, known.empty() ? "(none)" : known));
    }
    for (const TaskGoal& other : shared->goals)
      if (other.item == goal.item) g["item"].Fail(fmt::format("item '{}' already has a goal", goal.item_name));
    const std::string& kind = world.items()[goal.item].kind;
    goal.needs_both_hands = std::find(two_handed.begin(), two_handed.end(), kind) != two_handed.end();
    goal.from = ParseLocation(g["from"], world, grid);
    goal.to = ParseLocation(g["to"], world, grid);
    // The kitchen names the surface spot in front of approach pose X "item_X".
    const std::string place_site = g.GetString("place_at", "item_" + goal.to.name);
    if (!world.HasSite(place_site))
      (g.Has("place_at") ? g["place_at"] : g)
          .Fail(fmt::format("no site '{}' to put {} on; give 'place_at: SITE'", place_site, goal.item_name));
    const Pose2 spot = world.SitePose(place_site);
    goal.place.position_m = spot.position();
    goal.place.z_m = world.SiteHeight(place_site);
    goal.place.yaw_rad = spot.yaw_rad;
    if (g.Has("place_offset_m")) {
      const std::vector<double> v = g["place_offset_m"].AsDoubles();
      if (v.size() != 2) g["place_offset_m"].Fail("expected [dx_m, dy_m] (world frame)");
      goal.place.position_m += Vec2(v[0], v[1]);
    }
    shared->goals.push_back(goal);
  }
  const int self = context.index;
  return [shared = std::shared_ptr<const TaskRobotShared>(shared), self] {
    return std::make_unique<TaskRobotController>(shared, self);
  };
}

// The entry registered in builtin.cpp.
Registry<RobotControllerFactory>::Entry TaskControllerEntry() {
  return {"task", "AT(item, location) goals, action selection by γ (§4.1.6) driving with the hanp stack",
          TaskRobotParamTable().Describe(), PrepareTaskRobot};
}

}  // namespace hrisim
