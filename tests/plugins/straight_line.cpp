// A global planner of one's own: the straight segment from start to goal, sampled every half
// cell, refused where it crosses an occupied or blocked cell; its cost γ is Eq. 2.3's over the
// cells it enters. It ignores direction-dependent costs, so hrisim refuses it with ContextCost.
#include <cmath>
#include <string>
#include <utility>

#include <fmt/core.h>

#include "common/params.h"
#include "plugins.h"

namespace hrisim::test {
namespace {

struct StraightLineParams {
  double distance_weight_per_m = 10.0;  // ω_δ as astar's (Eq. 2.3)
};

class StraightLine final : public GlobalPlanner {
 public:
  explicit StraightLine(StraightLineParams p) : p_(p) {}
  bool reads_directions() const override { return false; }
  PlanResult Plan(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m) override {
    PlanResult r;
    Cell start, goal;
    if (!WorldToCell(grid, start_m, &start)) return Failed(PlanStatus::kStartOffMap, "the start is off the map");
    if (!WorldToCell(grid, goal_m, &goal)) return Failed(PlanStatus::kGoalOffMap, "the goal is off the map");
    if (grid.occupied[grid.Index(start)]) return Failed(PlanStatus::kStartBlocked, "the start is in an obstacle");
    if (grid.occupied[grid.Index(goal)] || costs.blocked[grid.Index(goal)])
      return Failed(PlanStatus::kGoalBlocked, "the goal is blocked");
    const double length = (goal_m - start_m).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.5 * grid.cell_size_m))));
    int last = -1;
    for (int k = 0; k <= samples; ++k) {
      const Vec2 p = start_m + (goal_m - start_m) * (static_cast<double>(k) / samples);
      Cell cell;
      if (!WorldToCell(grid, p, &cell)) return Failed(PlanStatus::kNoPath, "the line leaves the map");
      const int i = grid.Index(cell);
      if (i == last) continue;
      if (k > 0 && (grid.occupied[i] || costs.blocked[i]))
        return Failed(PlanStatus::kNoPath, fmt::format("the line is blocked at ({:.2f}, {:.2f})", p.x(), p.y()));
      if (k > 0) r.cost += costs.Social(i, 0);
      r.cells.push_back(cell);
      last = i;
    }
    r.status = PlanStatus::kFound;
    r.path_m = {start_m, goal_m};
    r.length_m = length;
    r.cost += p_.distance_weight_per_m * length;
    return r;
  }

 private:
  static PlanResult Failed(PlanStatus status, std::string why) {
    PlanResult r;
    r.status = status;
    r.failure = std::move(why);
    return r;
  }

  StraightLineParams p_;
};

}  // namespace

Registry<GlobalPlannerFactory>::Entry StraightLinePlanner() {
  using P = StraightLineParams;
  const ParamTable<P> table{ParamField("distance_weight_per_m", &P::distance_weight_per_m, "1/m", "ω_δ")};
  return {"straight_line", "the straight segment, or no path (a test plugin)", table.Describe(),
          [table](const ConfigNode& node, const PlannerContext&) -> GlobalPlannerMaker {
            P p;
            table.Parse(node, &p);
            return [p] { return std::make_unique<StraightLine>(p); };
          }};
}

}  // namespace hrisim::test
