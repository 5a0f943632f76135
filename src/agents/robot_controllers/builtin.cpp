// The built-in robot controllers, one file each in this folder; one line here registers one.
#include "agents/robot_controllers/registry.h"

namespace hrisim {

Registry<RobotControllerFactory>::Entry GoToGoalControllerEntry();  // go_to_goal.cpp
Registry<RobotControllerFactory>::Entry HanpControllerEntry();      // hanp.cpp
Registry<RobotControllerFactory>::Entry TaskControllerEntry();      // task.cpp
Registry<RobotControllerFactory>::Entry ExternalControllerEntry();  // external.cpp
Registry<RobotControllerFactory>::Entry PluginControllerEntry();    // plugin.cpp

void RegisterBuiltInRobotControllers(Registry<RobotControllerFactory>& registry) {
  registry.Add(GoToGoalControllerEntry());
  registry.Add(HanpControllerEntry());
  registry.Add(TaskControllerEntry());
  registry.Add(ExternalControllerEntry());
  registry.Add(PluginControllerEntry());
}

}  // namespace hrisim
