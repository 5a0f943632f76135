#include "tasks/action_cost.h"

#include <limits>
#include <stdexcept>

namespace hrisim {

PathCostEstimator::PathCostEstimator(std::shared_ptr<const OccupancyGrid> grid, std::unique_ptr<CostModel> model,
                                     std::unique_ptr<GlobalPlanner> planner)
    : grid_(std::move(grid)), model_(std::move(model)), search_(std::move(planner)) {
  if (!model_) throw std::invalid_argument("PathCostEstimator: cost model is null");
  if (!search_) throw std::invalid_argument("PathCostEstimator: planner is null");
}

void PathCostEstimator::Begin(Vec2 from_m, std::span<const HumanEstimate> humans) {
  model_->Evaluate(*grid_, humans, &layer_);
  from_m_ = from_m;
  round_.clear();
}

double PathCostEstimator::Cost(Vec2 to_m) {
  for (const auto& [p, c] : round_)
    if ((p - to_m).norm() < 1e-9) return c;
  double c = 0.0;
  if ((to_m - from_m_).norm() > at_goal_m_) {
    const PlanResult r = search_->Plan(*grid_, layer_, from_m_, to_m);
    ++plans_;
    c = r.found() ? r.cost : std::numeric_limits<double>::infinity();
  }
  round_.emplace_back(to_m, c);
  return c;
}

StaticLegCost::StaticLegCost(std::shared_ptr<const OccupancyGrid> grid, std::unique_ptr<CostModel> model,
                             std::unique_ptr<GlobalPlanner> planner)
    : grid_(std::move(grid)), model_(std::move(model)), search_(std::move(planner)) {
  if (!model_ || !search_) throw std::invalid_argument("StaticLegCost: cost model or planner is null");
  model_->Evaluate(*grid_, {}, &layer_);
}

double StaticLegCost::Cost(Vec2 from_m, Vec2 to_m) {
  if ((to_m - from_m).norm() <= at_goal_m_) return 0.0;
  for (const auto& [key, c] : cache_)
    if ((key.first - from_m).norm() < 1e-9 && (key.second - to_m).norm() < 1e-9) return c;
  const PlanResult r = search_->Plan(*grid_, layer_, from_m, to_m);
  ++plans_;
  const double c = r.found() ? r.cost : std::numeric_limits<double>::infinity();
  cache_.push_back({{from_m, to_m}, c});
  return c;
}

}  // namespace hrisim
