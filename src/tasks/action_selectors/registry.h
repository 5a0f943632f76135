// The action selectors' registry: the built-in ones (builtin.cpp) and any a program adds.
#pragma once

#include "common/config.h"
#include "common/registry.h"
#include "tasks/action_selectors/action_selector.h"

namespace hrisim {

Registry<ActionSelectorFactory>& ActionSelectors();
// Adds opportunistic and fixed_order (builtin.cpp). RegisterBuiltIns (agents/components.h) calls it.
void RegisterBuiltInActionSelectors(Registry<ActionSelectorFactory>& registry);
// `action_selector: NAME` or `{type: NAME, ...parameters}`.
ActionSelectorMaker PrepareActionSelector(const ConfigNode& node);

}  // namespace hrisim
