#include "tasks/action_selectors/registry.h"

#include "common/params.h"

namespace hrisim {

Registry<ActionSelectorFactory>& ActionSelectors() {
  static Registry<ActionSelectorFactory>* registry =
      new Registry<ActionSelectorFactory>("action selector");  // never destroyed: used until exit
  return *registry;
}

ActionSelectorMaker PrepareActionSelector(const ConfigNode& node) { return PrepareComponent(ActionSelectors(), node); }

}  // namespace hrisim
