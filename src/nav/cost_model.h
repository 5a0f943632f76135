// Cost models of the global planner (§2.5, §3.2.4, §3.3.3; docs/models.md#cost-models): how humans turn into blocked
// cells and social cost σ per cell. Chosen by name; each plan first evaluates the model once into a CostLayer, which
// the search then only reads.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.h"
#include "common/params.h"
#include "common/registry.h"
#include "common/types.h"
#include "nav/grid.h"
#include "nav/human_estimate.h"
#include "nav/social_costs.h"

namespace hrisim {

// The per-plan cost field, sized like the grid. Plain data so the search reads it without
// virtual calls, and so callers can keep one and reuse its storage across plans.
struct CostLayer {
  int width = 0;
  int height = 0;
  // σ depends on the direction a cell is entered from (ContextCost): `social` holds
  // kNumDirections values per cell, indexed cell * kNumDirections + direction.
  bool directional = false;
  std::vector<uint8_t> blocked;  // 1: a human's collision disc (safe planning); static obstacles are in the grid
  std::vector<float> social;     // σ(ℋ, w) ∈ [0, scale], Eq. 2.2 (max over humans)
  float scale = 1.0f;            // σ's upper bound (CostModelParams::social_scale); pictures normalise by it

  float Social(int cell, int direction) const {
    return directional ? social[cell * kNumDirections + direction] : social[cell];
  }
  // Over entering directions; what a picture shows for a directional layer.
  float MaxSocial(int cell) const;
  // Zero-cost, unblocked layer for `grid`, keeping the storage.
  void Reset(const OccupancyGrid& grid, bool directional_layer, float social_scale = 1.0f);
};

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

class CostModel {
 public:
  virtual ~CostModel() = default;
  virtual std::string_view name() const = 0;
  // The neighbourhood the model is meant to be searched with: ContextCost uses the forward-
  // restricted 16 (§3.3.3), the others the 16 of Fig 2.10a.
  virtual Neighborhood neighborhood() const { return Neighborhood::kSixteen; }
  // Whether σ depends on the direction a cell is entered from (CostLayer::directional).
  virtual bool directional() const { return false; }
  // Fills *out for `humans` on `grid` (reusing its storage). Cells occupied in the grid are left
  // at cost 0: the search never enters them.
  virtual void Evaluate(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, CostLayer* out) const = 0;
};

// What a cost model's parser is told by the agent that uses it.
struct CostModelContext {
  double robot_radius_m = kB21Radius_m;  // the robot's footprint (collision discs)
};

// Made per planning agent; prepared (parameters parsed and checked) once per scenario.
using CostModelMaker = std::function<std::unique_ptr<CostModel>()>;
// Parses the model's own parameters from its map (`{type: NAME, ...}`; an empty map when the
// scenario wrote only the name) and returns the maker. Throws ConfigError naming the place.
using CostModelFactory = std::function<CostModelMaker(const ConfigNode& params, const CostModelContext& context)>;

// The cost models (docs/models.md#cost-models): built-in ones are registered in cost_model.cpp,
//   none                   humans ignored (baseline)
//   static                 HANP, safe: human collision discs blocked, σ = ζ_Static
//   optimistic             σ = ζ_Static, collision discs allowed at human_cell_cost (§3.2.4.1)
//   optimistic_predictive  optimistic, σ = max(predictive, hidden zones) (§3.2.4.2, Fig 3.7)
//   context                ContextCost: σ' = ζ_Static · φ, optimistic, directional (§3.3.3)
// and a program linking hrisim may Add its own before loading scenarios.
Registry<CostModelFactory>& CostModels();

// `cost_model: NAME` or `cost_model: {type: NAME, ...}`; unknown names fail listing the known ones.
CostModelMaker PrepareCostModel(const ConfigNode& node, const CostModelContext& context);
// A registered model with its default parameters (tests, benchmarks, the cost-map picture).
// Throws std::invalid_argument listing the known names if `name` is unknown.
std::unique_ptr<CostModel> MakeCostModel(const std::string& name, const CostModelContext& context = {});

// The parameters the built-in models share, for a model of one's own that wants them (its
// table may extend this one).
ParamTable<CostModelParams> StaticCostModelParamTable();

}  // namespace hrisim
