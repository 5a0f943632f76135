// The `optimistic_predictive` cost model (§3.2.4.2, Fig 3.7).
#include <algorithm>
#include <array>
#include <utility>

#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/layer_fill.h"

namespace hrisim {
namespace {

// §3.2.4.2: the predictive shape replaces safety and visibility (Fig 3.7 reverses "higher
// behind" for a moving human); hidden zones still apply.
class OptimisticPredictiveModel final : public CostModel {
 public:
  explicit OptimisticPredictiveModel(const CostModelParams& params) : params_(params) {}
  std::string_view name() const override { return "optimistic_predictive"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const override {
    out->Reset(grid, false, params_.social_scale);
    AccumulateSocial(
        grid, humans, params_, true,
        [&](const HumanEstimate& h) {
          auto zeta = [&](Vec2 p) {
            return std::max(
                params_.predictive.weight * PredictiveCost(h, p, params_.predictive),
                params_.static_costs.hidden_weight * HiddenZoneCost(h, p, grid, params_.static_costs.hidden));
          };
          return std::pair{zeta,
                           std::max(PredictiveCostRange(h, params_.predictive), params_.static_costs.hidden.range_m)};
        },
        out);
  }

 private:
  CostModelParams params_;
};

ParamTable<CostModelParams> PredictiveParamTable() {
  std::vector<Param<CostModelParams>> p = StaticCostModelParamTable().params();
  p.push_back(ParamAt<CostModelParams>(
      "predictive_sigma_m", [](CostModelParams& c) -> double& { return c.predictive.sigma_m; }, "m",
      "lateral σ and the short half along the motion (§3.2.4.2, Fig 3.7)"));
  p.push_back(ParamAt<CostModelParams>(
      "predictive_lookahead_s", [](CostModelParams& c) -> double& { return c.predictive.lookahead_s; }, "s",
      "moving human: long half σ = sigma + speed · lookahead"));
  p.push_back(ParamAt<CostModelParams>(
      "predictive_max_sigma_m", [](CostModelParams& c) -> double& { return c.predictive.max_sigma_m; }, "m",
      "cap of the long half σ"));
  p.push_back(ParamAt<CostModelParams>(
      "predictive_weight", [](CostModelParams& c) -> double& { return c.predictive.weight; }, "",
      "peak of the predictive shape relative to social_scale (docs/models.md#predictive)"));
  p.push_back(ParamAt<CostModelParams>(
      "predictive_standing_back_sigma_m",
      [](CostModelParams& c) -> double& { return c.predictive.standing_back_sigma_m; }, "m",
      "standing human: σ of the long half behind"));
  return p;
}

}  // namespace

Registry<CostModelFactory>::Entry OptimisticPredictiveCostModelEntry() {
  return CostModelEntry<OptimisticPredictiveModel>("optimistic_predictive",
                                                   "optimistic, σ = max(predictive, hidden zones) (§3.2.4.2, Fig 3.7)",
                                                   PredictiveParamTable());
}

}  // namespace hrisim
