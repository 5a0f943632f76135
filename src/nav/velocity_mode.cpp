#include "nav/velocity_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "nav/path.h"

namespace hrisim {
namespace {

// Smallest predicted centre-to-centre distance minus the humans' radii and the robot's radius
// (i.e. the predicted gap between bodies) over the horizon, for a robot heading for v_target.
// `spread_mps` inflates each human's predicted disc by spread·t (prediction uncertainty).
double PredictedGap(const VelocityInput& in, double v_target, double horizon_s, double step_s, double spread_mps,
                    double spread0_m) {
  double gap = std::numeric_limits<double>::infinity();
  for (double t = 0.0; t <= horizon_s + 1e-9; t += step_s) {
    const Vec2 r = ProjectAlongPath(*in.remaining_m, in.speed_mps, v_target, in.max_accel_mps2, t);
    for (const HumanEstimate& h : in.humans) {
      const Vec2 p = h.position_m + t * h.velocity_mps;
      gap = std::min(gap, (r - p).norm() - in.robot_radius_m - h.radius_m - spread0_m - spread_mps * t);
    }
  }
  return gap;
}

// Candidate speeds, fastest first.
std::vector<double> Candidates(double max_speed, int count) {
  std::vector<double> v;
  for (int k = count; k >= 0; --k) v.push_back(max_speed * k / count);
  return v;
}

struct NoneConfig {};
struct NoneMode : VelocityMode {
  explicit NoneMode(NoneConfig) {}
  double SpeedLimit(const VelocityInput& in) override { return in.max_speed_mps; }
};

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

const char* VelocityPhaseName(VelocityPhase p) {
  switch (p) {
    case VelocityPhase::kCruise:
      return "cruise";
    case VelocityPhase::kBrake:
      return "brake";
    case VelocityPhase::kWait:
      return "wait";
    case VelocityPhase::kRestart:
      return "restart";
  }
  return "?";
}

Vec2 ProjectAlongPath(const std::vector<Vec2>& path, double v0, double v1, double a, double t) {
  // Distance covered with speed moving linearly from v0 to v1 at rate a, then constant.
  const double ramp_s = a > 0 ? std::abs(v1 - v0) / a : 0.0;
  double s;
  if (t <= ramp_s) {
    const double v_t = v0 + (v1 > v0 ? a : -a) * t;
    s = 0.5 * (v0 + v_t) * t;
  } else {
    s = 0.5 * (v0 + v1) * ramp_s + v1 * (t - ramp_s);
  }
  return PointAtArcLength(path, s);
}

namespace {

// Checks shared by the projecting modes.
template <typename Config>
void CheckProjection(const ConfigNode& node, const Config& c) {
  if (c.horizon_s <= 0 || c.step_s <= 0 || c.candidates < 1)
    node.Fail("horizon_s, step_s and candidates must be positive");
}

template <typename Mode, typename Config>
Registry<VelocityModeFactory>::Entry Entry(std::string name, std::string description, ParamTable<Config> table,
                                           void (*check)(const ConfigNode&, const Config&) = nullptr) {
  std::vector<ParamInfo> info = table.Describe();
  return {std::move(name), std::move(description), std::move(info),
          [table, check](const ConfigNode& node) -> VelocityModeMaker {
            Config c;
            table.Parse(node, &c);
            if (check) check(node, c);
            return [c] { return std::make_unique<Mode>(c); };
          }};
}

Registry<VelocityModeFactory>* MakeBuiltInVelocityModes() {
  auto* r = new Registry<VelocityModeFactory>("velocity mode");
  r->Add(Entry<NoneMode>("none", "always the maximum speed", ParamTable<NoneConfig>{}));
  {
    using C = ProjectionConfig;
    r->Add(Entry<ProjectionMode>(
        "projection", "E1: highest speed whose 5 s projection of robot and humans predicts no collision (§3.3.1)",
        ParamTable<C>{ParamField("horizon_s", &C::horizon_s, "s", "projection horizon (§3.3.1: 5 s)"),
                      ParamField("step_s", &C::step_s, "s", "projection time step"),
                      ParamField("clearance_m", &C::clearance_m, "m", "gap between bodies that counts as a collision"),
                      ParamField("candidates", &C::candidates, "", "speeds tried between 0 and the maximum")},
        CheckProjection<C>));
  }
  {
    using C = StopInFrontConfig;
    r->Add(Entry<StopInFrontMode>(
        "stop_in_front", "E5 Static: full speed, no forward motion while a human is within 1 m in front (§3.4)",
        ParamTable<C>{ParamField("stop_distance_m", &C::stop_distance_m, "m", "centre-to-centre distance (§3.4: 1 m)"),
                      ParamDegrees<C>(
                          "front_half_angle_deg", [](C& c) -> double& { return c.front_half_angle_rad; },
                          "\"in front\": within this angle of the heading")}));
  }
  {
    using C = KeepDistanceConfig;
    r->Add(Entry<KeepDistanceMode>(
        "keep_distance",
        "E5 ContextCost: keep the predicted distance ≥ 1.3 m; brake → wait → restart (§3.4.1, Fig 3.26)",
        ParamTable<C>{ParamField("min_distance_m", &C::min_distance_m, "m",
                                 "predicted centre-to-centre distance kept (§3.4: 1.3 m)"),
                      ParamField("horizon_s", &C::horizon_s, "s", "projection horizon"),
                      ParamField("step_s", &C::step_s, "s", "projection time step"),
                      ParamField("spread_mps", &C::spread_mps, "m/s",
                                 "growth of the predicted human disc (§3.4.1 \"stopping late\")"),
                      ParamField("stop_speed_mps", &C::stop_speed_mps, "m/s", "v_stop of Fig 3.26"),
                      ParamField("candidates", &C::candidates, "", "speeds tried between 0 and the maximum")},
        CheckProjection<C>));
  }
  return r;
}

}  // namespace

Registry<VelocityModeFactory>& VelocityModes() {
  static Registry<VelocityModeFactory>* registry = MakeBuiltInVelocityModes();  // never destroyed: used until exit
  return *registry;
}

VelocityModeMaker PrepareVelocityMode(const ConfigNode& node) { return PrepareComponent(VelocityModes(), node); }

}  // namespace hrisim
