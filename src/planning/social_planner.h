// What one planning agent plans with: a cost model, its per-plan layer and a global planner
// (thesis §2.5). The task robot rates actions with the same pair it drives with (§4.1.6).
#pragma once

#include <memory>
#include <span>

#include "common/config.h"
#include "planning/cost_models/cost_model.h"
#include "planning/global_planners/astar.h"
#include "planning/global_planners/global_planner.h"
#include "planning/human_estimate.h"

namespace hrisim {

// A cost model, its per-plan layer and a global planner: what one planning agent owns.
class SocialPlanner {
 public:
  SocialPlanner(std::unique_ptr<CostModel> model, std::unique_ptr<GlobalPlanner> planner);
  // With the `astar` planner and the model's neighbourhood (tests, tools).
  explicit SocialPlanner(std::unique_ptr<CostModel> model, PlannerConfig config = {});

  PlanResult Plan(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, Vec2 start_m, Vec2 goal_m);

  const CostModel& model() const { return *model_; }
  const CostLayer& cost_layer() const { return layer_; }  // of the last Plan
  std::span<const int> expanded_cells() const { return planner_->expanded_cells(); }
  bool draws_ties() const { return planner_->draws_ties(); }
  void SetTieDraw(bool mirrored) { planner_->SetTieDraw(mirrored); }

 private:
  std::unique_ptr<CostModel> model_;
  CostLayer layer_;
  std::unique_ptr<GlobalPlanner> planner_;
};

// Makes a SocialPlanner per agent from a cost model and a planner prepared for it.
struct SocialPlannerMaker {
  CostModelMaker model;
  GlobalPlannerMaker planner;
  SocialPlanner operator()() const { return SocialPlanner(model(), planner()); }
};
// The cost model node (`cost_model: ...`) and the planner node (`planner: ...`) prepared together,
// so the planner's checks see the model it will plan with.
SocialPlannerMaker PrepareSocialPlanner(const ConfigNode& cost_model, const ConfigNode& planner,
                                        const CostModelContext& context);

}  // namespace hrisim
