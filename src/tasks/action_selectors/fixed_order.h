// The `fixed_order` action selector: the baseline of §4.2.
#pragma once

#include <optional>
#include <span>

#include "tasks/action_selectors/action_selector.h"

namespace hrisim {

// §4.2's baseline: the action of the first open goal in the plan's order, unrated ("as if the
// robot had selected this order based on the reasoning that item B is more available").
class FixedOrderSelector : public ActionSelector {
 public:
  const char* name() const override { return "fixed_order"; }
  bool revises_while_running() const override { return false; }
  std::optional<ActionChoice> Select(std::span<const TaskAction> candidates, const std::optional<TaskAction>& current,
                                     const Hands& hands, std::span<const TaskGoal> open_goals,
                                     const ActionCostFn& cost) override;
};

}  // namespace hrisim
