// Pedestrians that react (docs/crowds.md): the `social_force` and `orca` behaviours. Each is
// one member of its trial's Crowd (agents/crowd.h), joined through the trial's shared objects,
// so all pedestrians of a trial step together through one neighbour grid.
#pragma once

#include <memory>

#include "agents/crowd.h"
#include "agents/human_agent.h"
#include "common/params.h"
#include "common/registry.h"

namespace hrisim {

class CrowdHuman : public HumanBehaviour {
 public:
  explicit CrowdHuman(CrowdMemberConfig config) : config_(std::move(config)) {}
  void Join(SharedObjects& trial) override;
  void Reset(Rng& rng) override;
  void Observe(const Perception& perception) override;
  Pose2 PoseAt(double t_s, double dt_s) override;
  bool has_goal() const override { return !config_.cycle && !config_.goals_m.empty(); }
  bool done() const override { return crowd_ && crowd_->done(member_); }
  const char* state() const override { return crowd_ ? crowd_->state(member_) : ""; }
  void AppendMetrics(std::vector<std::pair<std::string, double>>* out) const override;
  std::optional<Vec2> destination() const override;

 private:
  CrowdMemberConfig config_;
  std::shared_ptr<Crowd> crowd_;
  int member_ = -1;
};

const ParamTable<CrowdMemberConfig>& SocialForceParamTable();
const ParamTable<CrowdMemberConfig>& OrcaParamTable();
std::function<std::unique_ptr<HumanBehaviour>()> PrepareSocialForceHuman(const ConfigNode& params,
                                                                         const AgentContext& context);
std::function<std::unique_ptr<HumanBehaviour>()> PrepareOrcaHuman(const ConfigNode& params,
                                                                  const AgentContext& context);

}  // namespace hrisim
