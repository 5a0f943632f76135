// Controllers and human behaviours chosen by name from scenario files. Adding one: write its
// file with a Prepare function, add one line to the table in registry.cpp.
//
// A Prepare function runs once per scenario: it parses and checks the parameters (so errors
// surface before anything runs) and builds whatever read-only data its instances share (an
// occupancy grid, say). The maker it returns builds a fresh instance per trial; makers are
// called from several worker threads at once and must only read what they captured.
#pragma once

#include <functional>

#include "agents/human_agent.h"
#include "agents/robot_agent.h"

namespace hrisim {

using RobotControllerMaker = std::function<std::unique_ptr<RobotController>()>;
using HumanBehaviourMaker = std::function<std::unique_ptr<HumanBehaviour>()>;
using RobotControllerPreparer = RobotControllerMaker (*)(const ConfigNode&, const AgentContext&);
using HumanBehaviourPreparer = HumanBehaviourMaker (*)(const ConfigNode&, const AgentContext&);

// `params` is the controller's map; its "type" names the entry. Unknown names fail listing the known ones.
RobotControllerMaker PrepareRobotController(const ConfigNode& params, const AgentContext& context);
HumanBehaviourMaker PrepareHumanBehaviour(const ConfigNode& params, const AgentContext& context);
std::vector<std::string> RobotControllerNames();
std::vector<std::string> HumanBehaviourNames();

}  // namespace hrisim
