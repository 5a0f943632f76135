#include "planning/social_planner.h"
#include "planning/cost_models/registry.h"

#include <stdexcept>
#include <utility>

#include "planning/global_planners/registry.h"

namespace hrisim {

SocialPlanner::SocialPlanner(std::unique_ptr<CostModel> model, std::unique_ptr<GlobalPlanner> planner)
    : model_(std::move(model)), planner_(std::move(planner)) {
  if (!model_) throw std::invalid_argument("SocialPlanner: cost model is null");
  if (!planner_) throw std::invalid_argument("SocialPlanner: planner is null");
}

SocialPlanner::SocialPlanner(std::unique_ptr<CostModel> model, PlannerConfig config) : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("SocialPlanner: cost model is null");
  planner_ = MakeAstar(model_->neighborhood(), config);
}

PlanResult SocialPlanner::Plan(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, Vec2 start_m,
                               Vec2 goal_m) {
  model_->Evaluate(grid, humans, &layer_);
  return planner_->Plan(grid, layer_, start_m, goal_m);
}

SocialPlannerMaker PrepareSocialPlanner(const ConfigNode& cost_model, const ConfigNode& planner,
                                        const CostModelContext& context) {
  SocialPlannerMaker out;
  out.model = PrepareCostModel(cost_model, context);
  out.planner = PrepareGlobalPlanner(planner, *out.model());
  return out;
}

}  // namespace hrisim
