#include "agents/human_behaviours/registry.h"

#include "common/params.h"

namespace hrisim {

Registry<HumanBehaviourFactory>& HumanBehaviours() {
  static Registry<HumanBehaviourFactory>* registry =
      new Registry<HumanBehaviourFactory>("behaviour");  // never destroyed: used until exit
  return *registry;
}

HumanBehaviourMaker PrepareHumanBehaviour(const ConfigNode& params, const AgentContext& context) {
  return FindOrFail(HumanBehaviours(), params["type"].AsString(), params["type"]).make(params, context);
}

}  // namespace hrisim
