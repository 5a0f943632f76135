#include "planning/global_planners/registry.h"

#include <string>

#include <fmt/core.h>

#include "common/params.h"

namespace hrisim {

const char* PlanStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kStartOffMap:
      return "start_off_map";
    case PlanStatus::kGoalOffMap:
      return "goal_off_map";
    case PlanStatus::kStartBlocked:
      return "start_blocked";
    case PlanStatus::kGoalBlocked:
      return "goal_blocked";
    case PlanStatus::kNoPath:
      return "no_path";
  }
  return "?";
}

Registry<GlobalPlannerFactory>& GlobalPlanners() {
  static Registry<GlobalPlannerFactory>* registry =
      new Registry<GlobalPlannerFactory>("global planner");  // never destroyed: used until exit
  return *registry;
}

namespace {

// The registered planners that read direction-dependent layers, for the error that refuses one
// that does not (each built with its defaults for a directional model).
std::string PlannersReadingDirections(const PlannerContext& context) {
  std::string out;
  for (const auto& e : GlobalPlanners().Entries()) {
    try {
      GlobalPlannerMaker make = e.make(DefaultsNode("planner"), context);
      if (make && make()->reads_directions()) out += (out.empty() ? "" : ", ") + e.name;
    } catch (const std::exception&) {
      // a planner that needs parameters to be built is left out of the suggestion
    }
  }
  return out.empty() ? "none is registered" : out;
}

}  // namespace

GlobalPlannerMaker PrepareGlobalPlanner(const ConfigNode& node, const CostModel& model) {
  const PlannerContext context{model.neighborhood(), model.directional()};
  GlobalPlannerMaker make = PrepareComponent(GlobalPlanners(), node, context);
  if (!make) node.Fail("the planner returned no maker");
  if (context.directional_costs && !make()->reads_directions())
    node.Fail(
        fmt::format("cost model '{}' gives direction-dependent costs (ContextCost, §3.3.3), which this planner "
                    "ignores; choose a planner that reads them ({}) or another cost model",
                    model.name(), PlannersReadingDirections(context)));
  return make;
}

}  // namespace hrisim
