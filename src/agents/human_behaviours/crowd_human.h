// Pedestrians that react (docs/crowds.md): what the `social_force` and `orca` behaviours share. Each is
// one member of its trial's Crowd (agents/crowd.h), joined through the trial's shared objects,
// so all pedestrians of a trial step together through one neighbour grid.
#pragma once

#include <memory>

#include "agents/crowd.h"
#include "agents/human_behaviours/human_behaviour.h"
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
  AgentStatus Status() const override;
  void AppendMetrics(AgentMetrics* out) const override;
  std::string group_name() const override { return config_.group; }
  const CrowdMemberConfig& config() const { return config_; }

 private:
  CrowdMemberConfig config_;
  std::shared_ptr<Crowd> crowd_;
  int member_ = -1;
};

// The keys both crowd models read (goals, waits, the interaction range).
std::vector<Param<CrowdMemberConfig>> CrowdMemberCommonParams();
// Moussaïd et al. (2010)'s group keys (social force and power law).
std::vector<Param<CrowdMemberConfig>> GroupForceParamList();
// Parses a crowd member with `table` (the model's keys and the common ones) and checks it.
HumanBehaviourMaker PrepareCrowdHuman(const ParamTable<CrowdMemberConfig>& table, CrowdModel model,
                                      const ConfigNode& params, const AgentContext& context);

}  // namespace hrisim
