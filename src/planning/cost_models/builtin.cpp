// The built-in cost models, one file each in this folder; one line here registers one.
#include "planning/cost_models/registry.h"

namespace hrisim {

Registry<CostModelFactory>::Entry NoneCostModelEntry();                  // none.cpp
Registry<CostModelFactory>::Entry StaticCostModelEntry();                // static.cpp
Registry<CostModelFactory>::Entry OptimisticCostModelEntry();            // static.cpp
Registry<CostModelFactory>::Entry OptimisticPredictiveCostModelEntry();  // optimistic_predictive.cpp
Registry<CostModelFactory>::Entry ContextCostModelEntry();               // context.cpp

void RegisterBuiltInCostModels(Registry<CostModelFactory>& registry) {
  registry.Add(NoneCostModelEntry());
  registry.Add(StaticCostModelEntry());
  registry.Add(OptimisticCostModelEntry());
  registry.Add(OptimisticPredictiveCostModelEntry());
  registry.Add(ContextCostModelEntry());
}

}  // namespace hrisim
