// The built-in global planners, one file each in this folder; one line here registers one.
#include "planning/global_planners/registry.h"

namespace hrisim {

Registry<GlobalPlannerFactory>::Entry AstarEntry();      // astar.cpp
Registry<GlobalPlannerFactory>::Entry ThetaStarEntry();  // theta_star.cpp

void RegisterBuiltInGlobalPlanners(Registry<GlobalPlannerFactory>& registry) {
  registry.Add(AstarEntry());
  registry.Add(ThetaStarEntry());
}

}  // namespace hrisim
