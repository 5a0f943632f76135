#include "analysis/planner_view.h"

#include <memory>

#include <fmt/core.h>

#include "common/config.h"
#include "common/config_error.h"
#include "common/params.h"
#include "planning/human_tracker.h"
#include "execution/plan_execution.h"
#include "planning/social_planner.h"

namespace hrisim {

int FindAgent(const Scenario& s, const std::string& name, const std::string& where) {
  std::string names;
  for (std::size_t i = 0; i < s.agents.size(); ++i) {
    if (s.agents[i].name == name) return static_cast<int>(i);
    names += (names.empty() ? "" : ", ") + s.agents[i].name;
  }
  throw ConfigError(fmt::format("--agent: no agent '{}' in {}; agents: {}", Printable(name), where, names));
}

PlannerViewer::PlannerViewer(const Scenario& s, int agent, const PlannerViewConfig& config) : self_(agent) {
  const AgentConfig& a = s.agents.at(agent);
  if (a.goals.empty()) throw ConfigError(fmt::format("--agent: '{}' has no goal to plan to", a.name));
  goal_m_ = a.goals.back().position();
  // The agent's own planner settings (cost model with its parameters, planner, cell size, replanning
  // rate) where it has them; the configuration wins. A task robot plans with its `navigation:` stack.
  GridConfig grid_config;
  grid_config.inflation_m = s.world->agents()[agent].radius_m;
  const CostModelContext model_context{grid_config.inflation_m};
  ConfigNode nav = DefaultsNode("controller");
  if (a.node.Has("controller")) {
    nav = a.node["controller"];
    if (nav.Has("navigation")) nav = nav["navigation"];
    grid_config.cell_size_m = nav.GetDouble("cell_size_m", grid_config.cell_size_m);
  }
  const double replan_hz = nav.GetDouble("replan_rate_hz", 0.0);  // checked where the controller is parsed
  replan_period_s_ = replan_hz > 0 ? 1.0 / replan_hz : ExecutionConfig{}.replan_period_s;
  if (config.cell_size_m > 0) grid_config.cell_size_m = config.cell_size_m;
  const ConfigNode model_node = config.cost_model.empty()
                                    ? ChildOrDefault(nav, "cost_model", "static")
                                    : ConfigNode{YAML::Node(config.cost_model),
                                                 std::make_shared<const std::string>("--cost-model"), "cost_model"};
  cost_model_ = model_node.IsScalar() ? model_node.AsString() : model_node["type"].AsString();
  planner_.emplace(PrepareSocialPlanner(model_node, ChildOrDefault(nav, "planner", "astar"), model_context)());
  grid_ = RasterizeStatic(s.world->model(), grid_config);
}

PlannerView PlannerViewer::Look(Trial& trial) {
  const Perception& p = trial.perception();
  PlannerView v;
  v.t_s = trial.time_s();
  for (std::size_t i = 0; i < p.agents.size(); ++i) {
    if (static_cast<int>(i) == self_) continue;
    HumanEstimate h;
    h.position_m = p.agents[i].pose.position();
    h.velocity_mps =
        p.agents[i].velocity_mps.norm() > HumanTrackerConfig{}.min_speed_mps ? p.agents[i].velocity_mps : Vec2::Zero();
    h.yaw_rad = p.agents[i].pose.yaw_rad;
    h.radius_m = p.agents[i].radius_m;
    v.others.push_back(h);
  }
  v.plan = planner_->Plan(grid_, v.others, p.agents[self_].pose.position(), goal_m_);
  v.side = v.plan.found() ? PlanPassingSide(v.plan.path_m, v.others) : PassingSide::kNone;
  v.costs = planner_->cost_layer();
  const std::span<const int> expanded = planner_->expanded_cells();
  v.expanded_cells.assign(expanded.begin(), expanded.end());
  return v;
}

RgbImage PlannerViewer::Draw(const PlannerView& v, int pixels_per_cell) const {
  return DrawCostmap(grid_, v.costs, v.others, &v.plan, v.expanded_cells, pixels_per_cell);
}

}  // namespace hrisim
