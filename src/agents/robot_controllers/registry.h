// The robot controllers' registry: the built-in ones (builtin.cpp) and any a program adds.
#pragma once

#include "common/config.h"
#include "common/registry.h"
#include "agents/robot_controllers/robot_controller.h"

namespace hrisim {

Registry<RobotControllerFactory>& RobotControllers();
// Adds go_to_goal, hanp, task, external, plugin (builtin.cpp). RegisterBuiltIns (agents/components.h) calls it.
void RegisterBuiltInRobotControllers(Registry<RobotControllerFactory>& registry);
// `params` is the map whose "type" names the entry; unknown names fail listing the known ones.
RobotControllerMaker PrepareRobotController(const ConfigNode& params, const AgentContext& context);

}  // namespace hrisim
