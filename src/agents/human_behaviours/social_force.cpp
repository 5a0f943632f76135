// The `social_force` human behaviour: one member of its trial's crowd (agents/crowd.h, docs/crowds.md).
#include "agents/human_behaviours/crowd_human.h"

namespace hrisim {
namespace {

using C = CrowdMemberConfig;

std::vector<Param<C>> SocialForceParamList() {
  std::vector<Param<C>> p = CrowdMemberCommonParams();
  auto sf = [&](const char* name, double SocialForceParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.sf.*m; }, unit, d));
  };
  sf("relaxation_s", &SocialForceParams::relaxation_s, "s", "τ (Helbing & Molnár 1995: 0.5)");
  sf("ped_strength_m2ps2", &SocialForceParams::ped_strength_m2ps2, "m²/s²", "V⁰_αβ (2.1)");
  sf("ped_range_m", &SocialForceParams::ped_range_m, "m", "σ (0.3)");
  sf("ellipse_step_s", &SocialForceParams::step_s, "s", "Δt of the elliptical potential (0.4 s, one step)");
  sf("wall_strength_m2ps2", &SocialForceParams::wall_strength_m2ps2, "m²/s²", "U⁰_αB (10)");
  sf("wall_range_m", &SocialForceParams::wall_range_m, "m", "R (0.2)");
  sf("fov_deg", &SocialForceParams::fov_deg, "deg", "field of view 2φ (200)");
  sf("out_of_view_weight", &SocialForceParams::out_of_view_weight, "", "c, weight behind (0.5)");
  p.push_back(ParamAt<C>(
      "from_body_surface", [](C& c) -> bool& { return c.sf.from_body_surface; }, "",
      "V(b) at the bodies' gap (Helbing et al. 2000's form) instead of centre to centre (Helbing & Molnár 1995, "
      "default)"));
  auto g = [&](const char* name, double GroupForceParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.group_forces.*m; }, unit, d));
  };
  g("group_gaze", &GroupForceParams::gaze_strength, "1/s", "β1 (Moussaïd et al. 2010: 4)");
  g("group_coherence", &GroupForceParams::coherence_strength, "m/s²", "β2 (3)");
  g("group_repulsion", &GroupForceParams::repulsion_strength, "m/s²", "β3 (1)");
  g("group_vision_deg", &GroupForceParams::vision_half_angle_deg, "deg", "head turn limit φ (90)");
  g("group_repulsion_gap_m", &GroupForceParams::repulsion_gap_m, "m", "members closer than bodies + this repel");
  return p;
}

}  // namespace

Registry<HumanBehaviourFactory>::Entry SocialForceHumanEntry() {
  const ParamTable<C> table(SocialForceParamList());
  return {"social_force",
          "Helbing & Molnár (1995) social forces, groups (Moussaïd et al. 2010), HuNavSim reactions (docs/crowds.md)",
          table.Describe(), [table](const ConfigNode& params, const AgentContext& context) {
            return PrepareCrowdHuman(table, CrowdModel::kSocialForce, params, context);
          }};
}

}  // namespace hrisim
