#include "execution/velocity_modes/registry.h"

#include "common/params.h"

namespace hrisim {

Registry<VelocityModeFactory>& VelocityModes() {
  static Registry<VelocityModeFactory>* registry =
      new Registry<VelocityModeFactory>("velocity mode");  // never destroyed: used until exit
  return *registry;
}

VelocityModeMaker PrepareVelocityMode(const ConfigNode& node) { return PrepareComponent(VelocityModes(), node); }

}  // namespace hrisim
