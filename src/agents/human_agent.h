// A human: a behaviour decides where the kinematic body is at every physics step, so a
// scripted human follows its script exactly and the robot cannot push it off (docs/models.md#human-body).
#pragma once

#include "agents/agent.h"
#include "agents/human_behaviours/human_behaviour.h"

namespace hrisim {

class HumanAgent : public Agent {
 public:
  HumanAgent(const AgentHandle& handle, double control_period_s, std::unique_ptr<HumanBehaviour> behaviour);
  void Reset(Rng& rng) override { behaviour_->Reset(rng); }
  void Join(SharedObjects& trial) override { behaviour_->Join(trial); }
  void Control(const Perception& perception) override { behaviour_->Observe(perception); }
  void Actuate(mjData* d, double t_s, double dt_s) override;
  double control_period_s() const override { return control_period_s_; }
  AgentStatus Status() const override { return behaviour_->Status(); }
  void AppendMetrics(AgentMetrics* out) const override { behaviour_->AppendMetrics(out); }
  std::string group_name() const override { return behaviour_->group_name(); }

 private:
  AgentHandle handle_;
  double control_period_s_;
  std::unique_ptr<HumanBehaviour> behaviour_;
};

}  // namespace hrisim
