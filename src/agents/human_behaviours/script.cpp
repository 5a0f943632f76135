#include "agents/human_behaviours/script.h"

#include <algorithm>

namespace hrisim {

HumanScript::HumanScript(Pose2 start, HumanScriptConfig config) : start_(start), config_(std::move(config)) {
  for (auto it = config_.steps.rbegin(); it != config_.steps.rend() && !destination_; ++it)
    if (it->kind == ScriptStep::Kind::kMove) destination_ = it->target_m;
}

void HumanScript::Reset(Rng& rng) {
  double t = config_.start_delay_s + (config_.start_jitter_s > 0 ? rng.Uniform(0.0, config_.start_jitter_s) : 0.0);
  Vec2 at = start_.position();
  double yaw = start_.yaw_rad;
  segments_.clear();
  segments_.push_back({0.0, t, at, at, yaw});
  for (const ScriptStep& s : config_.steps) {
    if (s.kind == ScriptStep::Kind::kWait) {
      segments_.push_back({t, t + s.duration_s, at, at, yaw});
      t += s.duration_s;
      continue;
    }
    const Vec2 delta = s.target_m - at;
    if (delta.norm() > 1e-9) yaw = std::atan2(delta.y(), delta.x());
    const double duration = delta.norm() / s.speed_mps;
    segments_.push_back({t, t + duration, at, s.target_m, yaw});
    t += duration;
    at = s.target_m;
  }
  cursor_ = 0;
  done_ = false;
}

Pose2 HumanScript::PoseAt(double t_s, double /*dt_s*/) {
  while (cursor_ + 1 < segments_.size() && t_s >= segments_[cursor_].t_end_s) ++cursor_;
  const Segment& s = segments_[cursor_];
  done_ = cursor_ + 1 == segments_.size() && t_s >= s.t_end_s;
  const double span = s.t_end_s - s.t_begin_s;
  const double u = span > 0 ? std::clamp((t_s - s.t_begin_s) / span, 0.0, 1.0) : 1.0;
  const Vec2 p = s.from_m + u * (s.to_m - s.from_m);
  return {p.x(), p.y(), s.yaw_rad};
}

const ParamTable<HumanScriptConfig>& HumanScriptParamTable() {
  using C = HumanScriptConfig;
  static const ParamTable<C> table{
      ParamComponent<C>("steps", "[]", "the script: [{move_to: POINT, speed_mps: V} | {wait_s: T}] (Listing 4.2)"),
      ParamField("start_delay_s", &C::start_delay_s, "s", "wait before the first step"),
      ParamField("start_jitter_s", &C::start_jitter_s, "s",
                 "uniform [0, jitter) extra delay per trial: \"natural dithering\" of start times (§3.3.1)")};
  return table;
}

std::function<std::unique_ptr<HumanBehaviour>()> PrepareHumanScript(const ConfigNode& params,
                                                                    const AgentContext& context) {
  HumanScriptConfig c;
  HumanScriptParamTable().Parse(params, &c);
  if (c.start_delay_s < 0 || c.start_jitter_s < 0) params.Fail("start_delay_s and start_jitter_s must be >= 0");
  if (params.Has("steps")) {
    const ConfigNode steps = params["steps"];
    if (!steps.IsSequence()) steps.Fail("expected a list of steps (move_to / wait_s)");
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const ConfigNode step = steps.At(i);
      step.CheckKeys({"move_to", "speed_mps", "wait_s"});
      ScriptStep s;
      if (step.Has("move_to")) {
        s.kind = ScriptStep::Kind::kMove;
        s.target_m = context.resolve_point(step["move_to"]);
        s.speed_mps = step["speed_mps"].AsDouble();
        if (s.speed_mps <= 0) step["speed_mps"].Fail("speed_mps must be positive");
      } else if (step.Has("wait_s")) {
        s.duration_s = step["wait_s"].AsDouble();
        if (s.duration_s < 0) step["wait_s"].Fail("wait_s must be >= 0");
      } else {
        step.Fail("a script step needs 'move_to' (with 'speed_mps') or 'wait_s'");
      }
      c.steps.push_back(s);
    }
  }
  return [start = context.start, c] { return std::make_unique<HumanScript>(start, c); };
}

// The entry registered in builtin.cpp.
Registry<HumanBehaviourFactory>::Entry ScriptHumanEntry() {
  return {"script", "move_to / wait steps at constant speed, ignoring others (Listing 4.2, §3.3.1)",
          HumanScriptParamTable().Describe(), PrepareHumanScript};
}

}  // namespace hrisim
