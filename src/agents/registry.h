// Controllers and human behaviours chosen by name from scenario files. Adding one: write its
// file with a factory, add one line to the table in registry.cpp.
#pragma once

#include "agents/human_agent.h"
#include "agents/robot_agent.h"

namespace hrisim {

using RobotControllerFactory = std::unique_ptr<RobotController> (*)(const ConfigNode&, const AgentContext&);
using HumanBehaviourFactory = std::unique_ptr<HumanBehaviour> (*)(const ConfigNode&, const AgentContext&);

// `params` is the controller's map; its "type" names the entry. Unknown names fail listing the known ones.
std::unique_ptr<RobotController> MakeRobotController(const ConfigNode& params, const AgentContext& context);
std::unique_ptr<HumanBehaviour> MakeHumanBehaviour(const ConfigNode& params, const AgentContext& context);
std::vector<std::string> RobotControllerNames();
std::vector<std::string> HumanBehaviourNames();

}  // namespace hrisim
