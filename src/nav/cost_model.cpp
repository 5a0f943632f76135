#include "nav/cost_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/core.h>

namespace hrisim {

float CostLayer::MaxSocial(int cell) const {
  if (!directional) return social[cell];
  const float* v = &social[cell * kNumDirections];
  return *std::max_element(v, v + kNumDirections);
}

void CostLayer::Reset(const OccupancyGrid& grid, bool directional_layer, float social_scale) {
  scale = social_scale;
  width = grid.width;
  height = grid.height;
  directional = directional_layer;
  blocked.assign(grid.num_cells(), 0);
  social.assign(static_cast<size_t>(grid.num_cells()) * (directional ? kNumDirections : 1), 0.0f);
}

namespace {

// Calls fn(cell_index, cell_centre) for the free cells whose centre lies within range_m of c.
template <typename Fn>
void ForFreeCellsNear(const OccupancyGrid& grid, Vec2 c, double range_m, Fn&& fn) {
  const double eps = grid.cell_size_m;
  const int x0 = std::max(0, static_cast<int>(std::floor((c.x() - range_m - grid.origin_m.x()) / eps)));
  const int y0 = std::max(0, static_cast<int>(std::floor((c.y() - range_m - grid.origin_m.y()) / eps)));
  const int x1 = std::min(grid.width - 1, static_cast<int>(std::floor((c.x() + range_m - grid.origin_m.x()) / eps)));
  const int y1 = std::min(grid.height - 1, static_cast<int>(std::floor((c.y() + range_m - grid.origin_m.y()) / eps)));
  const double r2 = range_m * range_m;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int i = grid.Index({x, y});
      if (grid.occupied[i]) continue;
      const Vec2 p = CellCenter(grid, {x, y});
      if ((p - c).squaredNorm() <= r2) fn(i, p);
    }
  }
}

double CollisionRadius(const HumanEstimate& h, const CostModelParams& params) {
  return h.radius_m + params.robot_radius_m;
}

void BlockCollisionDiscs(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                         const CostModelParams& params, CostLayer* out) {
  for (const HumanEstimate& h : humans) {
    ForFreeCellsNear(grid, h.position_m, CollisionRadius(h, params), [&](int i, Vec2) { out->blocked[i] = 1; });
  }
}

// σ = max over humans (Eq. 2.2) of zeta(h, p), raised to human_cell_cost inside collision discs
// when `optimistic`.
template <typename Zeta>
void AccumulateSocial(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, const CostModelParams& params,
                      bool optimistic, Zeta&& zeta_and_range, CostLayer* out) {
  for (const HumanEstimate& h : humans) {
    // Not a structured binding: Debian 12's clang 14 cannot capture one in a lambda
    // (scripts/fuzz.sh builds with it).
    const auto zeta_range = zeta_and_range(h);
    const auto& zeta = zeta_range.first;
    const double range_m = zeta_range.second;
    ForFreeCellsNear(grid, h.position_m, range_m, [&](int i, Vec2 p) {
      out->social[i] = std::max(out->social[i], static_cast<float>(params.social_scale * zeta(p)));
    });
    if (optimistic) {
      const float c = static_cast<float>(params.social_scale * params.human_cell_cost);
      ForFreeCellsNear(grid, h.position_m, CollisionRadius(h, params),
                       [&](int i, Vec2) { out->social[i] = std::max(out->social[i], c); });
    }
  }
}

class NoneModel final : public CostModel {
 public:
  explicit NoneModel(const CostModelParams&) {}
  std::string_view name() const override { return "none"; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate>, CostLayer* out) const override {
    out->Reset(grid, false);
  }
};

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
        [&](const HumanEstimate& h) {
          auto zeta = [&](Vec2 p) { return StaticSocialCost(h, p, grid, params_.static_costs); };
          return std::pair{zeta, StaticCostRange(params_.static_costs)};
        },
        out);
  }

 private:
  CostModelParams params_;
  bool optimistic_;
};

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
    for (const HumanEstimate& h : humans) {
      // φ = s(d_p) · a(α); α depends only on the entering direction, not on the cell.
      std::array<float, kNumDirections> angle_factor;
      for (int d = 0; d < kNumDirections; ++d) {
        angle_factor[d] =
            h.moving() ? static_cast<float>(ContextAngleFactor(h, DirectionVector(d), params_.context)) : 1.0f;
      }
      ForFreeCellsNear(grid, h.position_m, StaticCostRange(params_.static_costs), [&](int i, Vec2 p) {
        const double s = h.moving() ? ContextDistanceFactor(h, p, params_.context) : 1.0;
        if (s <= 0.0) return;
        const float zeta =
            static_cast<float>(s * params_.social_scale * StaticSocialCost(h, p, grid, params_.static_costs));
        if (zeta <= 0.0f) return;
        float* v = &out->social[i * kNumDirections];
        for (int d = 0; d < kNumDirections; ++d) v[d] = std::max(v[d], zeta * angle_factor[d]);
      });
    }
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

// A built-in entry: the model's parameter table parses its map, the maker copies the result.
template <typename Model, auto... kArgs>
Registry<CostModelFactory>::Entry Entry(std::string name, std::string description, ParamTable<CostModelParams> table) {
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

Registry<CostModelFactory>* MakeBuiltInCostModels() {
  auto* r = new Registry<CostModelFactory>("cost model");
  r->Add(Entry<NoneModel>("none", "humans ignored (baseline)", ParamTable<CostModelParams>{}));
  r->Add(Entry<StaticModel, /*optimistic=*/false>(
      "static", "HANP, safe planning: human collision discs blocked, σ = ζ_Static (§2.5, Eq. 2.1)",
      StaticCostModelParamTable()));
  r->Add(Entry<StaticModel, /*optimistic=*/true>("optimistic",
                                                 "σ = ζ_Static, collision discs allowed at human_cell_cost (§3.2.4.1)",
                                                 StaticCostModelParamTable()));
  r->Add(Entry<OptimisticPredictiveModel>("optimistic_predictive",
                                          "optimistic, σ = max(predictive, hidden zones) (§3.2.4.2, Fig 3.7)",
                                          PredictiveParamTable()));
  r->Add(Entry<ContextModel>("context", "ContextCost: σ' = ζ_Static · φ, optimistic, direction-dependent (§3.3.3)",
                             ContextParamTable()));
  return r;
}

}  // namespace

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

Registry<CostModelFactory>& CostModels() {
  static Registry<CostModelFactory>* registry = MakeBuiltInCostModels();  // never destroyed: used until exit
  return *registry;
}

CostModelMaker PrepareCostModel(const ConfigNode& node, const CostModelContext& context) {
  return PrepareComponent(CostModels(), node, context);
}

std::unique_ptr<CostModel> MakeCostModel(const std::string& name, const CostModelContext& context) {
  return CostModels().Find(name).make(DefaultsNode("cost_model"), context)();
}

}  // namespace hrisim
