// The `static` and `optimistic` cost models: HANP's ζ_Static (Eq. 2.1), safe or optimistic (§2.5,
// §3.2.4.1). One class, two entries: they differ only in whether collision discs block.
#include <algorithm>
#include <array>
#include <utility>

#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/layer_fill.h"

namespace hrisim {
namespace {

// HANP (§2.5) with safe planning; `optimistic` lets the search through collision discs (§3.2.4.1).
class StaticModel final : public CostModel {
 public:
  StaticModel(const CostModelParams& params, bool optimistic) : params_(params), optimistic_(optimistic) {}
  std::string_view name() const override { return optimistic_ ? "optimistic" : "static"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const override {
    out->Reset(grid, false, params_.social_scale);
    if (!optimistic_) BlockCollisionDiscs(grid, humans, params_, out);
    AccumulateSocial(
        grid, humans, params_, optimistic_,
        [&, full_range_m = StaticCostRange(params_.static_costs),
         open_range_m = UnoccludedStaticCostRange(params_.static_costs)](const HumanEstimate& h) {
          // Without an occluder near, ζ_Static is 0 beyond the open range (as in context.cpp).
          const bool occluders = OccludingNear(grid, h.position_m, params_.static_costs.hidden.range_m);
          auto zeta = [&, occluders](Vec2 p) { return StaticSocialCost(h, p, grid, params_.static_costs, occluders); };
          return std::pair{zeta, occluders ? full_range_m : open_range_m};
        },
        out);
  }

 private:
  CostModelParams params_;
  bool optimistic_;
};

}  // namespace

Registry<CostModelFactory>::Entry StaticCostModelEntry() {
  return CostModelEntry<StaticModel, /*optimistic=*/false>(
      "static", "HANP, safe planning: human collision discs blocked, σ = ζ_Static (§2.5, Eq. 2.1)",
      StaticCostModelParamTable());
}

Registry<CostModelFactory>::Entry OptimisticCostModelEntry() {
  return CostModelEntry<StaticModel, /*optimistic=*/true>(
      "optimistic", "σ = ζ_Static, collision discs allowed at human_cell_cost (§3.2.4.1)", StaticCostModelParamTable());
}

}  // namespace hrisim
