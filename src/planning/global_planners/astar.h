// The built-in global planner `astar`: HANP's search over the occupancy grid with the 8-, 16- or
// forward-restricted 16-neighbourhood of Fig 2.10, minimising the path cost γ of Eq. 2.3
// (docs/models.md#path-cost, docs/models.md#a-search).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "planning/global_planners/global_planner.h"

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
  // Which end the search grows from (docs/models.md#search-direction). Both return a path of
  // the same, minimal γ; they differ only among equally cheap paths. From the start (default),
  // a detour through free space is taken as late as possible; from the goal, as early as
  // possible. Only for the 8 and 16 neighbourhoods (forward16's turn rule is directional).
  bool search_from_goal = false;
  // Which of two mirror-image, equally cheap paths wins (docs/models.md#search-direction): the
  // neighbour order decides ties; `mirrored` runs it mirrored about the x axis (ties go to the
  // other side in the world), `random` draws fixed or mirrored for every plan from the planning
  // agent's stream (GlobalPlanner::SetTieDraw).
  enum class TieSide { kFixed, kMirrored, kRandom };
  TieSide tie_side = TieSide::kFixed;
};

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
  bool draws_ties() const override { return config_.tie_side == PlannerConfig::TieSide::kRandom; }
  void SetTieDraw(bool mirrored) override { drawn_mirrored_ = mirrored; }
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
  // the goal state or −1; adds to *expansions. `reverse`: start_i is the plan's goal and goal_i
  // its start; edges are charged as travelled towards start_i.
  int32_t Search(const OccupancyGrid& grid, const CostLayer& costs, int start_i, int goal_i, Neighborhood hood,
                 int slots, int* expansions, bool reverse = false);
  static void FillPath(const OccupancyGrid& grid, Vec2 start_m, Vec2 goal_m, PlanResult* result);
  void NextRun();

  PlannerConfig config_;
  bool drawn_mirrored_ = false;  // the last SetTieDraw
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

}  // namespace hrisim
