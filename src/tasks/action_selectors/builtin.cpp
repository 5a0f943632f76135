// The built-in action selectors, one file each in this folder; one line here registers one.
#include "tasks/action_selectors/registry.h"

namespace hrisim {

Registry<ActionSelectorFactory>::Entry OpportunisticSelectorEntry();  // opportunistic.cpp
Registry<ActionSelectorFactory>::Entry FixedOrderSelectorEntry();     // fixed_order.cpp

void RegisterBuiltInActionSelectors(Registry<ActionSelectorFactory>& registry) {
  registry.Add(OpportunisticSelectorEntry());
  registry.Add(FixedOrderSelectorEntry());
}

}  // namespace hrisim
