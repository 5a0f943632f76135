// The cost-model family of the global planner (§2.5, §3.2.4, §3.3.3; docs/models.md#cost-models):
// how humans turn into blocked cells and social cost σ per cell. Chosen by name; each plan first
// evaluates the model once into a CostLayer, which the search then only reads. The built-in
// models are in this folder, one file each, registered in builtin.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "common/config.h"
#include "common/types.h"
#include "planning/grid.h"
#include "planning/human_estimate.h"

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

}  // namespace hrisim
