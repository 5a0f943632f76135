// What every grid planner checks before searching, with the same statuses and words: the start
// and goal on the map, outside (inflated) obstacles, the goal outside humans' collision discs.
// A start inside a human's disc is allowed: the robot is already there and may leave.
#pragma once

#include <string>

#include "planning/global_planners/global_planner.h"

namespace hrisim {

// Fills *start and *goal with their cells and returns true, or sets result's status and failure
// and returns false.
bool CheckPlanEnds(const OccupancyGrid& grid, const CostLayer& costs, Vec2 start_m, Vec2 goal_m, Cell* start,
                   Cell* goal, PlanResult* result);

// "(x.xxx, y.yyy)", as failure texts write points.
std::string FormatPoint(Vec2 p);

}  // namespace hrisim
