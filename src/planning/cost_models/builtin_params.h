// The parameters the built-in cost models share (§2.5, §3.2.4.2, §3.3.3), their table, and the
// entry every built-in model is registered with. A model of one's own may extend the table.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/params.h"
#include "common/registry.h"
#include "planning/cost_models/cost_model.h"
#include "planning/social_costs.h"

namespace hrisim {

struct CostModelParams {
  // σ = social_scale · max_j f_j with f_j ∈ [0, 1] (ζ_Static weighs its functions relative to
  // the safety peak, StaticCostParams). Eq. 2.3 weighs σ against path length with
  // ω_δ/ω_σ = 10 (§2.5), and "the value of ω_δ and ω_σ depends on the ranges of the functions f_j
  // and δ": HANP measures δ in grid cells and f_j in its own units (safety peak 2370), so one
  // cell of path costs as much as 10 units of f. Our planner charges ω_δ = 10 per metre, 1.5 per
  // 15-cm cell (PlannerConfig), so HANP's γ is ours with σ = 1.5 · f_HANP / 10:
  // social_scale = 2370 · 0.15 ≈ 355. (The earlier 3 made safety and visibility 100× weaker
  // than HANP's relative to path length and, with their wider and flatter shapes, let a path
  // behind E1's interferer win while the robot was still beside it.)
  double social_scale = 355.0;
  // A human blocks (safe) or costs human_cell_cost (optimistic) where the robot's centre would be
  // within human.radius_m + robot_radius_m of the human's centre.
  double robot_radius_m = kB21Radius_m;
  double human_cell_cost = 1.0;   // optimistic: f inside that disc, the maximum ("high social costs", §3.2.4.1)
  StaticCostParams static_costs;  // ζ_Static: safety, visibility, hidden zones (Eq. 2.1)
  PredictiveParams predictive;    // §3.2.4.2
  ContextParams context;          // §3.3.3
};

ParamTable<CostModelParams> StaticCostModelParamTable();

// A built-in entry: the model's parameter table parses its map, the maker copies the result into
// Model(params, kArgs...).
template <typename Model, auto... kArgs>
Registry<CostModelFactory>::Entry CostModelEntry(std::string name, std::string description,
                                                 ParamTable<CostModelParams> table) {
  std::vector<ParamInfo> info = table.Describe();
  return {std::move(name), std::move(description), std::move(info),
          [table](const ConfigNode& node, const CostModelContext& context) -> CostModelMaker {
            CostModelParams params;
            params.robot_radius_m = context.robot_radius_m;
            table.Parse(node, &params);
            if (params.social_scale < 0 || params.human_cell_cost < 0)
              node.Fail("social_scale and human_cell_cost must be >= 0");
            return [params] { return std::make_unique<Model>(params, kArgs...); };
          }};
}

}  // namespace hrisim
