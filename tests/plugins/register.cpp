// The registration lines: one per plugin.
#include "plugins.h"
#include "agents/human_behaviours/registry.h"
#include "execution/velocity_modes/registry.h"
#include "planning/cost_models/registry.h"
#include "planning/global_planners/registry.h"

namespace hrisim::test {

void RegisterTestPlugins() {
  static const bool registered = [] {
    CostModels().Add(WideBerthCostModel());
    GlobalPlanners().Add(StraightLinePlanner());
    VelocityModes().Add(CreepVelocityMode());
    HumanBehaviours().Add(PacingHuman());
    return true;
  }();
  (void)registered;
}

}  // namespace hrisim::test
