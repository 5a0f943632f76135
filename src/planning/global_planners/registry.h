// The global planners' registry: the built-in ones (builtin.cpp) and any a program adds.
#pragma once

#include "common/config.h"
#include "common/registry.h"
#include "planning/cost_models/cost_model.h"
#include "planning/global_planners/global_planner.h"

namespace hrisim {

Registry<GlobalPlannerFactory>& GlobalPlanners();
// Adds astar and theta_star (builtin.cpp). RegisterBuiltIns (agents/components.h) calls it.
void RegisterBuiltInGlobalPlanners(Registry<GlobalPlannerFactory>& registry);

// `planner: NAME` or `{type: NAME, ...}` for a planner that plans with `model`'s layers; fails at
// the node for an unknown name or a planner that cannot read the model's direction-dependent costs.
GlobalPlannerMaker PrepareGlobalPlanner(const ConfigNode& node, const CostModel& model);

}  // namespace hrisim
