// The `orca` human behaviour: one member of its trial's crowd (agents/crowd.h, docs/crowds.md).
#include "agents/human_behaviours/crowd_human.h"

namespace hrisim {
namespace {

using C = CrowdMemberConfig;

std::vector<Param<C>> OrcaParamsList() {
  std::vector<Param<C>> p = CrowdMemberCommonParams();
  p.push_back(ParamAt<C>(
      "neighbor_dist_m", [](C& c) -> double& { return c.orca.neighbor_dist_m; }, "m",
      "neighbours considered within (CrowdNav: 10)"));
  p.push_back(ParamAt<C>(
      "max_neighbors", [](C& c) -> int& { return c.orca.max_neighbors; }, "", "at most this many, nearest first (10)"));
  p.push_back(ParamAt<C>(
      "time_horizon_s", [](C& c) -> double& { return c.orca.time_horizon_s; }, "s", "τ against agents (5)"));
  p.push_back(ParamAt<C>(
      "time_horizon_obst_s", [](C& c) -> double& { return c.orca.time_horizon_obst_s; }, "s",
      "τ against walls (FusionCrowd: 0.15)"));
  p.push_back(ParamAt<C>(
      "perturbation_mps", [](C& c) -> double& { return c.orca.perturbation_mps; }, "m/s",
      "random preferred-velocity perturbation per step, breaks symmetric equilibria (RVO2's examples: 1e-4)"));
  p.push_back(ParamAt<C>(
      "safety_space_m", [](C& c) -> double& { return c.orca.safety_space_m; }, "m", "added to the radii (0)"));
  p.push_back(ParamAt<C>(
      "robot_clearance_m", [](C& c) -> double& { return c.orca.robot_clearance_m; }, "m",
      "added to the radii against a robot, seen through the perception (CrowdNav's radius + 0.01)"));
  return p;
}

}  // namespace

Registry<HumanBehaviourFactory>::Entry OrcaHumanEntry() {
  const ParamTable<C> table(OrcaParamsList());
  return {"orca", "ORCA (van den Berg et al. 2011), the robot not reciprocating, HuNavSim reactions (docs/crowds.md)",
          table.Describe(), [table](const ConfigNode& params, const AgentContext& context) {
            return PrepareCrowdHuman(table, CrowdModel::kOrca, params, context);
          }};
}

}  // namespace hrisim
