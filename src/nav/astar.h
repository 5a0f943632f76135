// Global planners (thesis §2.5, §3.3.3) behind one interface, chosen by name (`planner:
// {type: NAME, ...}` in a robot's controller), and the built-in one, `astar`: HANP's search
// over the occupancy grid with the 8-, 16- or forward-restricted 16-neighbourhood of Fig 2.10,
// minimising the path cost γ of Eq. 2.3 (docs/models.md#path-cost, docs/models.md#a-search).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/config.h"
#include "common/registry.h"
#include "nav/cost_model.h"
#include "nav/grid.h"
#include "nav/human_estimate.h"

namespace hrisim {

struct PlannerConfig {
  // Unset: the cost model's choice (ContextCost: forward-restricted 16, §3.3.3; the others the 16
  // of Fig 2.10a). Set in the planner's parameters, it wins over the cost model's.
  std::optional<Neighborhood> neighborhood;
  // Eq. 2.3, γ = Σ ω_δ·δ(w_{i−1}, w_i) + ω_σ·σ(w_i), with δ in metres and ω_δ/ω_σ = 10 (§2.5):
  // one unit of σ (per social_cost_length_m of path) is worth 10 cm of detour. σ's range is the
  // cost model's (CostModelParams::social_scale).
  double distance_weight_per_m = 10.0;  // ω_δ
  double social_weight = 1.0;           // ω_σ
  // Eq. 2.3 charges σ once per waypoint. With 16-neighbour edges of 1, √2 and √5 cells that
  // makes long edges cheap inside costly regions (a knight-move zig-zag pays σ once per 0.34 m
  // where a straight run pays it once per 0.15 m) and makes the social weight depend on the cell
  // size. So σ is charged per this much edge length instead: on the thesis' 15-cm grid a straight
  // step pays exactly Eq. 2.3's once. 0 = literally once per waypoint.
  double social_cost_length_m = 0.15;
};

struct PlanResult {
  bool found = false;
  // Cell centres, except that the first and last points are the exact start and goal (they
  // replace their cells' centres, so the robot never steps back to its own cell centre).
  std::vector<Vec2> path_m;
  std::vector<Cell> cells;  // the cell sequence the search found, start cell first
  double cost = 0.0;        // γ over the cell sequence (the start cell is not charged, Eq. 2.3 i ≥ 2)
  double length_m = 0.0;    // along path_m
  int expansions = 0;       // search states expanded
  std::string failure;      // why not found; empty when found
};

// A global planner: a path from start to goal on the grid, minimising its own notion of cost over
// the social cost layer the cost model evaluated for this plan. The result carries the path and
// its cost γ (action selection rates actions by it, §4.1.6). One instance per planning agent;
// instances need not be thread-safe.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  // Never throws for planning failures (start or goal off the map or blocked, no path): then
  // found = false and `failure` says why.
  virtual PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) = 0;
  // Whether the planner honours direction-dependent layers (CostLayer::directional, ContextCost);
  // one that does not is refused with such a cost model.
  virtual bool reads_directions() const = 0;
  // Cells expanded by the last Plan (the cost-map picture); empty if the planner does not say.
  virtual std::span<const int> expanded_cells() const { return {}; }
};

// What a planner's parser is told about the cost model it will plan with.
struct PlannerContext {
  Neighborhood model_neighborhood = Neighborhood::kSixteen;  // CostModel::neighborhood()
  bool directional_costs = false;                            // CostModel::directional()
};

using GlobalPlannerMaker = std::function<std::unique_ptr<GlobalPlanner>()>;
using GlobalPlannerFactory = std::function<GlobalPlannerMaker(const ConfigNode& params, const PlannerContext& context)>;
// The global planners: `astar` (registered in astar.cpp) and any a program adds.
Registry<GlobalPlannerFactory>& GlobalPlanners();
// `planner: NAME` or `{type: NAME, ...}` for a planner that plans with `model`'s layers; fails at
// the node for an unknown name or a planner that cannot read the model's direction-dependent costs.
GlobalPlannerMaker PrepareGlobalPlanner(const ConfigNode& node, const CostModel& model);

// The search with its scratch arrays. Sized to the largest grid seen; a plan after the first
// allocates nothing proportional to the grid (only its result's path). Not thread-safe: one per
// planning agent.
class GridPlanner final : public GlobalPlanner {
 public:
  explicit GridPlanner(PlannerConfig config = {});

  // Plans from start_m to goal_m on `grid` with the social costs of `costs` (evaluated for this
  // grid). Never throws for planning failures: start/goal off the map, inside an obstacle, goal
  // inside a human's collision disc, or no path → found = false and `failure` says which.
  // A start cell inside a human's disc is allowed: the robot is already there and may leave.
  PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) override;
  bool reads_directions() const override { return true; }

  // Cells expanded by the last Plan, in expansion order, each once (for the cost-map picture).
  std::span<const int> expanded_cells() const override { return expanded_cells_; }
  const PlannerConfig& config() const { return config_; }

 private:
  struct HeapEntry {
    double f;
    double g;
    int32_t state;
  };
  struct Step {  // one of the 16 moves on the current grid
    int dx, dy, delta, side_a, side_b;
    double length_m, social_factor;
  };

  // One A* run; states are cells (slots = 1) or (cell, incoming direction) (slots = 17). Returns
  // the goal state or −1; adds to *expansions.
  int32_t Search(const OccupancyGrid& grid, const CostLayer& costs, int start_i, int goal_i, Neighborhood hood,
                 int slots, int* expansions);
  void NextRun();

  PlannerConfig config_;
  std::array<Step, kNumDirections> steps_{};
  uint32_t plan_ = 0;                  // stamp of the current Plan (cell_listed_)
  uint32_t run_ = 0;                   // stamp of the current Search; entries with older stamps are stale
  std::vector<double> g_;              // per state
  std::vector<int32_t> parent_;        // per state
  std::vector<uint32_t> seen_;         // per state: == run_ when g_/parent_ are valid
  std::vector<uint32_t> closed_;       // per state: == run_ when expanded
  std::vector<uint32_t> cell_listed_;  // per cell: == run_ when in expanded_cells_
  std::vector<uint8_t> blocked_;       // per cell: grid obstacle or human disc
  std::vector<HeapEntry> heap_;
  std::vector<int> expanded_cells_;
};

// The `astar` planner: the neighbourhood is config's if set, else the cost model's
// (CostModel::neighborhood(); ContextCost: forward-restricted 16, §3.3.3; the others the 16 of
// Fig 2.10a). The one place that rule is applied.
std::unique_ptr<GlobalPlanner> MakeAstar(Neighborhood model_neighborhood, PlannerConfig config = {});

// A cost model, its per-plan layer and a global planner: what one planning agent owns.
class SocialPlanner {
 public:
  SocialPlanner(std::unique_ptr<CostModel> model, std::unique_ptr<GlobalPlanner> planner);
  // With the `astar` planner and the model's neighbourhood (tests, tools).
  explicit SocialPlanner(std::unique_ptr<CostModel> model, PlannerConfig config = {});

  PlanResult Plan(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, Vec2 start_m, Vec2 goal_m);

  const CostModel& model() const { return *model_; }
  const CostLayer& cost_layer() const { return layer_; }  // of the last Plan
  std::span<const int> expanded_cells() const { return planner_->expanded_cells(); }

 private:
  std::unique_ptr<CostModel> model_;
  CostLayer layer_;
  std::unique_ptr<GlobalPlanner> planner_;
};

// Makes a SocialPlanner per agent from a cost model and a planner prepared for it.
struct SocialPlannerMaker {
  CostModelMaker model;
  GlobalPlannerMaker planner;
  SocialPlanner operator()() const { return SocialPlanner(model(), planner()); }
};
// The cost model node (`cost_model: ...`) and the planner node (`planner: ...`) prepared together,
// so the planner's checks see the model it will plan with.
SocialPlannerMaker PrepareSocialPlanner(const ConfigNode& cost_model, const ConfigNode& planner,
                                        const CostModelContext& context);

}  // namespace hrisim
