// The `projection` velocity mode (E1, §3.3.1).
#include <algorithm>
#include <cmath>

#include "execution/velocity_modes/prediction.h"

namespace hrisim {
namespace {

struct ProjectionConfig {
  double horizon_s = 5.0;  // §3.3.1: "projects its own motion and the human motion 5 s into the future"
  double step_s = 0.1;
  double clearance_m = 0.05;  // gap between bodies that counts as a collision; not in the thesis
  int candidates = 20;
};

struct ProjectionMode : VelocityMode {
  explicit ProjectionMode(ProjectionConfig c) : config(c) {}
  double SpeedLimit(const VelocityInput& in) override {
    if (!in.remaining_m || in.humans.empty()) return in.max_speed_mps;
    for (double v : Candidates(in.max_speed_mps, config.candidates))
      if (PredictedGap(in, v, config.horizon_s, config.step_s, 0.0, 0.0) > config.clearance_m) return v;
    return 0.0;
  }
  ProjectionConfig config;
};

}  // namespace

Registry<VelocityModeFactory>::Entry ProjectionVelocityModeEntry() {
  using C = ProjectionConfig;
  return VelocityModeEntry<ProjectionMode>(
      "projection", "E1: highest speed whose 5 s projection of robot and humans predicts no collision (§3.3.1)",
      ParamTable<C>{ParamField("horizon_s", &C::horizon_s, "s", "projection horizon (§3.3.1: 5 s)"),
                    ParamField("step_s", &C::step_s, "s", "projection time step"),
                    ParamField("clearance_m", &C::clearance_m, "m", "gap between bodies that counts as a collision"),
                    ParamField("candidates", &C::candidates, "", "speeds tried between 0 and the maximum")},
      CheckProjection<C>);
}

}  // namespace hrisim
