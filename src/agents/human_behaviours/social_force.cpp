// The `social_force` human behaviour: one member of its trial's crowd (agents/crowd.h, docs/crowds.md).
#include "agents/human_behaviours/crowd_human.h"

namespace hrisim {
namespace {

using C = CrowdMemberConfig;

std::vector<Param<C>> SocialForceParamList() {
  std::vector<Param<C>> p = CrowdMemberCommonParams();
  p.push_back(ParamComponent<C>("force_model", "helbing2000",
                                "helbing2000 (Helbing, Farkas & Vicsek 2000: bodies, body force, friction) or "
                                "helbing_molnar1995 (point pedestrians, elliptical potential)"));
  p.push_back(ParamAt<C>(
      "relaxation_s", [](C& c) -> double& { return c.sf.relaxation_s; }, "s", "τ (both papers: 0.5)"));
  auto body = [&](const char* name, double BodyForceParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.sf.body.*m; }, unit, d));
  };
  body("mass_kg", &BodyForceParams::mass_kg, "kg", "helbing2000: m (Helbing, Farkas & Vicsek 2000: 80)");
  body("strength_N", &BodyForceParams::strength_N, "N", "helbing2000: A (2000)");
  body("range_m", &BodyForceParams::range_m, "m", "helbing2000: B (0.08)");
  body("body_stiffness_kgps2", &BodyForceParams::stiffness_kgps2, "kg/s²", "helbing2000: k (1.2e5)");
  body("friction_kgpmps", &BodyForceParams::friction_kgpmps, "kg/(m s)", "helbing2000: κ (2.4e5)");
  auto sf = [&](const char* name, double SocialForceParams::*m, const char* unit, const char* d) {
    p.push_back(ParamAt<C>(
        name, [m](C& c) -> double& { return c.sf.*m; }, unit, d));
  };
  sf("ped_strength_m2ps2", &SocialForceParams::ped_strength_m2ps2, "m²/s²",
     "helbing_molnar1995: V⁰_αβ (Helbing & Molnár 1995: 2.1)");
  sf("ped_range_m", &SocialForceParams::ped_range_m, "m", "helbing_molnar1995: σ (0.3)");
  sf("ellipse_step_s", &SocialForceParams::step_s, "s", "helbing_molnar1995: Δt of the elliptical potential (0.4 s)");
  sf("wall_strength_m2ps2", &SocialForceParams::wall_strength_m2ps2, "m²/s²", "helbing_molnar1995: U⁰_αB (10)");
  sf("wall_range_m", &SocialForceParams::wall_range_m, "m", "helbing_molnar1995: R (0.2)");
  sf("fov_deg", &SocialForceParams::fov_deg, "deg", "helbing_molnar1995: field of view 2φ (200)");
  sf("out_of_view_weight", &SocialForceParams::out_of_view_weight, "", "helbing_molnar1995: c, weight behind (0.5)");
  p.push_back(ParamAt<C>(
      "from_body_surface", [](C& c) -> bool& { return c.sf.from_body_surface; }, "",
      "helbing_molnar1995 (given alone, selects it): V(b) at the bodies' gap instead of centre to centre, a "
      "variant of neither paper"));
  for (Param<C>& g : GroupForceParamList()) p.push_back(std::move(g));
  return p;
}

}  // namespace

Registry<HumanBehaviourFactory>::Entry SocialForceHumanEntry() {
  const ParamTable<C> table(SocialForceParamList());
  return {"social_force",
          "social forces (Helbing, Farkas & Vicsek 2000; or Helbing & Molnár 1995), groups (Moussaïd et al. 2010), "
          "HuNavSim reactions (docs/crowds.md)",
          table.Describe(), [table](const ConfigNode& params, const AgentContext& context) {
            return PrepareCrowdHuman(table, CrowdModel::kSocialForce, params, context);
          }};
}

}  // namespace hrisim
