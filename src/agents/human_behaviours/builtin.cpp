// The built-in human behaviours, one file each in this folder; one line here registers one.
#include "agents/human_behaviours/registry.h"

namespace hrisim {

Registry<HumanBehaviourFactory>::Entry ScriptHumanEntry();       // script.cpp
Registry<HumanBehaviourFactory>::Entry WalkingHumanEntry();      // walking.cpp
Registry<HumanBehaviourFactory>::Entry SocialForceHumanEntry();  // social_force.cpp
Registry<HumanBehaviourFactory>::Entry OrcaHumanEntry();         // orca.cpp
Registry<HumanBehaviourFactory>::Entry ReplayHumanEntry();       // replay.cpp
Registry<HumanBehaviourFactory>::Entry PowerLawHumanEntry();     // power_law.cpp

void RegisterBuiltInHumanBehaviours(Registry<HumanBehaviourFactory>& registry) {
  registry.Add(ScriptHumanEntry());
  registry.Add(WalkingHumanEntry());
  registry.Add(SocialForceHumanEntry());
  registry.Add(OrcaHumanEntry());
  registry.Add(ReplayHumanEntry());
  registry.Add(PowerLawHumanEntry());
}

}  // namespace hrisim
