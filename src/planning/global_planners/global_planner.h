// The global-planner family (thesis §2.5, §3.3.3): a path from start to goal over the occupancy
// grid, minimising the planner's own notion of cost over the cost model's social layer. Planners
// are chosen by name (`planner: {type: NAME, ...}` in a robot's controller); the built-in ones are
// in this folder, one file each, registered in builtin.cpp (docs/architecture.md#adding-a-component).
// Every registered planner passes the same conformance cases (tests/test_conformance_planners.cpp).
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/types.h"
#include "planning/cost_models/cost_model.h"
#include "planning/grid.h"

namespace hrisim {

// Why a plan was or was not found; `PlanResult::failure` says it in words.
enum class PlanStatus {
  kFound,
  kStartOffMap,
  kGoalOffMap,
  kStartBlocked,  // inside an (inflated) static obstacle
  kGoalBlocked,   // inside an (inflated) static obstacle or a human's collision disc
  kNoPath,        // start and goal free, nothing connects them
};
const char* PlanStatusName(PlanStatus status);

// The contract every planner keeps (checked for every registered one by the conformance test):
// found ⇒ path_m has at least two points, the first exactly the start and the last exactly the
// goal (they replace their cells' centres, so the robot never steps back to its own cell centre);
// not found ⇒ path_m is empty and `failure` is a non-empty reason.
struct PlanResult {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Vec2> path_m;
  std::vector<Cell> cells;  // the cell sequence the search found, start cell first (may be empty)
  double cost = 0.0;        // γ over the cell sequence (the start cell is not charged, Eq. 2.3 i ≥ 2)
  double length_m = 0.0;    // along path_m
  int expansions = 0;       // search states expanded
  std::string failure;      // why not found; empty when found

  bool found() const { return status == PlanStatus::kFound; }
};

// One instance per planning agent; instances need not be thread-safe. The result carries the
// path and its cost γ (action selection rates actions by it, §4.1.6).
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  // Never throws for planning failures (start or goal off the map or blocked, no path): then
  // status says which and `failure` says why.
  virtual PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) = 0;
  // Whether the planner honours direction-dependent layers (CostLayer::directional, ContextCost);
  // one that does not is refused with such a cost model.
  virtual bool reads_directions() const = 0;
  // Cells expanded by the last Plan (the cost-map picture); empty if the planner does not say.
  virtual std::span<const int> expanded_cells() const { return {}; }
  // A planner that breaks ties between equally cheap paths by a draw asks for one bit per plan
  // from the planning agent's own stream (so results stay independent of thread count).
  virtual bool draws_ties() const { return false; }
  virtual void SetTieDraw(bool /*mirrored*/) {}
};

// What a planner's parser is told about the cost model it will plan with.
struct PlannerContext {
  Neighborhood model_neighborhood = Neighborhood::kSixteen;  // CostModel::neighborhood()
  bool directional_costs = false;                            // CostModel::directional()
};

using GlobalPlannerMaker = std::function<std::unique_ptr<GlobalPlanner>()>;
// Parses the planner's own parameters and returns the maker; throws ConfigError naming the place.
using GlobalPlannerFactory = std::function<GlobalPlannerMaker(const ConfigNode& params, const PlannerContext& context)>;

}  // namespace hrisim
