// The `stop_in_front` velocity mode (E5 Static, §3.4).
#include <algorithm>
#include <cmath>

#include "execution/velocity_modes/prediction.h"

namespace hrisim {
namespace {

struct StopInFrontConfig {
  double stop_distance_m = 1.0;           // §3.4: no forward motion while a human is within 1 m in front
  double front_half_angle_rad = kPi / 2;  // "in front": within ±90° of the heading
};

struct StopInFrontMode : VelocityMode {
  explicit StopInFrontMode(StopInFrontConfig c) : config(c) {}
  double SpeedLimit(const VelocityInput& in) override {
    const Vec2 heading = Heading(in.pose.yaw_rad);
    for (const HumanEstimate& h : in.humans) {
      const Vec2 d = h.position_m - in.pose.position();
      const double dist = d.norm();
      if (dist < config.stop_distance_m && dist > 0 &&
          std::acos(std::clamp(heading.dot(d) / dist, -1.0, 1.0)) < config.front_half_angle_rad) {
        waiting_ = true;
        return 0.0;
      }
    }
    waiting_ = false;
    return in.max_speed_mps;
  }
  VelocityPhase phase() const override { return waiting_ ? VelocityPhase::kWait : VelocityPhase::kCruise; }
  StopInFrontConfig config;
  bool waiting_ = false;
};

}  // namespace

Registry<VelocityModeFactory>::Entry StopInFrontVelocityModeEntry() {
  using C = StopInFrontConfig;
  return VelocityModeEntry<StopInFrontMode>(
      "stop_in_front", "E5 Static: full speed, no forward motion while a human is within 1 m in front (§3.4)",
      ParamTable<C>{ParamField("stop_distance_m", &C::stop_distance_m, "m", "centre-to-centre distance (§3.4: 1 m)"),
                    ParamDegrees<C>(
                        "front_half_angle_deg", [](C& c) -> double& { return c.front_half_angle_rad; },
                        "\"in front\": within this angle of the heading")});
}

}  // namespace hrisim
