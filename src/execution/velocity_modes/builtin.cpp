// The built-in velocity modes, one file each in this folder; one line here registers one.
#include "execution/velocity_modes/registry.h"

namespace hrisim {

Registry<VelocityModeFactory>::Entry NoneVelocityModeEntry();          // none.cpp
Registry<VelocityModeFactory>::Entry ProjectionVelocityModeEntry();    // projection.cpp
Registry<VelocityModeFactory>::Entry StopInFrontVelocityModeEntry();   // stop_in_front.cpp
Registry<VelocityModeFactory>::Entry KeepDistanceVelocityModeEntry();  // keep_distance.cpp

void RegisterBuiltInVelocityModes(Registry<VelocityModeFactory>& registry) {
  registry.Add(NoneVelocityModeEntry());
  registry.Add(ProjectionVelocityModeEntry());
  registry.Add(StopInFrontVelocityModeEntry());
  registry.Add(KeepDistanceVelocityModeEntry());
}

}  // namespace hrisim
