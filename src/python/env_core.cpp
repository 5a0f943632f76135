#include "python/env_core.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include "common/config_error.h"
#include "common/rng.h"

namespace hrisim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// `agents.<agent>.controller={type: in_process, ...}`, keeping the keys the external planner's
// controller shares with the agent's own (a hanp robot's velocity_mode and follower, say), so
// path actions are followed as the scenario's robot would follow its plans.
std::string InProcessOverride(const AgentConfig& agent) {
  YAML::Node controller(YAML::NodeType::Map);
  controller["type"] = "in_process";
  if (agent.node.Has("controller")) {
    const ConfigNode own = agent.node["controller"];
    if (own.IsMap())
      for (const Param<ForeignConfig>& p : ForeignParams())
        if (own.Has(p.name)) controller[p.name] = YAML::Clone(own[p.name].node);
  }
  YAML::Emitter out;
  out << YAML::Flow << controller;
  return fmt::format("agents.{}.controller={}", agent.name, out.c_str());
}

std::size_t FindRobot(const Scenario& s, const std::string& name) {
  std::string names;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (s.agents[i].name == name) {
      if (s.agents[i].kind != AgentKind::kRobot)
        throw ConfigError(
            fmt::format("{}: agent '{}' is a person; hrisim.Env decides for a robot (agent=...)", s.file, name));
      return i;
    }
    if (s.agents[i].kind == AgentKind::kRobot) names += (names.empty() ? "" : ", ") + s.agents[i].name;
  }
  throw ConfigError(fmt::format("{}: no agent '{}' (robots: {})", s.file, name, names.empty() ? "none" : names));
}

void CheckFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::invalid_argument(fmt::format("action: {} is not a finite number ({})", what, v));
}

}  // namespace

double Reward(const RewardConfig& c, const RewardTerms& t) {
  double r = c.progress_reward_per_m * t.progress_m;
  if (t.timeout)
    r += c.timeout_penalty;
  else if (t.collision_onsets > 0)
    r += c.collision_penalty;
  else if (t.reached_goal)
    r += c.success_reward;
  else if (t.min_gap_to_humans_m < c.discomfort_dist_m)
    r += (t.min_gap_to_humans_m - c.discomfort_dist_m) * c.discomfort_penalty_factor * t.dt_s;
  return r;
}

std::shared_ptr<const LoadedScenario> LoadEnvScenario(const EnvOptions& o) {
  // The file and variant as they are, for the robot's own controller keys; the caller's sets
  // apply on top of the in_process controller, so they may address its keys.
  const Sweep probe = LoadSweep(o.scenario_file);
  const SweepConfiguration& plain = FindConfiguration(probe, o.variant);
  const AgentConfig& agent = plain.scenario.agents[FindRobot(plain.scenario, o.agent)];
  auto loaded = std::make_shared<LoadedScenario>();
  SweepOverrides overrides;
  overrides.sets.push_back(InProcessOverride(agent));
  overrides.sets.insert(overrides.sets.end(), o.sets.begin(), o.sets.end());
  loaded->sweep = LoadSweep(o.scenario_file, overrides);
  loaded->configuration = &FindConfiguration(loaded->sweep, o.variant);
  const Scenario& s = loaded->configuration->scenario;
  loaded->agent = FindRobot(s, o.agent);
  loaded->path_actions = o.path_actions;
  {  // a fresh robot, joined to a slot of its own, tells its limits and map
    SharedObjects objects;
    const std::unique_ptr<Agent> robot = s.agents[loaded->agent].make();
    robot->Join(objects);
    const auto slot =
        objects.GetOrMake<InProcessSlot>(InProcessSlotKey(o.agent), [] { return std::make_shared<InProcessSlot>(); });
    if (!slot->controller) throw std::logic_error(fmt::format("agent '{}' did not join as in_process", o.agent));
    loaded->limits = slot->controller->trial().limits;
    loaded->map = slot->controller->trial().map;
  }
  const int others = static_cast<int>(s.agents.size()) - 1;
  loaded->max_others = o.max_others < 0 ? others : o.max_others;
  return loaded;
}

EnvCore::EnvCore(std::shared_ptr<const LoadedScenario> loaded, RewardConfig reward)
    : loaded_(std::move(loaded)), reward_(reward) {}

EnvCore::~EnvCore() = default;

const TrialResult& EnvCore::result() const {
  if (!finished()) throw std::logic_error("the episode has not ended");
  return result_;
}

void EnvCore::Reset(std::optional<uint64_t> seed, const ObservationView& out) {
  trial_.reset();  // before its slot: the controller the slot points to goes with it
  const SweepConfiguration& c = *loaded_->configuration;
  if (seed) {
    seed_base_ = *seed;
    episode_ = 0;
    seed_ = *seed;
  } else if (seed_base_) {
    seed_ = MixSeed(*seed_base_, static_cast<uint64_t>(episode_));
  } else {
    seed_ = TrialSeed(c.scenario.seed, c.variant, c.point_text,
                      static_cast<int>(episode_offset_ + episode_ * episode_stride_));
  }
  ++episode_;
  objects_ = std::make_unique<SharedObjects>();
  const std::string& robot = c.scenario.agents[loaded_->agent].name;
  slot_ = objects_->GetOrMake<InProcessSlot>(InProcessSlotKey(robot), [] { return std::make_shared<InProcessSlot>(); });
  TrialOptions options;
  options.objects = objects_.get();
  trial_ = std::make_unique<Trial>(c.scenario, seed_, options);
  if (!slot_->controller) throw std::logic_error(fmt::format("agent '{}' did not join as in_process", robot));
  AdvanceToDecision();
  Write(out);
}

void EnvCore::AdvanceToDecision() {
  while (!trial_->finished()) {
    if (trial_->ControlDue(loaded_->agent) && slot_->controller->Observe(trial_->perception())) return;
    trial_->Step();
  }
  Finish();
}

void EnvCore::Finish() {
  result_ = trial_->Result();
  metrics_ = FlattenMetrics(scenario(), result_);
  // The end as it is (ground truth): the controller observes no more.
  const Perception& p = trial_->perception();
  const std::size_t self = loaded_->agent;
  ForeignState& e = end_state_;
  e.step = -1;
  e.t_s = p.t_s;
  e.pose = p.agents[self].pose;
  e.velocity_mps = p.agents[self].velocity_mps;
  e.speed_mps = e.velocity_mps.dot(Heading(e.pose.yaw_rad));
  const ForeignController& controller = *slot_->controller;
  e.goal_index = controller.Status().done ? controller.trial().goals.size() : controller.state().goal_index;
  e.others.clear();
  for (std::size_t j = 0; j < p.agents.size(); ++j)
    if (j != self)
      e.others.push_back({scenario().agents[j].name, p.agents[j].pose.position(), p.agents[j].velocity_mps,
                          p.agents[j].pose.yaw_rad, p.agents[j].radius_m, p.agents[j].is_human});
}

double EnvCore::GapToHumans() {
  const Perception& p = trial_->perception();
  const AgentView& me = p.agents[loaded_->agent];
  double gap = kInf;
  for (std::size_t j = 0; j < p.agents.size(); ++j)
    if (j != loaded_->agent && p.agents[j].is_human)
      gap =
          std::min(gap, (p.agents[j].pose.position() - me.pose.position()).norm() - me.radius_m - p.agents[j].radius_m);
  return gap;
}

StepReport EnvCore::Step(double v_mps, double omega_radps, const std::vector<Vec2>& path, const ObservationView& out) {
  if (!trial_) throw std::logic_error("call reset() before step()");
  if (trial_->finished())
    throw std::logic_error(fmt::format("the episode has ended ({}); call reset()",
                                       TrialOutcomeName(trial_->outcome().value_or(TrialOutcome::kError))));
  ForeignReply reply;
  if (loaded_->path_actions) {
    if (path.empty()) throw std::invalid_argument("action: a path needs at least one point");
    for (const Vec2& q : path) {
      CheckFinite(q.x(), "a path point's x");
      CheckFinite(q.y(), "a path point's y");
    }
    reply.has_path = true;
    reply.path_m = path;
  } else {
    CheckFinite(v_mps, "v_mps");
    CheckFinite(omega_radps, "omega_radps");
    reply.v_mps = v_mps;
    reply.omega_radps = omega_radps;
  }
  ForeignController& controller = *slot_->controller;
  const std::size_t self = loaded_->agent;
  const ForeignState& before = controller.state();
  const Vec2 goal = controller.trial().goals[before.goal_index].position();
  const double distance_before_m = (goal - before.pose.position()).norm();
  const AgentResult& running = trial_->running_result(self);
  const int onsets_before = running.collisions + running.radius_overlaps;
  const double t0_s = trial_->time_s();

  slot_->reply = std::move(reply);
  slot_->answered = true;
  trial_->Step();
  AdvanceToDecision();

  StepReport r;
  const Perception& p = trial_->perception();
  r.terms.progress_m = distance_before_m - (goal - p.agents[self].pose.position()).norm();
  r.terms.collision_onsets = running.collisions + running.radius_overlaps - onsets_before;
  r.terms.min_gap_to_humans_m = GapToHumans();
  r.terms.reached_goal = controller.Status().done;
  const std::optional<TrialOutcome> outcome = trial_->outcome();
  r.terms.timeout = outcome == TrialOutcome::kTimeout;
  r.terms.dt_s = trial_->time_s() - t0_s;
  r.reward = Reward(reward_, r.terms);
  r.truncated = r.terms.timeout;
  r.terminated = outcome.has_value() && !r.truncated;
  Write(out);
  return r;
}

void EnvCore::Write(const ObservationView& out) {
  const ForeignController& controller = *slot_->controller;
  const ForeignState& s = trial_->finished() ? end_state_ : controller.state();
  const std::vector<Pose2>& goals = controller.trial().goals;
  const Pose2& goal = goals[std::min(s.goal_index, goals.size() - 1)];
  out.t_s[0] = s.t_s;
  out.pose[0] = s.pose.x_m;
  out.pose[1] = s.pose.y_m;
  out.pose[2] = s.pose.yaw_rad;
  out.velocity_mps[0] = s.velocity_mps.x();
  out.velocity_mps[1] = s.velocity_mps.y();
  out.speed_mps[0] = s.speed_mps;
  out.goal[0] = goal.x_m;
  out.goal[1] = goal.y_m;
  out.goal[2] = goal.yaw_rad;
  out.goal_index[0] = static_cast<int64_t>(s.goal_index);
  const std::size_t n = s.others.size(), max = static_cast<std::size_t>(loaded_->max_others);
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  if (n > max) {  // the nearest, nearest first
    auto distance = [&](std::size_t k) { return (s.others[k].position_m - s.pose.position()).squaredNorm(); };
    std::partial_sort(order_.begin(), order_.begin() + max, order_.end(),
                      [&](std::size_t a, std::size_t b) { return distance(a) < distance(b); });
  }
  for (std::size_t k = 0; k < max; ++k) {
    const bool have = k < n;
    const ForeignOther* o = have ? &s.others[order_[k]] : nullptr;
    out.others_pose[3 * k] = have ? o->position_m.x() : 0.0;
    out.others_pose[3 * k + 1] = have ? o->position_m.y() : 0.0;
    out.others_pose[3 * k + 2] = have ? o->yaw_rad : 0.0;
    out.others_velocity_mps[2 * k] = have ? o->velocity_mps.x() : 0.0;
    out.others_velocity_mps[2 * k + 1] = have ? o->velocity_mps.y() : 0.0;
    out.others_radius_m[k] = have ? o->radius_m : 0.0;
    out.others_is_human[k] = have && o->is_human;
    out.others_mask[k] = have;
  }
}

}  // namespace hrisim
