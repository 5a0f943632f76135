// The expected cost of an action (Listing 4.1 line 17) as the prototype rated it (§4.1.6,
// Fig 4.6): the HANP path cost γ (Eq. 2.3) from the robot to the action's pose under the
// robot's cost model, so walls, furniture and humans near a location all make it expensive.
#pragma once

#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "planning/social_planner.h"
#include "planning/cost_models/cost_model.h"
#include "planning/grid.h"

namespace hrisim {

class PathCostEstimator {
 public:
  PathCostEstimator(std::shared_ptr<const OccupancyGrid> grid, std::unique_ptr<CostModel> model,
                    std::unique_ptr<GlobalPlanner> planner);

  // Starts a selection round from `from_m`: the cost layer for these humans is evaluated once
  // and every Cost() of the round plans on it.
  void Begin(Vec2 from_m, std::span<const HumanEstimate> humans);
  // γ to `to_m`, +inf when the planner finds no path (e.g. safe planning and a human on the
  // spot). 0 when the robot is already within `at_goal_m` of it. Cached within the round.
  double Cost(Vec2 to_m);

  int plans() const { return plans_; }  // searches run, over all rounds
  const CostModel& model() const { return *model_; }

 private:
  std::shared_ptr<const OccupancyGrid> grid_;
  std::unique_ptr<CostModel> model_;
  CostLayer layer_;
  std::unique_ptr<GlobalPlanner> search_;
  Vec2 from_m_ = Vec2::Zero();
  std::vector<std::pair<Vec2, double>> round_;
  int plans_ = 0;
  double at_goal_m_ = 0.05;
};

// γ between two action poses on the map alone (the cost model evaluated for no humans), for the
// later legs of a completion (ActionRating::kCompletion): the same grid, planner and model the
// robot drives with, but nobody in the way, because who stands where by then is unknown. The map
// does not change, so each pair is planned once per controller and cached.
class StaticLegCost {
 public:
  StaticLegCost(std::shared_ptr<const OccupancyGrid> grid, std::unique_ptr<CostModel> model,
                std::unique_ptr<GlobalPlanner> planner);
  double Cost(Vec2 from_m, Vec2 to_m);  // +inf when there is no path; 0 within at_goal_m
  int plans() const { return plans_; }

 private:
  std::shared_ptr<const OccupancyGrid> grid_;
  std::unique_ptr<CostModel> model_;
  CostLayer layer_;
  std::unique_ptr<GlobalPlanner> search_;
  std::vector<std::pair<std::pair<Vec2, Vec2>, double>> cache_;
  int plans_ = 0;
  double at_goal_m_ = 0.05;
};

}  // namespace hrisim
