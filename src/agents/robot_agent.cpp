#include "agents/robot_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace hrisim {
namespace {

double Toward(double current, double target, double max_delta) {
  return current + std::clamp(target - current, -max_delta, max_delta);
}

}  // namespace

RobotLimits ParseRobotLimits(const ConfigNode& params, RobotLimits d) {
  params.CheckKeys({"max_speed_mps", "max_accel_mps2", "max_turn_rate_radps", "max_turn_accel_radps2"});
  RobotLimits l;
  l.max_speed_mps = params.GetDouble("max_speed_mps", d.max_speed_mps);
  l.max_accel_mps2 = params.GetDouble("max_accel_mps2", d.max_accel_mps2);
  l.max_turn_rate_radps = params.GetDouble("max_turn_rate_radps", d.max_turn_rate_radps);
  l.max_turn_accel_radps2 = params.GetDouble("max_turn_accel_radps2", d.max_turn_accel_radps2);
  if (l.max_speed_mps <= 0 || l.max_accel_mps2 <= 0 || l.max_turn_rate_radps <= 0 || l.max_turn_accel_radps2 <= 0)
    params.Fail("speed and acceleration limits must be positive");
  return l;
}

RobotAgent::RobotAgent(const AgentHandle& handle, RobotLimits limits, double control_period_s,
                       std::unique_ptr<RobotController> controller)
    : handle_(handle), limits_(limits), control_period_s_(control_period_s), controller_(std::move(controller)) {}

void RobotAgent::Reset(Rng& rng) {
  target_ = {};
  current_ = {};
  controller_->Reset(rng);
}

void RobotAgent::Control(const Perception& perception) {
  const BaseCommand c = controller_->Compute(perception);
  // A NaN would pass the clamps below and reach MuJoCo, which resets it with a "bad ctrl"
  // warning every step until the timeout: the trial ends as `error` with the cause instead
  // (docs/architecture.md#trial-outcomes).
  if (!std::isfinite(c.v_mps) || !std::isfinite(c.omega_radps))
    throw std::runtime_error(
        fmt::format("its controller's command is not finite (v {} m/s, omega {} rad/s)", c.v_mps, c.omega_radps));
  target_.v_mps =
      std::clamp(c.v_mps, 0.0, limits_.max_speed_mps);  // no backward motion (§3.3.1: the B21 has no sideways or
                                                        // backward motion; docs/models.md#path-follower)
  target_.omega_radps = std::clamp(c.omega_radps, -limits_.max_turn_rate_radps, limits_.max_turn_rate_radps);
}

void RobotAgent::Actuate(mjData* d, double t_s, double dt_s) {
  current_.v_mps = Toward(current_.v_mps, target_.v_mps, limits_.max_accel_mps2 * dt_s);
  current_.omega_radps = Toward(current_.omega_radps, target_.omega_radps, limits_.max_turn_accel_radps2 * dt_s);
  CommandBaseVelocity(handle_, d, current_.v_mps, current_.omega_radps);
  controller_->Actuate(d, t_s, dt_s);
}

}  // namespace hrisim
