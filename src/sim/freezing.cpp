#include "sim/freezing.h"

#include <cmath>
#include <utility>

#include "planning/cost_models/layer_fill.h"

namespace hrisim {

PathCheck::PathCheck(std::shared_ptr<const OccupancyGrid> grid, double robot_radius_m)
    : grid_(std::move(grid)),
      disc_inflation_m_(robot_radius_m - 0.5 * std::sqrt(2.0) * grid_->cell_size_m),
      planner_(MakeAstar(Neighborhood::kEight)) {}

bool PathCheck::PathExists(Vec2 from_m, Vec2 goal_m, std::span<const HumanEstimate> others) {
  layer_.Reset(*grid_, /*directional_layer=*/false);
  CostModelParams discs;
  discs.robot_radius_m = disc_inflation_m_;
  BlockCollisionDiscs(*grid_, others, discs, &layer_);
  return planner_->Plan(*grid_, layer_, from_m, goal_m).found();
}

}  // namespace hrisim
