// Plugins written outside the library, as a lab would write its own: each lives in one file of
// this folder and is registered with one line (tests/test_plugins.cpp, docs/architecture.md).
#pragma once

#include "agents/human_behaviours/registry.h"
#include "agents/robot_controllers/registry.h"
#include "planning/global_planners/astar.h"
#include "planning/global_planners/registry.h"
#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/registry.h"
#include "execution/velocity_modes/registry.h"

namespace hrisim::test {

Registry<CostModelFactory>::Entry WideBerthCostModel();       // wide_berth.cpp
Registry<GlobalPlannerFactory>::Entry StraightLinePlanner();  // straight_line.cpp
Registry<VelocityModeFactory>::Entry CreepVelocityMode();     // creep.cpp
Registry<HumanBehaviourFactory>::Entry PacingHuman();         // pacing.cpp

// Registers the four once per process (the registries outlive every test).
void RegisterTestPlugins();

}  // namespace hrisim::test
