// A robot: a controller proposes (v, omega) at the control rate; the agent enforces the speed
// and acceleration limits every physics step and writes the servo targets.
#pragma once

#include "agents/agent.h"
#include "agents/robot_controllers/robot_controller.h"

namespace hrisim {

struct RobotLimits {
  double max_speed_mps =
      kDefaultMaxSpeed_mps;  // §3.3.1: 0.2 m/s in E1 (also E2); §4.3: 0.5 m/s, used in E3/E4 (docs/models.md#b21)
  double max_accel_mps2 = kDefaultMaxAccel_mps2;  // not in the thesis; a B21-like gentle ramp
  double max_turn_rate_radps = 1.0;               // not in the thesis; about 57 deg/s
  double max_turn_accel_radps2 = 2.0;             // not in the thesis
};

RobotLimits ParseRobotLimits(const ConfigNode& params, RobotLimits defaults = {});

class RobotAgent : public Agent {
 public:
  RobotAgent(const AgentHandle& handle, RobotLimits limits, double control_period_s,
             std::unique_ptr<RobotController> controller);
  void Reset(Rng& rng) override;
  void Join(SharedObjects& trial) override { controller_->Join(trial); }
  void Begin(const TrialInfo& trial) override { controller_->Begin(trial); }
  void End(std::string_view outcome) override { controller_->End(outcome); }
  void Control(const Perception& perception) override;
  void Actuate(mjData* d, double t_s, double dt_s) override;
  double control_period_s() const override { return control_period_s_; }
  AgentStatus Status() const override { return controller_->Status(); }
  void AppendMetrics(AgentMetrics* out) const override { controller_->AppendMetrics(out); }

 private:
  AgentHandle handle_;
  RobotLimits limits_;
  double control_period_s_;
  std::unique_ptr<RobotController> controller_;
  BaseCommand target_;
  BaseCommand current_;
};

}  // namespace hrisim
