// The planner's view of one agent at one moment of a trial (the cost-map picture of
// docs/architecture.md; `hrisim costmap`, and Fig 3.18's sequence in `hrisim reproduce`): the
// agent's own cost model, planner and cell size, a fresh plan from where the agent stands to its
// last goal against the others as they are now (true poses; a speed below the tracker's
// min_speed_mps counts as standing), the cost field it planned over and the cells it expanded.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/social_planner.h"
#include "execution/conflict.h"
#include "planning/cost_models/cost_model.h"
#include "planning/costmap_image.h"
#include "planning/grid.h"
#include "planning/human_estimate.h"
#include "sim/trial.h"

namespace hrisim {

struct PlannerViewConfig {
  std::string cost_model;    // empty: the agent's controller's (default static)
  double cell_size_m = 0.0;  // ≤ 0: the agent's controller's (default: the grid's)
};

struct PlannerView {
  double t_s = 0.0;
  PlanResult plan;
  PassingSide side = PassingSide::kNone;  // of the plan, PlanPassingSide against `others`
  std::vector<HumanEstimate> others;
  CostLayer costs;
  std::vector<int> expanded_cells;
};

// The index of the agent called `name`; throws ConfigError listing the agents otherwise.
int FindAgent(const Scenario& scenario, const std::string& name, const std::string& where);

// Prepared once per scenario and agent (its planner settings parsed, the static grid rasterized);
// Look() then plans at any moment of a trial of that scenario.
class PlannerViewer {
 public:
  // Throws ConfigError when the agent has no goal or its planner settings are bad.
  PlannerViewer(const Scenario& scenario, int agent, const PlannerViewConfig& config);

  PlannerView Look(Trial& trial);
  RgbImage Draw(const PlannerView& view, int pixels_per_cell) const;

  const OccupancyGrid& grid() const { return grid_; }
  const std::string& cost_model() const { return cost_model_; }
  // The agent's replanning period (its controller's replan_rate_hz; 1 s by default, §3.3.1).
  double replan_period_s() const { return replan_period_s_; }

 private:
  int self_;
  Vec2 goal_m_;
  std::string cost_model_;
  double replan_period_s_ = 1.0;
  OccupancyGrid grid_;
  std::optional<SocialPlanner> planner_;  // set by the constructor (no default state)
};

}  // namespace hrisim
