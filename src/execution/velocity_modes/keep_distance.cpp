// The `keep_distance` velocity mode (E5 ContextCost, §3.4.1, Fig 3.26).
#include <algorithm>
#include <cmath>

#include "execution/velocity_modes/prediction.h"

namespace hrisim {
namespace {

struct KeepDistanceConfig {
  double min_distance_m = 1.3;  // §3.4: predicted robot–human distance kept ≥ 1.3 m (centre to centre)
  double horizon_s = 5.0;
  double step_s = 0.1;
  // Growing uncertainty of the human's predicted position (§3.4.1, "stopping late"): the
  // predicted disc grows by spread·t. Not quantified in the thesis.
  double spread_mps = 0.1;
  double stop_speed_mps = 0.02;  // v_stop of Fig 3.26
  int candidates = 20;
};

// Fig 3.26 as a state machine. In Brake the limit never rises; in Wait it is 0; the robot
// restarts only when a projection at full speed keeps the distance (§3.4.1, "restarting early").
struct KeepDistanceMode : VelocityMode {
  explicit KeepDistanceMode(KeepDistanceConfig c) : config(c) {}
  void Reset() override { phase_ = VelocityPhase::kCruise; }
  VelocityPhase phase() const override { return phase_; }

  bool Safe(const VelocityInput& in, double v) const {
    // The distance is centre to centre; PredictedGap subtracts the radii, so add them back.
    const double gap = PredictedGap(in, v, config.horizon_s, config.step_s, config.spread_mps, 0.0);
    const double radii = in.robot_radius_m + (in.humans.empty() ? 0.0 : in.humans.front().radius_m);
    return gap + radii >= config.min_distance_m;
  }
  double BestSafe(const VelocityInput& in) const {
    for (double v : Candidates(in.max_speed_mps, config.candidates))
      if (Safe(in, v)) return v;
    return 0.0;
  }
  double SpeedLimit(const VelocityInput& in) override {
    if (!in.remaining_m || in.humans.empty()) {
      phase_ = VelocityPhase::kCruise;
      return in.max_speed_mps;
    }
    switch (phase_) {
      case VelocityPhase::kCruise:
      case VelocityPhase::kRestart: {
        const double v = BestSafe(in);
        if (v >= in.max_speed_mps - 1e-9) {
          if (phase_ == VelocityPhase::kRestart && in.speed_mps >= in.max_speed_mps - 0.01)
            phase_ = VelocityPhase::kCruise;
          return v;
        }
        phase_ = VelocityPhase::kBrake;
        return std::min(v, in.command_mps);
      }
      case VelocityPhase::kBrake: {
        // The way cleared before the robot stopped: restart (the Restart phase, at full speed).
        if (Safe(in, in.max_speed_mps)) {
          phase_ = VelocityPhase::kRestart;
          return in.max_speed_mps;
        }
        const double v = std::min(BestSafe(in), in.command_mps);  // never re-accelerate while braking
        if (v <= config.stop_speed_mps && in.speed_mps <= config.stop_speed_mps) phase_ = VelocityPhase::kWait;
        return v <= config.stop_speed_mps ? 0.0 : v;
      }
      case VelocityPhase::kWait:
        if (Safe(in, in.max_speed_mps)) {
          phase_ = VelocityPhase::kRestart;
          return in.max_speed_mps;
        }
        return 0.0;
    }
    return 0.0;
  }
  KeepDistanceConfig config;
  VelocityPhase phase_ = VelocityPhase::kCruise;
};

}  // namespace

Registry<VelocityModeFactory>::Entry KeepDistanceVelocityModeEntry() {
  using C = KeepDistanceConfig;
  return VelocityModeEntry<KeepDistanceMode>(
      "keep_distance", "E5 ContextCost: keep the predicted distance ≥ 1.3 m; brake → wait → restart (§3.4.1, Fig 3.26)",
      ParamTable<C>{ParamField("min_distance_m", &C::min_distance_m, "m",
                               "predicted centre-to-centre distance kept (§3.4: 1.3 m)"),
                    ParamField("horizon_s", &C::horizon_s, "s", "projection horizon"),
                    ParamField("step_s", &C::step_s, "s", "projection time step"),
                    ParamField("spread_mps", &C::spread_mps, "m/s",
                               "growth of the predicted human disc (§3.4.1 \"stopping late\")"),
                    ParamField("stop_speed_mps", &C::stop_speed_mps, "m/s", "v_stop of Fig 3.26"),
                    ParamField("candidates", &C::candidates, "", "speeds tried between 0 and the maximum")},
      CheckProjection<C>);
}

}  // namespace hrisim
