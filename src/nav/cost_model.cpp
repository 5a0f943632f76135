#include "nav/cost_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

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
  const int x1 =
      std::min(grid.width - 1, static_cast<int>(std::floor((c.x() + range_m - grid.origin_m.x()) / eps)));
  const int y1 =
      std::min(grid.height - 1, static_cast<int>(std::floor((c.y() + range_m - grid.origin_m.y()) / eps)));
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
    ForFreeCellsNear(grid, h.position_m, CollisionRadius(h, params),
                     [&](int i, Vec2) { out->blocked[i] = 1; });
  }
}

// σ = max over humans (Eq. 2.2) of zeta(h, p), raised to human_cell_cost inside collision discs
// when `optimistic`.
template <typename Zeta>
void AccumulateSocial(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                      const CostModelParams& params, bool optimistic, Zeta&& zeta_and_range, CostLayer* out) {
  for (const HumanEstimate& h : humans) {
    const auto [zeta, range_m] = zeta_and_range(h);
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
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                CostLayer* out) const override {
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
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                CostLayer* out) const override {
    out->Reset(grid, false, params_.social_scale);
    AccumulateSocial(
        grid, humans, params_, true,
        [&](const HumanEstimate& h) {
          auto zeta = [&](Vec2 p) {
            return std::max(PredictiveCost(h, p, params_.predictive),
                            HiddenZoneCost(h, p, grid, params_.static_costs.hidden));
          };
          return std::pair{zeta, std::max(PredictiveCostRange(h, params_.predictive),
                                          params_.static_costs.hidden.range_m)};
        },
        out);
  }

 private:
  CostModelParams params_;
};

// ContextCost (§3.3.3): ζ'(H, w_i, w_{i−1}) = ζ_Static(H, w_i) · φ(H, w_i, w_{i−1}), evaluated for
// each of the 16 directions a cell can be entered from, then max over humans. Optimistic with no
// extra cost inside collision discs: the thesis' robot planned straight through the crossing
// point even while the human stood on it (SPEC §4); velocity adaptation keeps it safe.
class ContextModel final : public CostModel {
 public:
  explicit ContextModel(const CostModelParams& params) : params_(params) {}
  std::string_view name() const override { return "context"; }
  Neighborhood neighborhood() const override { return Neighborhood::kForwardSixteen; }
  void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                CostLayer* out) const override {
    out->Reset(grid, true, params_.social_scale);
    for (const HumanEstimate& h : humans) {
      // φ = s(d_p) · a(α); α depends only on the entering direction, not on the cell.
      std::array<float, kNumDirections> angle_factor;
      for (int d = 0; d < kNumDirections; ++d) {
        angle_factor[d] = h.moving()
                              ? static_cast<float>(ContextAngleFactor(h, DirectionVector(d), params_.context))
                              : 1.0f;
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

template <typename Model, auto... kArgs>
std::unique_ptr<CostModel> Make(const CostModelParams& params) {
  return std::make_unique<Model>(params, kArgs...);
}

// The registry: adding a model is its class above plus one line here.
struct RegistryEntry {
  const char* name;
  std::unique_ptr<CostModel> (*make)(const CostModelParams&);
};
constexpr RegistryEntry kRegistry[] = {
    {"none", Make<NoneModel>},
    {"static", Make<StaticModel, /*optimistic=*/false>},
    {"optimistic", Make<StaticModel, /*optimistic=*/true>},
    {"optimistic_predictive", Make<OptimisticPredictiveModel>},
    {"context", Make<ContextModel>},
};

// Models added by RegisterCostModel, after the table's.
struct RuntimeRegistry {
  std::mutex mu;
  std::vector<std::pair<std::string, CostModelFactory>> entries;
};
RuntimeRegistry& Runtime() {
  static RuntimeRegistry registry;
  return registry;
}

}  // namespace

std::unique_ptr<CostModel> MakeCostModel(const std::string& name, const CostModelParams& params) {
  for (const RegistryEntry& e : kRegistry) {
    if (name == e.name) return e.make(params);
  }
  CostModelFactory make;
  {
    RuntimeRegistry& r = Runtime();
    std::lock_guard<std::mutex> lock(r.mu);
    for (const auto& [n, f] : r.entries)
      if (n == name) make = f;
  }
  if (make) return make(params);
  std::string known;
  for (const std::string& n : CostModelNames()) {
    if (!known.empty()) known += ", ";
    known += n;
  }
  throw std::invalid_argument("unknown cost model '" + name + "'; known: " + known);
}

std::vector<std::string> CostModelNames() {
  std::vector<std::string> names;
  for (const RegistryEntry& e : kRegistry) names.emplace_back(e.name);
  RuntimeRegistry& r = Runtime();
  std::lock_guard<std::mutex> lock(r.mu);
  for (const auto& [n, f] : r.entries) names.push_back(n);
  return names;
}

void RegisterCostModel(const std::string& name, CostModelFactory make) {
  if (!make) throw std::invalid_argument("cost model '" + name + "': no factory");
  const std::string taken = "cost model '" + name + "' is already registered";
  for (const RegistryEntry& e : kRegistry)
    if (name == e.name) throw std::invalid_argument(taken);
  RuntimeRegistry& r = Runtime();
  std::lock_guard<std::mutex> lock(r.mu);
  for (const auto& [n, f] : r.entries)
    if (n == name) throw std::invalid_argument(taken);
  r.entries.emplace_back(name, std::move(make));
}

}  // namespace hrisim
