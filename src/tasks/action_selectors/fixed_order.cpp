#include "tasks/action_selectors/fixed_order.h"

#include <limits>
#include <memory>

#include "common/params.h"
#include "common/registry.h"

namespace hrisim {

std::optional<ActionChoice> FixedOrderSelector::Select(std::span<const TaskAction> candidates,
                                                       const std::optional<TaskAction>& /*current*/,
                                                       const Hands& /*hands*/, std::span<const TaskGoal> /*open_goals*/,
                                                       const ActionCostFn& /*cost*/) {
  if (candidates.empty()) return std::nullopt;
  return ActionChoice{candidates.front(), std::numeric_limits<double>::quiet_NaN()};
}

namespace {
struct FixedOrderNoParams {};
}  // namespace

// The `fixed_order` entry (registered in builtin.cpp): no parameters.
Registry<ActionSelectorFactory>::Entry FixedOrderSelectorEntry() {
  const ParamTable<FixedOrderNoParams> none;
  return {"fixed_order",
          "the plan's order, revised only on failure (the baseline of §4.2)",
          {},
          [none](const ConfigNode& node) -> ActionSelectorMaker {
            none.Parse(node, nullptr);
            return [](LegCostFn) { return std::make_unique<FixedOrderSelector>(); };
          }};
}

}  // namespace hrisim
