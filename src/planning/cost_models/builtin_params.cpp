#include "planning/cost_models/builtin_params.h"

namespace hrisim {

ParamTable<CostModelParams> StaticCostModelParamTable() {
  using P = CostModelParams;
  return {
      ParamField("social_scale", &P::social_scale, "",
                 "σ = social_scale · max_j f_j; σ's range against ω_δ (Eq. 2.3; docs/models.md#cost-models)"),
      ParamField("human_cell_cost", &P::human_cell_cost, "",
                 "optimistic: f inside a human's collision disc (\"high social costs\", §3.2.4.1)"),
      ParamAt<P>(
          "safety_cutoff_m", [](P& c) -> double& { return c.static_costs.safety.cutoff_m; }, "m",
          "safety: R, zero beyond (HANP's safety radius, §2.5; docs/models.md#safety)"),
      ParamAt<P>(
          "safety_knee_m", [](P& c) -> double& { return c.static_costs.safety.knee_m; }, "m",
          "safety: k of the bell [cos(πd/2R)·k/(k+d)]³"),
      ParamDegrees<P>(
          "visibility_fov_half_angle_deg", [](P& c) -> double& { return c.static_costs.visibility.fov_half_angle_rad; },
          "visibility: half field of view without cost (HANP: ±45°)"),
      ParamAt<P>(
          "visibility_back_gain_per_rad", [](P& c) -> double& { return c.static_costs.visibility.back_gain_per_rad; },
          "1/rad", "visibility: growth of the cost towards the person's back"),
      ParamAt<P>(
          "visibility_cutoff_m", [](P& c) -> double& { return c.static_costs.visibility.cutoff_m; }, "m",
          "visibility: zero beyond"),
      ParamAt<P>(
          "visibility_weight", [](P& c) -> double& { return c.static_costs.visibility_weight; }, "",
          "visibility's peak relative to safety's (HANP: 158 / 2370)"),
      ParamAt<P>(
          "hidden_weight", [](P& c) -> double& { return c.static_costs.hidden_weight; }, "",
          "hidden zones' peak relative to safety's (HANP: 1000 / 2370)"),
      ParamAt<P>(
          "zero_below", [](P& c) -> double& { return c.static_costs.zero_below; }, "",
          "ζ below this counts as 0 (HANP ignores values below 10 / 2370)"),
      ParamAt<P>(
          "hidden_range_m", [](P& c) -> double& { return c.static_costs.hidden.range_m; }, "m",
          "hidden zones: range around the human (§2.5)"),
  };
}

}  // namespace hrisim
