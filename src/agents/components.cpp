#include "agents/components.h"

#include <stdexcept>

#include "agents/human_behaviours/registry.h"
#include "agents/robot_controllers/registry.h"
#include "execution/velocity_modes/registry.h"
#include "planning/cost_models/registry.h"
#include "planning/global_planners/registry.h"
#include "tasks/action_selectors/registry.h"

namespace hrisim {

void RegisterBuiltIns() {
  // Registering twice would throw at the first duplicate name, half-way through; say it at once.
  if (!GlobalPlanners().Names().empty() || !CostModels().Names().empty())
    throw std::logic_error("RegisterBuiltIns: the registries already hold entries (call it once, before Add)");
  RegisterBuiltInRobotControllers(RobotControllers());
  RegisterBuiltInHumanBehaviours(HumanBehaviours());
  RegisterBuiltInGlobalPlanners(GlobalPlanners());
  RegisterBuiltInCostModels(CostModels());
  RegisterBuiltInVelocityModes(VelocityModes());
  RegisterBuiltInActionSelectors(ActionSelectors());
}

std::vector<FamilyListing> ListFamilies() {
  return {ListFamily("robot_controllers", RobotControllers()), ListFamily("human_behaviours", HumanBehaviours()),
          ListFamily("global_planners", GlobalPlanners()),     ListFamily("cost_models", CostModels()),
          ListFamily("velocity_modes", VelocityModes()),       ListFamily("action_selectors", ActionSelectors())};
}

}  // namespace hrisim
