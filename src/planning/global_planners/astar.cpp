#include "planning/global_planners/astar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <fmt/core.h>

#include "common/params.h"
#include "planning/global_planners/plan_ends.h"

namespace hrisim {

namespace {

// Circular index distance; with kNeighborOffsets ordered by angle, ≤ 4 ⇔ turn ≤ 90°.
int TurnSteps(int a, int b) {
  const int d = std::abs(a - b) % kNumDirections;
  return std::min(d, kNumDirections - d);
}

int DirectionOf(int dx, int dy) {
  for (int d = 0; d < kNumDirections; ++d) {
    if (kNeighborOffsets[d][0] == dx && kNeighborOffsets[d][1] == dy) return d;
  }
  throw std::logic_error("not a neighbour offset");
}

}  // namespace

GridPlanner::GridPlanner(PlannerConfig config) : config_(config) {}

void GridPlanner::NextRun() {
  if (++run_ == 0) {  // wrapped: old stamps could alias the new run
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    run_ = 1;
  }
}

// Why a closed set stays correct although ContextCost's σ depends on the entering direction:
// the direction of edge w_{i−1} → w_i is fixed by its two cells, so the edge cost
// ω_δ·δ + ω_σ·σ'(w_i, w_{i−1}) is a function of the edge alone. Over cells the search is then a
// plain weighted digraph, where A* with a consistent heuristic and a closed set is exact.
// What does depend on the path is the forward restriction: which edges may leave a cell depends
// on the edge that entered it, so the cheapest arrival at a cell may forbid the turn the optimal
// path needs. With Neighborhood::kForwardSixteen the search state is therefore (cell, incoming
// direction), 16 per cell plus one "no incoming edge" state for the start.
// That space is ≈ 13× larger, so kForwardSixteen first searches cells with all 16 moves: the
// unrestricted optimum is a lower bound on the restricted one, so if its path happens to turn
// ≤ 90° everywhere (the usual case) it is optimal for the restricted problem too. Only otherwise
// (e.g. the tacking zig-zags of §3.3.3) does the (cell, direction) search run.
// Heuristic ω_δ · |w − goal|: every edge costs at least ω_δ·δ (σ ≥ 0), so by the triangle
// inequality it is consistent, hence admissible.
PlanResult GridPlanner::Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) {
  PlanResult result;
  if (costs.width != grid.width || costs.height != grid.height) {
    throw std::invalid_argument("GridPlanner::Plan: cost layer is " + std::to_string(costs.width) + "x" +
                                std::to_string(costs.height) + " but the grid is " + std::to_string(grid.width) + "x" +
                                std::to_string(grid.height));
  }
  const Neighborhood hood = config_.neighborhood.value_or(Neighborhood::kSixteen);
  const int n_cells = grid.num_cells();

  expanded_cells_.clear();
  Cell start, goal;
  if (!CheckPlanEnds(grid, costs, start_m, goal_m, &start, &goal, &result)) return result;
  const int start_i = grid.Index(start);
  const int goal_i = grid.Index(goal);

  // Scratch: grow once, then reuse; stamps make clearing unnecessary.
  const size_t n_states =
      static_cast<size_t>(n_cells) * (hood == Neighborhood::kForwardSixteen ? kNumDirections + 1 : 1);
  if (g_.size() < n_states) {
    g_.resize(n_states);
    parent_.resize(n_states);
    seen_.assign(n_states, 0);
    closed_.assign(n_states, 0);
    run_ = 0;
  }
  if (cell_listed_.size() < static_cast<size_t>(n_cells)) {
    cell_listed_.assign(n_cells, 0);
    plan_ = 0;
  }
  if (++plan_ == 0) {
    std::fill(cell_listed_.begin(), cell_listed_.end(), 0);
    plan_ = 1;
  }
  blocked_.resize(n_cells);
  for (int i = 0; i < n_cells; ++i) blocked_[i] = grid.occupied[i] | costs.blocked[i];

  // Per direction: index step, the cells an edge crosses besides its ends (a diagonal may not
  // cut a blocked corner, a knight move may not jump over a blocked cell), and its cost weight.
  const double eps = grid.cell_size_m;
  for (int d = 0; d < kNumDirections; ++d) {
    const int dx = kNeighborOffsets[d][0];
    const int dy = kNeighborOffsets[d][1];
    const int sx = (dx > 0) - (dx < 0);
    const int sy = (dy > 0) - (dy < 0);
    Step& st = steps_[d];
    st.dx = dx;
    st.dy = dy;
    st.delta = dy * grid.width + dx;
    if (std::abs(dx) == 2) {  // crosses (x+sx, y) and (x+sx, y+sy)
      st.side_a = sx;
      st.side_b = sy * grid.width + sx;
    } else if (std::abs(dy) == 2) {  // crosses (x, y+sy) and (x+sx, y+sy)
      st.side_a = sy * grid.width;
      st.side_b = sy * grid.width + sx;
    } else if (dx != 0 && dy != 0) {  // diagonal: the two corner cells
      st.side_a = sx;
      st.side_b = sy * grid.width;
    } else {
      st.side_a = st.side_b = st.delta;  // straight: crosses nothing; re-check the target
    }
    st.length_m = eps * std::hypot(dx, dy);
    st.social_factor =
        config_.social_weight * (config_.social_cost_length_m > 0.0 ? st.length_m / config_.social_cost_length_m : 1.0);
  }

  int slots = 1;
  int32_t goal_state = -1;
  if (hood == Neighborhood::kForwardSixteen) {
    goal_state = Search(grid, costs, start_i, goal_i, Neighborhood::kSixteen, 1, &result.expansions);
    // Walk the parent chain: every turn after the first edge must be ≤ 90°. (No unrestricted
    // path means no restricted one either.)
    bool turns_ok = true;
    int prev_dir = -1;
    for (int32_t s = goal_state; s >= 0 && parent_[s] >= 0 && turns_ok; s = parent_[s]) {
      const Cell a = grid.CellOf(parent_[s]), b = grid.CellOf(s);
      const int dir = DirectionOf(b.x - a.x, b.y - a.y);
      // Walking backwards, prev_dir is the edge after this one.
      if (prev_dir >= 0 && TurnSteps(prev_dir, dir) > 4) turns_ok = false;
      prev_dir = dir;
    }
    if (goal_state >= 0 && !turns_ok) {
      slots = kNumDirections + 1;
      goal_state = Search(grid, costs, start_i, goal_i, hood, slots, &result.expansions);
    }
  } else if (config_.search_from_goal) {
    // Grown from the goal: parent_ points towards the goal, so the chain from the start state
    // is the path in travel order.
    const int32_t start_state = Search(grid, costs, goal_i, start_i, hood, 1, &result.expansions, true);
    if (start_state >= 0) {
      result.status = PlanStatus::kFound;
      result.cost = g_[start_state];
      for (int32_t s = start_state; s >= 0; s = parent_[s]) result.cells.push_back(grid.CellOf(s));
      FillPath(grid, start_m, goal_m, &result);
      return result;
    }
    goal_state = -1;
  } else {
    goal_state = Search(grid, costs, start_i, goal_i, hood, 1, &result.expansions);
  }

  if (goal_state < 0) {
    result.status = PlanStatus::kNoPath;
    result.failure = "no path from " + FormatPoint(start_m) + " to " + FormatPoint(goal_m) + " (" +
                     std::to_string(result.expansions) + " states expanded)";
    return result;
  }
  result.status = PlanStatus::kFound;
  result.cost = g_[goal_state];
  for (int32_t s = goal_state; s >= 0; s = parent_[s]) result.cells.push_back(grid.CellOf(s / slots));
  std::reverse(result.cells.begin(), result.cells.end());
  FillPath(grid, start_m, goal_m, &result);
  return result;
}

void GridPlanner::FillPath(const OccupancyGrid& grid, Vec2 start_m, Vec2 goal_m, PlanResult* result) {
  result->path_m.reserve(std::max<size_t>(2, result->cells.size()));
  result->path_m.push_back(start_m);
  for (size_t i = 1; i + 1 < result->cells.size(); ++i) result->path_m.push_back(CellCenter(grid, result->cells[i]));
  result->path_m.push_back(goal_m);
  for (size_t i = 1; i < result->path_m.size(); ++i)
    result->length_m += (result->path_m[i] - result->path_m[i - 1]).norm();
}

int32_t GridPlanner::Search(const OccupancyGrid& grid, const CostLayer& costs, int start_i, int goal_i,
                            Neighborhood hood, int slots, int* expansions, bool reverse) {
  NextRun();
  heap_.clear();
  const bool directional_states = slots > 1;
  const int no_incoming = kNumDirections;  // slot of the start state
  const Vec2 goal_c = CellCenter(grid, grid.CellOf(goal_i));
  const double w_dist = config_.distance_weight_per_m;
  const bool mirrored = config_.tie_side == PlannerConfig::TieSide::kMirrored ||
                        (config_.tie_side == PlannerConfig::TieSide::kRandom && drawn_mirrored_);
  auto heuristic = [&](int cx, int cy) {
    return w_dist * (grid.cell_size_m * Vec2(cx + 0.5, cy + 0.5) + grid.origin_m - goal_c).norm();
  };
  auto heap_less = [](const HeapEntry& a, const HeapEntry& b) {
    // Min-heap on f; among equal f prefer the deeper state (fewer expansions on plateaus).
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  };

  const int32_t start_state = start_i * slots + (directional_states ? no_incoming : 0);
  g_[start_state] = 0.0;
  parent_[start_state] = -1;
  seen_[start_state] = run_;
  const Cell start = grid.CellOf(start_i);
  heap_.push_back({heuristic(start.x, start.y), 0.0, start_state});

  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), heap_less);
    const HeapEntry top = heap_.back();
    heap_.pop_back();
    const int32_t s = top.state;
    if (closed_[s] == run_ || top.g > g_[s]) continue;  // stale duplicate
    closed_[s] = run_;
    ++*expansions;
    const int cell = s / slots;
    if (cell_listed_[cell] != plan_) {
      cell_listed_[cell] = plan_;
      expanded_cells_.push_back(cell);
    }
    if (cell == goal_i) return s;
    const int cx = cell % grid.width;
    const int cy = cell / grid.width;
    const int incoming = directional_states ? s % slots : no_incoming;
    for (int k = 0; k < kNumDirections; ++k) {
      // Mirrored about the x axis: (dx, dy) → (dx, −dy) is direction 16 − k.
      const int d = mirrored ? (kNumDirections - k) % kNumDirections : k;
      if (hood == Neighborhood::kEight && IsKnightMove(d)) continue;
      if (directional_states && incoming != no_incoming && TurnSteps(d, incoming) > 4) continue;
      const Step& st = steps_[d];
      const int nx = cx + st.dx;
      const int ny = cy + st.dy;
      if (nx < 0 || ny < 0 || nx >= grid.width || ny >= grid.height) continue;
      const int n = cell + st.delta;
      if (blocked_[n] || blocked_[cell + st.side_a] || blocked_[cell + st.side_b]) continue;
      const int32_t ns = n * slots + (directional_states ? d : 0);
      if (closed_[ns] == run_) continue;
      // Grown backwards, the step cell → n is the edge n → cell travelled the other way: it
      // pays the σ of `cell` entered in the opposite direction (a blocked-cell check is the same
      // either way: an edge and its reverse cross the same cells).
      const double sigma = reverse ? costs.Social(cell, (d + kNumDirections / 2) % kNumDirections) : costs.Social(n, d);
      const double ng = top.g + w_dist * st.length_m + st.social_factor * sigma;
      if (seen_[ns] == run_ && ng >= g_[ns]) continue;
      seen_[ns] = run_;
      g_[ns] = ng;
      parent_[ns] = s;
      heap_.push_back({ng + heuristic(nx, ny), ng, ns});
      std::push_heap(heap_.begin(), heap_.end(), heap_less);
    }
  }
  return -1;
}

std::unique_ptr<GlobalPlanner> MakeAstar(Neighborhood model_neighborhood, PlannerConfig config) {
  if (!config.neighborhood) config.neighborhood = model_neighborhood;
  return std::make_unique<GridPlanner>(config);
}

namespace {

// `neighborhood: 8 | 16 | forward16` (Fig 2.10a, 2.10b).
Param<PlannerConfig> NeighborhoodParam() {
  return {"neighborhood", "", "8, 16 (Fig 2.10a) or forward16 (≤ 90° turns, Fig 2.10b); default: the cost model's",
          [](const ConfigNode& n, PlannerConfig& c) {
            const std::string v = n.AsString();
            if (v == "8")
              c.neighborhood = Neighborhood::kEight;
            else if (v == "16")
              c.neighborhood = Neighborhood::kSixteen;
            else if (v == "forward16")
              c.neighborhood = Neighborhood::kForwardSixteen;
            else
              n.Fail(fmt::format("unknown neighborhood '{}'; known: 8, 16, forward16", v));
          },
          [](const PlannerConfig& c) -> std::string {
            if (!c.neighborhood) return "(the cost model's)";
            switch (*c.neighborhood) {
              case Neighborhood::kEight:
                return "8";
              case Neighborhood::kSixteen:
                return "16";
              case Neighborhood::kForwardSixteen:
                return "forward16";
            }
            return "?";
          }};
}

// `tie_side: fixed | mirrored | random`.
Param<PlannerConfig> TieSideParam() {
  return {"tie_side", "",
          "which of two mirror-image equally cheap paths wins: fixed (neighbour order), mirrored, random "
          "(a draw per plan; docs/models.md#search-direction)",
          [](const ConfigNode& n, PlannerConfig& c) {
            const std::string v = n.AsString();
            if (v == "fixed")
              c.tie_side = PlannerConfig::TieSide::kFixed;
            else if (v == "mirrored")
              c.tie_side = PlannerConfig::TieSide::kMirrored;
            else if (v == "random")
              c.tie_side = PlannerConfig::TieSide::kRandom;
            else
              n.Fail(fmt::format("unknown tie_side '{}'; known: fixed, mirrored, random", v));
          },
          [](const PlannerConfig& c) -> std::string {
            switch (c.tie_side) {
              case PlannerConfig::TieSide::kFixed:
                return "fixed";
              case PlannerConfig::TieSide::kMirrored:
                return "mirrored";
              case PlannerConfig::TieSide::kRandom:
                return "random";
            }
            return "?";
          }};
}

ParamTable<PlannerConfig> AstarParamTable() {
  using P = PlannerConfig;
  return {NeighborhoodParam(),
          TieSideParam(),
          ParamField("distance_weight_per_m", &P::distance_weight_per_m, "1/m", "ω_δ of Eq. 2.3 (ω_δ/ω_σ = 10, §2.5)"),
          ParamField("social_weight", &P::social_weight, "", "ω_σ of Eq. 2.3"),
          ParamField("social_cost_length_m", &P::social_cost_length_m, "m",
                     "σ charged per this much edge length; 0 = once per waypoint (docs/models.md#path-cost)"),
          ParamField("search_from_goal", &P::search_from_goal, "",
                     "grow the search from the goal: among equally cheap paths the one that leaves the "
                     "straight line earliest (docs/models.md#search-direction; 8 and 16 neighbourhoods)")};
}

}  // namespace

// The `astar` entry (registered in builtin.cpp).
Registry<GlobalPlannerFactory>::Entry AstarEntry() {
  const ParamTable<PlannerConfig> table = AstarParamTable();
  return {"astar", "HANP's A* on the grid minimising γ (Eq. 2.3) over the cost model's layer (§2.5, §3.3.3)",
          table.Describe(), [table](const ConfigNode& node, const PlannerContext& context) -> GlobalPlannerMaker {
            PlannerConfig c;
            table.Parse(node, &c);
            if (c.distance_weight_per_m <= 0 || c.social_weight < 0 || c.social_cost_length_m < 0)
              node.Fail("distance_weight_per_m must be positive, social_weight and social_cost_length_m >= 0");
            return [c, n = context.model_neighborhood] { return MakeAstar(n, c); };
          }};
}

}  // namespace hrisim
