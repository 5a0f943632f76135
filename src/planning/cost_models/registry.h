// The cost models' registry: the built-in ones (builtin.cpp) and any a program adds before
// loading scenarios.
#pragma once

#include <memory>
#include <string>

#include "common/config.h"
#include "common/registry.h"
#include "planning/cost_models/cost_model.h"

namespace hrisim {

Registry<CostModelFactory>& CostModels();
// Adds none, static, optimistic, optimistic_predictive and context (builtin.cpp).
// RegisterBuiltIns (agents/components.h) calls it.
void RegisterBuiltInCostModels(Registry<CostModelFactory>& registry);

// `cost_model: NAME` or `cost_model: {type: NAME, ...}`; unknown names fail listing the known ones.
CostModelMaker PrepareCostModel(const ConfigNode& node, const CostModelContext& context);
// A registered model with its default parameters (tests, benchmarks, the cost-map picture).
// Throws std::invalid_argument listing the known names if `name` is unknown.
std::unique_ptr<CostModel> MakeCostModel(const std::string& name, const CostModelContext& context = {});

}  // namespace hrisim
