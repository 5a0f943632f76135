// Every component family at once: the built-ins registered in one call, and the listing of
// `hrisim list`. The families are robot controllers (agents/robot_controllers/), human
// behaviours (agents/human_behaviours/), global planners (planning/global_planners/), cost models
// (planning/cost_models/), velocity modes (execution/velocity_modes/) and action selectors
// (tasks/action_selectors/); each folder has its interface, one file per built-in and a
// builtin.cpp that registers them (docs/architecture.md#adding-a-component).
#pragma once

#include <vector>

#include "common/registry.h"

namespace hrisim {

// Registers every family's built-in entries into the process's registries. A program linking
// hrisim calls it once, before adding its own entries and loading scenarios (src/cli/main.cpp,
// the test main, examples/extension/main.cpp); a second call throws std::logic_error.
void RegisterBuiltIns();

// Every family with its entries, parameters and defaults, for `hrisim list`: robot_controllers,
// human_behaviours, global_planners, cost_models, velocity_modes, action_selectors.
std::vector<FamilyListing> ListFamilies();

}  // namespace hrisim
