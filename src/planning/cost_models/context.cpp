// The `context` cost model: ContextCost (§3.3.3).
#include <algorithm>
#include <array>
#include <utility>

#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/layer_fill.h"

namespace hrisim {
namespace {

// ContextCost (§3.3.3): ζ'(H, w_i, w_{i−1}) = ζ_Static(H, w_i) · φ(H, w_i, w_{i−1}), evaluated for
// each of the 16 directions a cell can be entered from, then max over humans. Optimistic with no
// extra cost inside collision discs: the thesis' robot planned straight through the crossing
// point even while the human stood on it (§3.4.3, Fig 3.29b); velocity adaptation keeps it safe.
class ContextModel final : public CostModel {
 public:
  explicit ContextModel(const CostModelParams& params) : params_(params) {}
  std::string_view name() const override { return "context"; }
  Neighborhood neighborhood() const override { return Neighborhood::kForwardSixteen; }
  bool directional() const override { return true; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const override {
    out->Reset(grid, true, params_.social_scale);
    const double full_range_m = StaticCostRange(params_.static_costs);
    const double open_range_m = UnoccludedStaticCostRange(params_.static_costs);
    for (const HumanEstimate& h : humans) {
      // φ = s(d_p) · a(α); α depends only on the entering direction, not on the cell.
      std::array<float, kNumDirections> angle_factor;
      for (int d = 0; d < kNumDirections; ++d) {
        angle_factor[d] =
            h.moving() ? static_cast<float>(ContextAngleFactor(h, DirectionVector(d), params_.context)) : 1.0f;
      }
      // Without an occluder near, ζ_Static is 0 beyond the smaller open range: those cells
      // would write nothing (docs/performance.md#crowds-at-scale-third-round).
      const bool occluders = OccludingNear(grid, h.position_m, params_.static_costs.hidden.range_m);
      const Vec2 direction = MovingDirection(h);
      ForFreeCellsNear(grid, h.position_m, occluders ? full_range_m : open_range_m, [&](int i, Vec2 p) {
        const double s = h.moving() ? ContextDistanceFactor(h, direction, p, params_.context) : 1.0;
        if (s <= 0.0) return;
        const float zeta = static_cast<float>(s * params_.social_scale *
                                              StaticSocialCost(h, p, grid, params_.static_costs, occluders));
        if (zeta <= 0.0f) return;
        float* v = &out->social[i * kNumDirections];
        for (int d = 0; d < kNumDirections; ++d) v[d] = std::max(v[d], zeta * angle_factor[d]);
      });
    }
  }

 private:
  CostModelParams params_;
};

ParamTable<CostModelParams> ContextParamTable() {
  std::vector<Param<CostModelParams>> p = StaticCostModelParamTable().params();
  p.push_back(ParamAt<CostModelParams>(
      "d_low_m", [](CostModelParams& c) -> double& { return c.context.d_low_m; }, "m",
      "d_p ≤ d_low: spatially incompatible (§3.3.3, thesis value)"));
  p.push_back(ParamAt<CostModelParams>(
      "d_high_m", [](CostModelParams& c) -> double& { return c.context.d_high_m; }, "m",
      "d_p ≥ d_high: compatible (§3.3.3, thesis value)"));
  p.push_back(ParamDegrees<CostModelParams>(
      "alpha_max_deg", [](CostModelParams& c) -> double& { return c.context.alpha_max_rad; },
      "α ≥ α_max: compatible (§3.3.3, thesis value)"));
  return p;
}

}  // namespace

Registry<CostModelFactory>::Entry ContextCostModelEntry() {
  return CostModelEntry<ContextModel>(
      "context", "ContextCost: σ' = ζ_Static · φ, optimistic, direction-dependent (§3.3.3)", ContextParamTable());
}

}  // namespace hrisim
