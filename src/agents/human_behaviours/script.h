// Scripted human (thesis §4.2, Listing 4.2; docs/models.md#human-script): a sequence of `move_to` (straight line at a
// speed) and `wait_s` steps after an optional start delay; a pure function of time, so the human is exactly where its
// script says, whatever the robot does.
#pragma once

#include <functional>

#include "agents/human_agent.h"
#include "common/params.h"

namespace hrisim {

struct ScriptStep {
  enum class Kind { kMove, kWait } kind = Kind::kWait;
  Vec2 target_m = Vec2::Zero();  // kMove
  double speed_mps = 1.0;        // kMove
  double duration_s = 0.0;       // kWait
};

struct HumanScriptConfig {
  std::vector<ScriptStep> steps;
  double start_delay_s = 0.0;   // stand still before the first step
  double start_jitter_s = 0.0;  // plus a uniform [0, jitter) delay drawn per trial
};

class HumanScript : public HumanBehaviour {
 public:
  HumanScript(Pose2 start, HumanScriptConfig config);
  void Reset(Rng& rng) override;
  Pose2 PoseAt(double t_s, double dt_s) override;
  AgentStatus Status() const override {
    return {.has_goal = !config_.steps.empty(), .done = done_, .destination = destination_};
  }
  bool prescribed() const override { return true; }

 private:
  struct Segment {
    double t_begin_s, t_end_s;
    Vec2 from_m, to_m;
    double yaw_rad;
  };
  Pose2 start_;
  HumanScriptConfig config_;
  std::vector<Segment> segments_;  // timed from the (jittered) start
  std::size_t cursor_ = 0;
  bool done_ = false;
  std::optional<Vec2> destination_;  // the last move's target
};

const ParamTable<HumanScriptConfig>& HumanScriptParamTable();
std::function<std::unique_ptr<HumanBehaviour>()> PrepareHumanScript(const ConfigNode& params,
                                                                    const AgentContext& context);

}  // namespace hrisim
