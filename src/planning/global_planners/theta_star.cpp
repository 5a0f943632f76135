// The `theta_star` global planner: Basic Theta* (Nash, Daniel, Koenig & Felner 2007), an
// any-angle A* on the occupancy grid. A cell's parent may be any cell it sees (no occupied or
// human-blocked cell on the segment between their centres), so paths are straight between the
// corners they turn at instead of following the 8 or 16 grid directions. Costs are Eq. 2.3's
// γ = ω_δ·δ + ω_σ·σ, with σ charged per social_cost_length_m along each segment as astar charges
// it per edge (docs/models.md#path-cost). It ignores direction-dependent costs (ContextCost),
// so hrisim refuses it with that model.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

#include "common/params.h"
#include "planning/global_planners/global_planner.h"
#include "planning/global_planners/plan_ends.h"

namespace hrisim {
namespace {

struct ThetaStarConfig {
  double distance_weight_per_m = 10.0;  // ω_δ of Eq. 2.3, as astar's (ω_δ/ω_σ = 10, §2.5)
  double social_weight = 1.0;           // ω_σ
  double social_cost_length_m = 0.15;   // σ charged once per this much segment length, as astar
};

class ThetaStar final : public GlobalPlanner {
 public:
  explicit ThetaStar(ThetaStarConfig config) : config_(config) {}
  bool reads_directions() const override { return false; }
  std::span<const int> expanded_cells() const override { return expanded_; }

  PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) override {
    PlanResult result;
    expanded_.clear();
    Cell start, goal;
    if (!CheckPlanEnds(grid, costs, start_m, goal_m, &start, &goal, &result)) return result;
    const int n = grid.num_cells();
    const int start_i = grid.Index(start), goal_i = grid.Index(goal);
    g_.assign(n, std::numeric_limits<double>::infinity());
    parent_.assign(n, -1);
    closed_.assign(n, 0);
    auto free = [&](int i) { return !grid.occupied[i] && !costs.blocked[i]; };
    auto centre = [&](int i) { return CellCenter(grid, grid.CellOf(i)); };
    auto heuristic = [&](int i) { return config_.distance_weight_per_m * (centre(i) - centre(goal_i)).norm(); };

    using Entry = std::pair<double, int>;  // (f, cell); ties by cell index, so the search is deterministic
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    g_[start_i] = 0.0;
    parent_[start_i] = start_i;
    open.push({heuristic(start_i), start_i});
    while (!open.empty()) {
      const int s = open.top().second;
      open.pop();
      if (closed_[s]) continue;
      closed_[s] = 1;
      expanded_.push_back(s);
      ++result.expansions;
      if (s == goal_i) break;
      const Cell c = grid.CellOf(s);
      for (int d = 0; d < kNumDirections; d += 2) {  // the 8-neighbourhood (the even directions of Fig 2.10a)
        const Cell nc{c.x + kNeighborOffsets[d][0], c.y + kNeighborOffsets[d][1]};
        if (!grid.Contains(nc)) continue;
        const int t = grid.Index(nc);
        if (closed_[t] || !free(t)) continue;
        // Path 2 of Theta*: straight from s's parent when it sees t; else path 1 through s.
        const int from = Sees(grid, costs, parent_[s], t) ? parent_[s] : s;
        if (from == s && !Sees(grid, costs, s, t)) continue;  // a diagonal cutting a blocked corner
        const double g = g_[from] + SegmentCost(grid, costs, from, t);
        if (g < g_[t]) {
          g_[t] = g;
          parent_[t] = from;
          open.push({g + heuristic(t), t});
        }
      }
    }
    if (!closed_[goal_i]) {
      result.status = PlanStatus::kNoPath;
      result.failure = "no path from " + FormatPoint(start_m) + " to " + FormatPoint(goal_m) + " (" +
                       std::to_string(result.expansions) + " cells expanded)";
      return result;
    }
    for (int s = goal_i; s != start_i; s = parent_[s]) result.cells.push_back(grid.CellOf(s));
    result.cells.push_back(start);
    std::reverse(result.cells.begin(), result.cells.end());
    result.status = PlanStatus::kFound;
    result.cost = g_[goal_i];
    result.path_m.push_back(start_m);
    for (size_t i = 1; i + 1 < result.cells.size(); ++i) result.path_m.push_back(CellCenter(grid, result.cells[i]));
    result.path_m.push_back(goal_m);
    for (size_t i = 1; i < result.path_m.size(); ++i)
      result.length_m += (result.path_m[i] - result.path_m[i - 1]).norm();
    return result;
  }

 private:
  // No occupied or blocked cell on the segment between the two cells' centres, corners included:
  // a segment through a grid corner touches both cells beside it.
  bool Sees(const OccupancyGrid& grid, const CostLayer& costs, int a, int b) const {
    const Vec2 pa = CellCenter(grid, grid.CellOf(a)), pb = CellCenter(grid, grid.CellOf(b));
    return TraverseSegment(grid, pa, pb,
                           [&](Cell c) {
                             if (!grid.Contains(c)) return false;
                             const int i = grid.Index(c);
                             return !grid.occupied[i] && !costs.blocked[i];
                           }) &&
           CornersFree(grid, costs, grid.CellOf(a), grid.CellOf(b));
  }

  // A segment from a to b whose direction is exactly diagonal passes grid corners; both cells at
  // each such corner must be free (the diagonal rule astar applies to its moves).
  static bool CornersFree(const OccupancyGrid& grid, const CostLayer& costs, Cell a, Cell b) {
    const int dx = b.x - a.x, dy = b.y - a.y;
    if (dx == 0 || dy == 0 || std::abs(dx) != std::abs(dy)) return true;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    for (int k = 0; k < std::abs(dx); ++k) {
      const Cell side_a{a.x + k * sx + sx, a.y + k * sy}, side_b{a.x + k * sx, a.y + k * sy + sy};
      for (const Cell& c : {side_a, side_b}) {
        if (!grid.Contains(c)) return false;
        const int i = grid.Index(c);
        if (grid.occupied[i] || costs.blocked[i]) return false;
      }
    }
    return true;
  }

  // ω_δ·length + ω_σ·σ over the cells the segment enters (its end cell included), each charged
  // its share of the segment's length per social_cost_length_m (once per cell when 0).
  double SegmentCost(const OccupancyGrid& grid, const CostLayer& costs, int a, int b) const {
    const Vec2 pa = CellCenter(grid, grid.CellOf(a)), pb = CellCenter(grid, grid.CellOf(b));
    const double length = (pb - pa).norm();
    double sigma = costs.Social(b, 0);
    int cells = 1;
    TraverseSegment(grid, pa, pb, [&](Cell c) {
      if (grid.Contains(c)) sigma += costs.Social(grid.Index(c), 0);
      ++cells;
      return true;
    });
    const double per_cell = config_.social_cost_length_m > 0.0 ? length / cells / config_.social_cost_length_m : 1.0;
    return config_.distance_weight_per_m * length + config_.social_weight * per_cell * sigma;
  }

  ThetaStarConfig config_;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<uint8_t> closed_;
  std::vector<int> expanded_;
};

}  // namespace

// The `theta_star` entry (registered in builtin.cpp).
Registry<GlobalPlannerFactory>::Entry ThetaStarEntry() {
  using P = ThetaStarConfig;
  const ParamTable<P> table{
      ParamField("distance_weight_per_m", &P::distance_weight_per_m, "1/m", "ω_δ of Eq. 2.3 (ω_δ/ω_σ = 10, §2.5)"),
      ParamField("social_weight", &P::social_weight, "", "ω_σ of Eq. 2.3"),
      ParamField("social_cost_length_m", &P::social_cost_length_m, "m",
                 "σ charged per this much segment length; 0 = once per cell (docs/models.md#path-cost)")};
  return {"theta_star",
          "Basic Theta* (Nash et al. 2007): any-angle A* on the grid minimising γ (Eq. 2.3); ignores "
          "direction-dependent costs",
          table.Describe(), [table](const ConfigNode& node, const PlannerContext&) -> GlobalPlannerMaker {
            P c;
            table.Parse(node, &c);
            if (c.distance_weight_per_m <= 0 || c.social_weight < 0 || c.social_cost_length_m < 0)
              node.Fail("distance_weight_per_m must be positive, social_weight and social_cost_length_m >= 0");
            return [c] { return std::make_unique<ThetaStar>(c); };
          }};
}

}  // namespace hrisim
