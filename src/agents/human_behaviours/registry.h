// The human behaviours' registry: the built-in ones (builtin.cpp) and any a program adds.
#pragma once

#include "common/config.h"
#include "common/registry.h"
#include "agents/human_behaviours/human_behaviour.h"

namespace hrisim {

Registry<HumanBehaviourFactory>& HumanBehaviours();
// Adds script, walking, social_force, orca, replay (builtin.cpp). RegisterBuiltIns (agents/components.h) calls it.
void RegisterBuiltInHumanBehaviours(Registry<HumanBehaviourFactory>& registry);
// `params` is the map whose "type" names the entry; unknown names fail listing the known ones.
HumanBehaviourMaker PrepareHumanBehaviour(const ConfigNode& params, const AgentContext& context);

}  // namespace hrisim
