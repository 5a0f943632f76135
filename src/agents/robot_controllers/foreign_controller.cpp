#include "agents/robot_controllers/foreign_controller.h"
#include "execution/velocity_modes/registry.h"

#include <cmath>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "common/json.h"

namespace hrisim {
namespace {

// Path replies: a point farther from the robot than this is refused (no world of hrisim's is a
// tenth of it across; docs/external-planners.md).
constexpr double kMaxPathPointDistance_m = 10000.0;

void CheckFinite(double v, const char* what) {
  if (!std::isfinite(v)) throw std::runtime_error(fmt::format("{} is not a finite number ({})", what, v));
}

// YAML → JSON for `config`: maps, lists, and scalars as numbers, booleans, null or strings.
nlohmann::json YamlToJson(const YAML::Node& n) {
  if (n.IsMap()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& kv : n) o[kv.first.as<std::string>()] = YamlToJson(kv.second);
    return o;
  }
  if (n.IsSequence()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& v : n) a.push_back(YamlToJson(v));
    return a;
  }
  if (!n.IsScalar()) return nullptr;
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted
  if (s == "true" || s == "True") return true;
  if (s == "false" || s == "False") return false;
  if (s == "null" || s == "~" || s.empty()) return nullptr;
  try {
    std::size_t used = 0;
    const long long i = std::stoll(s, &used);
    if (used == s.size()) return i;
    const double d = std::stod(s, &used);
    if (used == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

// Finite points within kMaxPathPointDistance_m of the robot: finite but absurd ([1e300,
// -1e300]) overflows the follower's geometry into NaN commands, and the replay's scale.
void CheckPoints(const std::vector<Vec2>& points, Vec2 robot_m, const char* what) {
  for (const Vec2& q : points) {
    CheckFinite(q.x(), fmt::format("{}'s x", what).c_str());
    CheckFinite(q.y(), fmt::format("{}'s y", what).c_str());
    if ((q - robot_m).norm() > kMaxPathPointDistance_m)
      throw std::runtime_error(
          fmt::format("{} ({:g}, {:g}) is more than {:g} m from the robot at ({:.2f}, {:.2f}) "
                      "(docs/external-planners.md)",
                      what, q.x(), q.y(), kMaxPathPointDistance_m, robot_m.x(), robot_m.y()));
  }
}

void CheckIntent(AgentIntent* intent, Vec2 robot_m) {
  std::size_t points = intent->path_m.size();
  for (const std::vector<Vec2>& track : intent->predictions_m) points += track.size();
  if (points > kMaxIntentPoints)
    throw std::runtime_error(
        fmt::format("an intent of {} points; at most {} (docs/external-planners.md#intent)", points, kMaxIntentPoints));
  CheckPoints(intent->path_m, robot_m, "an intent path point");
  for (const std::vector<Vec2>& track : intent->predictions_m) CheckPoints(track, robot_m, "an intent prediction");
  // One line of valid UTF-8 (it goes into a CSV cell and onto the replay), cut at a character.
  std::string text = ValidUtf8(intent->text);
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  if (text.size() > kMaxIntentTextBytes) {
    std::size_t cut = kMaxIntentTextBytes;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    text.resize(cut);
  }
  intent->text = std::move(text);
}

}  // namespace

void CheckForeignReply(ForeignReply* r, Vec2 robot_m) {
  if (r->has_intent) CheckIntent(&r->intent, robot_m);
  if (!r->has_path) {
    CheckFinite(r->v_mps, "v_mps");
    CheckFinite(r->omega_radps, "omega_radps");
    return;
  }
  if (r->path_m.empty()) throw std::runtime_error("path has no points");
  CheckPoints(r->path_m, robot_m, "a path point");
}

std::string ConfigJson(const ConfigNode& params) {
  if (!params.Has("config")) return "{}";
  const ConfigNode config = params["config"];
  if (!config.IsMap()) config.Fail("config must be a map (passed to the planner as a JSON object)");
  return YamlToJson(config.node).dump();
}

std::vector<Param<ForeignConfig>> ForeignParams() {
  using C = ForeignConfig;
  return {
      ParamField("goal_tolerance_m", &C::goal_tolerance_m, "m", "a goal counts as reached within this"),
      ParamField("map_cell_size_m", &C::map_cell_size_m, "m",
                 "cell size of the static map sent once per trial (0: no map)"),
      ParamField("perception_noise_m", &C::perception_noise_m, "m",
                 "sd of Gaussian noise on the others' observed positions"),
      ParamAt<C>(
          "tracker_window_s", [](C& c) -> double& { return c.tracker.window_s; }, "s",
          "the others' velocities: linear fit over this window (§3.3.3)"),
      ParamComponent<C>("velocity_mode", "none", "velocity adaptation along a path reply (hrisim list velocity_modes)"),
      ParamAt<C>(
          "waypoint_tolerance_m", [](C& c) -> double& { return c.follower.waypoint_tolerance_m; }, "m",
          "path replies: waypoint tolerance of the follower (5 cm, §3.3.1)"),
      ParamAt<C>(
          "lookahead_m", [](C& c) -> double& { return c.follower.lookahead_m; }, "m",
          "path replies: pure-pursuit look-ahead distance"),
  };
}

std::shared_ptr<ForeignShared> PrepareForeignShared(const ConfigNode& params, const AgentContext& context,
                                                    const ForeignConfig& config, const char* type) {
  if (context.goals.empty()) params.Fail(fmt::format("controller {} needs a 'goal' or 'goals'", type));
  if (config.goal_tolerance_m <= 0) params["goal_tolerance_m"].Fail("goal_tolerance_m must be positive");
  if (config.map_cell_size_m != 0 && (config.map_cell_size_m < 0.01 || config.map_cell_size_m > 1.0))
    params["map_cell_size_m"].Fail("map_cell_size_m must be 0 (no map) or in [0.01, 1]");
  if (config.perception_noise_m < 0) params["perception_noise_m"].Fail("perception_noise_m must be >= 0");
  auto shared = std::make_shared<ForeignShared>();
  shared->config = config;
  shared->self = context.index;
  for (const AgentHandle& h : context.world->agents()) shared->names.push_back(h.name);
  ForeignTrial& t = shared->trial;
  t.robot = shared->names.at(context.index);
  t.start = context.start;
  t.goals = context.goals;
  t.radius_m = context.radius_m;
  t.control_period_s = 1.0 / context.control_rate_hz;
  t.limits = {context.max_speed_mps, context.max_accel_mps2, context.max_turn_rate_radps,
              context.max_turn_accel_radps2};
  if (config.map_cell_size_m > 0) {
    GridConfig grid;
    grid.cell_size_m = config.map_cell_size_m;
    grid.inflation_m = context.radius_m;  // `occupied`: where the robot's centre may not be, as hanp plans
    shared->map = std::make_shared<const OccupancyGrid>(RasterizeStatic(context.world->model(), grid));
  }
  t.map = shared->map.get();
  shared->make_velocity = PrepareVelocityMode(ChildOrDefault(params, "velocity_mode", "none"));
  return shared;
}

ForeignController::ForeignController(std::shared_ptr<const ForeignShared> shared,
                                     std::unique_ptr<ForeignPlanner> planner)
    : shared_(std::move(shared)),
      planner_(std::move(planner)),
      trial_(shared_->trial),
      tracker_(shared_->config.tracker, shared_->config.perception_noise_m),
      follower_(shared_->config.follower),
      velocity_(shared_->make_velocity()) {}

ForeignController::~ForeignController() {
  try {
    End("abandoned");  // a trial stopped before its end (SIGINT, a render at --at)
  } catch (const std::exception&) {
  }
}

void ForeignController::Reset(Rng& rng) {
  rng_ = Rng(rng.Next());  // own stream for perception noise
  tracker_.Reset();
  follower_.Clear();
  velocity_->Reset();
  goal_ = 0;
  step_ = 0;
  paths_ = 0;
  intent_ = {};
  intent_id_ = -1;
  velocity_replies_ = 0;
  last_limit_mps_ = 0.0;
  state_ = "idle";
  observed_ = false;
}

void ForeignController::Begin(const TrialInfo& info) {
  trial_ = shared_->trial;
  trial_.scenario = info.scenario;
  trial_.seed = info.seed;
  begun_ = true;
  ended_ = false;
  planner_->Begin(trial_);
}

void ForeignController::End(std::string_view outcome) {
  if (!begun_ || ended_) return;
  ended_ = true;
  planner_->End(outcome);
}

bool ForeignController::Observe(const Perception& p) {
  const AgentView& me = p.agents[shared_->self];
  const std::vector<HumanEstimate>& others = tracker_.Observe(p, shared_->self, rng_);
  const std::vector<Pose2>& goals = trial_.goals;
  while (goal_ < goals.size() &&
         (goals[goal_].position() - me.pose.position()).norm() < shared_->config.goal_tolerance_m)
    ++goal_;
  observed_ = true;
  open_ = !done();
  if (!open_) {
    state_ = "done";
    return false;
  }
  ForeignState& s = state_now_;
  s.step = step_++;
  s.t_s = p.t_s;
  s.pose = me.pose;
  s.velocity_mps = me.velocity_mps;
  s.speed_mps = me.velocity_mps.dot(Heading(me.pose.yaw_rad));
  s.goal_index = goal_;
  s.others.resize(others.size());
  for (std::size_t j = 0, k = 0; j < p.agents.size(); ++j) {
    if (static_cast<int>(j) == shared_->self) continue;
    const HumanEstimate& e = others[k];
    ForeignOther& o = s.others[k++];
    o.name = shared_->names[j];
    o.position_m = e.position_m;
    o.velocity_mps = e.velocity_mps;
    o.yaw_rad = e.yaw_rad;
    o.radius_m = p.agents[j].radius_m;
    o.is_human = p.agents[j].is_human;
  }
  return true;
}

BaseCommand ForeignController::Compute(const Perception& p) {
  const bool open = observed_ ? open_ : Observe(p);
  observed_ = false;
  if (!open) return {};
  return Answer(planner_->Step(trial_, state_now_), p);
}

BaseCommand ForeignController::Answer(ForeignReply r, const Perception& p) {
  const AgentView& me = p.agents[shared_->self];
  const std::vector<HumanEstimate>& others = tracker_.others();
  CheckForeignReply(&r, me.pose.position());
  if (r.has_intent && (intent_id_ < 0 || !(r.intent == intent_))) {
    intent_ = std::move(r.intent);
    ++intent_id_;
  }
  if (!r.has_path) {
    follower_.Clear();
    ++velocity_replies_;
    state_ = "velocity";
    return {r.v_mps, r.omega_radps};  // RobotAgent enforces the limits
  }
  if (r.path_m.size() == 1) r.path_m.insert(r.path_m.begin(), me.pose.position());  // "go to this point"
  if (r.path_m != follower_.path()) {  // the same path again keeps the progress along it
    follower_.SetPath(std::move(r.path_m));
    ++paths_;
  }
  state_ = "path";
  // hanp's local planner: the velocity mode's limit along the path, then the follower (§3.3.1).
  const std::vector<Vec2> remaining = follower_.Remaining(me.pose);
  VelocityInput in;
  in.pose = me.pose;
  in.speed_mps = state_now_.speed_mps;
  in.command_mps = last_limit_mps_;
  in.max_speed_mps = trial_.limits.max_speed_mps;
  in.max_accel_mps2 = trial_.limits.max_accel_mps2;
  in.robot_radius_m = trial_.radius_m;
  in.remaining_m = &remaining;
  in.humans = others;
  last_limit_mps_ = velocity_->SpeedLimit(in);
  const FollowCommand f = follower_.Compute(me.pose, last_limit_mps_);
  return {f.v_mps, f.omega_radps};
}

void ForeignController::AppendMetrics(AgentMetrics* out) const {
  out->values.emplace_back("planner_steps", static_cast<double>(step_));
  out->values.emplace_back("velocity_replies", velocity_replies_);
  out->values.emplace_back("path_changes", paths_);
}

}  // namespace hrisim
