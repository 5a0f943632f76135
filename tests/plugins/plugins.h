// Plugins written outside the library, as a lab would write its own: each lives in one file of
// this folder and is registered with one line (tests/test_plugins.cpp, docs/architecture.md).
#pragma once

#include "agents/registry.h"
#include "nav/astar.h"
#include "nav/cost_model.h"
#include "nav/velocity_mode.h"

namespace hrisim::test {

Registry<CostModelFactory>::Entry WideBerthCostModel();       // wide_berth.cpp
Registry<GlobalPlannerFactory>::Entry StraightLinePlanner();  // straight_line.cpp
Registry<VelocityModeFactory>::Entry CreepVelocityMode();     // creep.cpp
Registry<HumanBehaviourFactory>::Entry PacingHuman();         // pacing.cpp

// Registers the four once per process (the registries outlive every test).
void RegisterTestPlugins();

}  // namespace hrisim::test
