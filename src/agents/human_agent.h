// A human: a behaviour decides where the kinematic body is at every physics step, so a
// scripted human follows its script exactly and the robot cannot push it off (docs/models.md#human-body).
#pragma once

#include <optional>

#include "agents/agent.h"

namespace hrisim {

class HumanBehaviour {
 public:
  virtual ~HumanBehaviour() = default;
  virtual void Reset(Rng& /*rng*/) {}
  // Once, before Reset: the trial's shared objects (agents/crowd.h joins its crowd here).
  virtual void Join(SharedObjects& /*trial*/) {}
  // At the control rate; reactive behaviours read the others here.
  virtual void Observe(const Perception& /*perception*/) {}
  // Every physics step, with non-decreasing t_s.
  virtual Pose2 PoseAt(double t_s, double dt_s) = 0;
  virtual bool has_goal() const = 0;
  virtual bool done() const = 0;
  virtual void AppendMetrics(std::vector<std::pair<std::string, double>>* /*out*/) const {}
  virtual const char* state() const { return ""; }
  // Where the behaviour ends up, when known (crossing metrics).
  virtual std::optional<Vec2> destination() const { return std::nullopt; }
};

class HumanAgent : public Agent {
 public:
  HumanAgent(const AgentHandle& handle, double control_period_s, std::unique_ptr<HumanBehaviour> behaviour);
  void Reset(Rng& rng) override { behaviour_->Reset(rng); }
  void Join(SharedObjects& trial) override { behaviour_->Join(trial); }
  void Control(const Perception& perception) override { behaviour_->Observe(perception); }
  void Actuate(mjData* d, double t_s, double dt_s) override;
  double control_period_s() const override { return control_period_s_; }
  bool has_goal() const override { return behaviour_->has_goal(); }
  bool done() const override { return behaviour_->done(); }
  void AppendMetrics(std::vector<std::pair<std::string, double>>* out) const override {
    behaviour_->AppendMetrics(out);
  }
  const char* state() const override { return behaviour_->state(); }
  std::optional<Vec2> destination() const override { return behaviour_->destination(); }

 private:
  AgentHandle handle_;
  double control_period_s_;
  std::unique_ptr<HumanBehaviour> behaviour_;
};

}  // namespace hrisim
