#include "planning/global_planners/plan_ends.h"

#include <cstdio>

namespace hrisim {

std::string FormatPoint(Vec2 p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

static std::string FormatBounds(const OccupancyGrid& grid) {
  const Vec2 hi = grid.origin_m + grid.cell_size_m * Vec2(grid.width, grid.height);
  char buf[128];
  std::snprintf(buf, sizeof(buf), "[%.3f, %.3f] x [%.3f, %.3f]", grid.origin_m.x(), hi.x(), grid.origin_m.y(), hi.y());
  return buf;
}

bool CheckPlanEnds(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m, Cell* start,
                   Cell* goal, PlanResult* result) {
  auto fail = [&](PlanStatus status, std::string why) {
    result->status = status;
    result->failure = std::move(why);
    return false;
  };
  if (!WorldToCell(grid, start_m, start))
    return fail(PlanStatus::kStartOffMap, "start " + FormatPoint(start_m) + " is off the map " + FormatBounds(grid));
  if (!WorldToCell(grid, goal_m, goal))
    return fail(PlanStatus::kGoalOffMap, "goal " + FormatPoint(goal_m) + " is off the map " + FormatBounds(grid));
  if (grid.occupied[grid.Index(*start)])
    return fail(PlanStatus::kStartBlocked, "start " + FormatPoint(start_m) + " is inside an (inflated) obstacle");
  if (grid.occupied[grid.Index(*goal)])
    return fail(PlanStatus::kGoalBlocked, "goal " + FormatPoint(goal_m) + " is inside an (inflated) obstacle");
  if (costs.blocked[grid.Index(*goal)])
    return fail(PlanStatus::kGoalBlocked, "goal " + FormatPoint(goal_m) + " is inside a human's collision disc");
  return true;
}

}  // namespace hrisim
