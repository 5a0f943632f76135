// The `power_law` human behaviour: one member of its trial's crowd (agents/crowd.h,
// docs/crowds.md#power-law), moved by the anticipatory power law of Karamouzas, Skinner & Guy
// (2014, Phys. Rev. Lett. 113, 238701).
#include "agents/human_behaviours/crowd_human.h"

namespace hrisim {
namespace {

using C = CrowdMemberConfig;

std::vector<Param<C>> PowerLawParamList() {
  std::vector<Param<C>> p = CrowdMemberCommonParams();
  auto pl = [&](const char* name, double PowerLawParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.power_law.*m; }, unit, d));
  };
  pl("k_m2", &PowerLawParams::k_m2, "m²", "k of E(τ) = k τ⁻ᵐ e^{−τ/τ₀} (Karamouzas et al. 2014: 1.5)");
  pl("tau0_s", &PowerLawParams::tau0_s, "s", "τ₀, the interaction time horizon (3)");
  pl("exponent", &PowerLawParams::exponent, "", "m, the power of τ (2)");
  pl("relaxation_s", &PowerLawParams::relaxation_s, "s", "ξ of the driving force (v_pref − v)/ξ (0.54)");
  pl("neighbor_dist_m", &PowerLawParams::neighbor_dist_m, "m",
     "people, robots and walls farther are ignored (the authors' code: 10; walls at most 6)");
  pl("max_accel_mps2", &PowerLawParams::max_accel_mps2, "m/s²", "the total force per unit mass is capped (20)");
  for (Param<C>& g : GroupForceParamList()) p.push_back(std::move(g));
  return p;
}

}  // namespace

Registry<HumanBehaviourFactory>::Entry PowerLawHumanEntry() {
  const ParamTable<C> table(PowerLawParamList());
  return {"power_law",
          "Karamouzas et al. (2014) anticipatory power law in the time to collision, groups (Moussaïd et al. 2010), "
          "HuNavSim reactions (docs/crowds.md)",
          table.Describe(), [table](const ConfigNode& params, const AgentContext& context) {
            return PrepareCrowdHuman(table, CrowdModel::kPowerLaw, params, context);
          }};
}

}  // namespace hrisim
