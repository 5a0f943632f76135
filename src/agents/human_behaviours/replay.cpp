#include "agents/human_behaviours/replay.h"

#include <algorithm>
#include <filesystem>
#include <limits>

#include <fmt/core.h>

#include "agents/human_behaviours/crowd_human.h"
#include "agents/human_behaviours/registry.h"

namespace hrisim {

namespace fs = std::filesystem;

Vec2 ParkingSpot(int agent_index) { return {kParkingDistance_m + kParkingSpacing_m * agent_index, kParkingDistance_m}; }

ReplayHuman::ReplayHuman(ReplayConfig config)
    : config_(std::move(config)), parked_m_(ParkingSpot(config_.agent_index)) {}

ReplayHuman::~ReplayHuman() = default;

void ReplayHuman::Reset(Rng& rng) {
  rng_ = Rng(rng.Next());  // the reactive model's draws, if it ever takes over
  present_ = left_ = false;
  present_s_ = last_t_s_ = 0.0;
  reactive_.reset();
  react_t_s_ = react_distance_m_ = reacted_s_ = 0.0;
}

void ReplayHuman::Observe(const Perception& p) {
  if (reactive_) {
    shifted_ = p;  // the reactive model's clock starts at the switch
    shifted_.t_s = p.t_s - react_t_s_;
    reactive_->Observe(shifted_);
    return;
  }
  if (!present_ || !config_.react_as || config_.react_within_m <= 0) return;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < p.agents.size(); ++j)
    if (static_cast<int>(j) != p.self && !p.agents[j].is_human)
      nearest = std::min(nearest, (p.agents[j].pose.position() - pose_.position()).norm());
  if (nearest > config_.react_within_m) return;
  // The switch: the reactive model from here, at the recorded velocity, to the last recorded position.
  CrowdMemberConfig c = *config_.react_as;
  c.start = pose_;
  c.initial_velocity_mps = velocity_mps_;
  c.goals_m = {config_.person->samples.back().pos_m};
  c.start_delay_s = c.start_jitter_s = 0.0;
  reactive_ = std::make_unique<CrowdHuman>(c);
  reactive_->Reset(rng_);
  react_t_s_ = p.t_s;
  react_distance_m_ = nearest;
  shifted_ = p;
  shifted_.t_s = 0.0;
  reactive_->Observe(shifted_);
}

Pose2 ReplayHuman::PoseAt(double t_s, double dt_s) {
  if (reactive_) {
    if (left_) return {parked_m_.x(), parked_m_.y(), pose_.yaw_rad};
    pose_ = reactive_->PoseAt(t_s - react_t_s_, dt_s);
    reacted_s_ = t_s - react_t_s_;
    present_s_ += t_s - last_t_s_;
    last_t_s_ = t_s;
    if (reactive_->Status().done) {  // arrived at its last recorded position: it leaves
      present_ = false;
      left_ = true;
    }
    return pose_;
  }
  // The trial's clock is a sum of physics steps: within kReplayTimeTolerance_s of its first or
  // last sample a person counts as there, at that sample.
  const Track& track = *config_.person;
  const double t = t_s + config_.t0_s;
  const bool present = t >= track.start_s() - kReplayTimeTolerance_s && t <= track.end_s() + kReplayTimeTolerance_s;
  const TrackState s = TrackAt(track, std::clamp(t, track.start_s(), track.end_s()));
  if (present_ && present) present_s_ += t_s - last_t_s_;
  last_t_s_ = t_s;
  present_ = present;
  left_ = t > track.end_s() + kReplayTimeTolerance_s;
  pose_ = {s.pos_m.x(), s.pos_m.y(), s.heading_rad};
  velocity_mps_ = s.vel_mps;
  if (!present_) return {parked_m_.x(), parked_m_.y(), s.heading_rad};
  return pose_;
}

AgentStatus ReplayHuman::Status() const {
  AgentStatus s{.done = left_, .present = present_};  // no goal: it ends where its track ends
  if (reactive_ && !left_)
    s.state = "reacting";
  else
    s.state = present_ ? "replay" : (left_ ? "left" : "absent");
  return s;
}

void ReplayHuman::AppendMetrics(AgentMetrics* metrics) const {
  std::vector<std::pair<std::string, double>>* out = &metrics->values;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out->emplace_back("track", config_.person->id);
  out->emplace_back("group", config_.group);
  out->emplace_back("present_s", present_s_);
  out->emplace_back("reacted", reactive_ ? 1.0 : 0.0);
  out->emplace_back("reacted_s", reacted_s_);
  out->emplace_back("react_t_s", reactive_ ? react_t_s_ : nan);
  out->emplace_back("react_distance_m", reactive_ ? react_distance_m_ : nan);
}

std::string ReplayGroupName(const std::string& recording, int group) {
  return group >= 0 ? fmt::format("{}#{}", recording, group) : std::string();
}

const ParamTable<ReplayConfig>& ReplayParamTable() {
  using C = ReplayConfig;
  static const ParamTable<C> table{
      ParamField("recording", &C::recording, "",
                 "the recorded scene's folder (models/recordings/eth, ...), relative to the scenario file"),
      ParamField("track", &C::track, "", "the person's id in obsmat.txt"),
      ParamField("t0_s", &C::t0_s, "s", "the recording's time at trial time 0 (the window's start)"),
      ParamField("group", &C::group, "",
                 "its recorded group (−1: alone), the scenario's group RECORDING#GROUP; default: the recording's"),
      ParamField("react_within_m", &C::react_within_m, "m",
                 "hand the person to react_as once a robot is this close (0: never)"),
      ParamComponent<C>("react_as", "(none)",
                        "the reactive model taking over: {type: social_force|orca, ...} without goal")};
  return table;
}

HumanBehaviourMaker PrepareReplayHuman(const ConfigNode& params, const AgentContext& context) {
  ReplayConfig c;
  c.group = -2;  // unset
  ReplayParamTable().Parse(params, &c);
  if (!params.Has("recording")) params.Fail("a replayed person needs 'recording' (a recorded scene's folder)");
  if (!params.Has("track")) params.Fail("a replayed person needs 'track' (its id in obsmat.txt)");
  fs::path dir(c.recording);
  if (dir.is_relative() && params.file) dir = fs::path(*params.file).parent_path() / dir;
  const std::string key = "recordings/" + dir.lexically_normal().string();
  // Loaded once per configuration, shared read-only by every person's maker and trial.
  auto load = [&] { return new Recording(LoadRecording(dir.string())); };
  try {
    c.loaded = SharedOrMade<Recording>(context.prepared, key, load);
  } catch (const ConfigError& e) {
    params["recording"].Fail(e.what());
  }
  c.person = c.loaded->Find(c.track);
  if (!c.person) params["track"].Fail(fmt::format("the recording {} has no track {}", dir.string(), c.track));
  if (c.group == -2)
    c.group = c.person->group;
  else if (c.group != c.person->group)
    params["group"].Fail(fmt::format("track {} is in recorded group {}, not {}", c.track, c.person->group, c.group));
  if (c.react_within_m < 0) params["react_within_m"].Fail("react_within_m must be >= 0");
  if (params.Has("react_as")) {
    const ConfigNode r = params["react_as"];
    if (!r.IsMap() || !r.Has("type")) r.Fail("expected {type: social_force|orca, ...}");
    const std::string type = r["type"].AsString();
    if (type != "social_force" && type != "orca") r["type"].Fail("react_as: expected social_force or orca");
    if (r.Has("goal") || r.Has("goals")) r.Fail("react_as takes no goal: it walks to the last recorded position");
    // Parsed and checked as a crowd member now; its start, velocity and goal are set at the switch.
    ConfigNode with_goal{YAML::Clone(r.node), r.file, r.path};
    const Vec2 last = c.person->samples.back().pos_m;
    YAML::Node goal(YAML::NodeType::Sequence);
    goal.push_back(last.x());
    goal.push_back(last.y());
    with_goal.node["goal"] = goal;
    const std::unique_ptr<HumanBehaviour> probe = PrepareHumanBehaviour(with_goal, context)();
    c.react_as = static_cast<const CrowdHuman&>(*probe).config();
  } else if (c.react_within_m > 0) {
    params["react_within_m"].Fail("react_within_m needs react_as: {type: social_force|orca, ...}");
  }
  c.agent_index = context.index;
  return [c] { return std::make_unique<ReplayHuman>(c); };
}

// The entry registered in builtin.cpp.
Registry<HumanBehaviourFactory>::Entry ReplayHumanEntry() {
  return {"replay",
          "a recorded person following its track, present from its first sample to its last; optionally handed "
          "to a reactive model near a robot (issue 25)",
          ReplayParamTable().Describe(), PrepareReplayHuman};
}

}  // namespace hrisim
