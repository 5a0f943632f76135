// The velocity modes' registry: the built-in ones (builtin.cpp) and any a program adds.
#pragma once

#include "common/config.h"
#include "common/registry.h"
#include "execution/velocity_modes/velocity_mode.h"

namespace hrisim {

Registry<VelocityModeFactory>& VelocityModes();
// Adds none, projection, stop_in_front and keep_distance (builtin.cpp). RegisterBuiltIns
// (agents/components.h) calls it.
void RegisterBuiltInVelocityModes(Registry<VelocityModeFactory>& registry);
// `velocity_mode: NAME` or `{type: NAME, ...parameters}`; unknown names fail listing the known ones.
VelocityModeMaker PrepareVelocityMode(const ConfigNode& node);

}  // namespace hrisim
