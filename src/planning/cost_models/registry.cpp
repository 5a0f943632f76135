#include "planning/cost_models/registry.h"

#include "common/params.h"

namespace hrisim {

Registry<CostModelFactory>& CostModels() {
  static Registry<CostModelFactory>* registry =
      new Registry<CostModelFactory>("cost model");  // never destroyed: used until exit
  return *registry;
}

CostModelMaker PrepareCostModel(const ConfigNode& node, const CostModelContext& context) {
  return PrepareComponent(CostModels(), node, context);
}

std::unique_ptr<CostModel> MakeCostModel(const std::string& name, const CostModelContext& context) {
  return CostModels().Find(name).make(DefaultsNode("cost_model"), context)();
}

}  // namespace hrisim
