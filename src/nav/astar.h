// HANP's global search (thesis §2.5, §3.3.3; SPEC §4): A* over the occupancy grid with the 8-,
// 16- or forward-restricted 16-neighbourhood of Fig 2.10, minimising the path cost γ of Eq. 2.3.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nav/cost_model.h"
#include "nav/grid.h"
#include "nav/human_estimate.h"

namespace hrisim {

struct PlannerConfig {
  // Unset: the cost model's choice (GlobalPlanner), or the 16 of Fig 2.10a (GridPlanner).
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

// The search with its scratch arrays. Sized to the largest grid seen; a plan after the first
// allocates nothing proportional to the grid (only its result's path). Not thread-safe: one per
// planning agent.
class GridPlanner {
 public:
  explicit GridPlanner(PlannerConfig config = {});

  // Plans from start_m to goal_m on `grid` with the social costs of `costs` (evaluated for this
  // grid). Never throws for planning failures: start/goal off the map, inside an obstacle, goal
  // inside a human's collision disc, or no path → found = false and `failure` says which.
  // A start cell inside a human's disc is allowed: the robot is already there and may leave.
  PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m);

  // Cells expanded by the last Plan, in expansion order, each once (for the cost-map picture).
  std::span<const int> expanded_cells() const { return expanded_cells_; }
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
  int32_t Search(const OccupancyGrid& grid, const CostLayer& costs, int start_i, int goal_i,
                 Neighborhood hood, int slots, int* expansions);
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

// A cost model, its per-plan layer and the search: what one planning agent owns.
class GlobalPlanner {
 public:
  GlobalPlanner(std::unique_ptr<CostModel> model, PlannerConfig config = {});

  PlanResult Plan(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, Vec2 start_m,
                  Vec2 goal_m);

  const CostModel& model() const { return *model_; }
  const CostLayer& cost_layer() const { return layer_; }  // of the last Plan
  std::span<const int> expanded_cells() const { return search_.expanded_cells(); }

 private:
  std::unique_ptr<CostModel> model_;
  CostLayer layer_;
  GridPlanner search_;
};

}  // namespace hrisim
