#include "tasks/action_selector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hrisim {

std::optional<ActionChoice> CostActionSelector::Select(std::span<const TaskAction> candidates,
                                                       const std::optional<TaskAction>& current, const Hands& hands,
                                                       const ActionCostFn& cost) {
  if (candidates.empty()) return std::nullopt;
  const bool spare_hand = hands.FreeCount() > 0 &&
                          std::any_of(candidates.begin(), candidates.end(),
                                      [](const TaskAction& a) { return a.kind == ActionKind::kPick; });
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::optional<ActionChoice> best;
  double best_cost = kInf;
  for (const TaskAction& a : candidates) {
    double c = cost(a);
    if (!std::isfinite(c)) continue;
    if (!(current && a == *current)) c += config_.hysteresis;
    if (a.kind == ActionKind::kPlace && spare_hand) c += config_.spare_hand_place_cost;
    if (c < best_cost) {  // strict: ties go to the earlier goal (Listing 4.1 line 21)
      best_cost = c;
      best = ActionChoice{a, c};
    }
  }
  if (best) return best;
  // Nothing reachable: wait for the running action if it is still possible, else the first.
  for (const TaskAction& a : candidates)
    if (current && a == *current) return ActionChoice{a, kInf};
  return ActionChoice{candidates.front(), kInf};
}

std::optional<ActionChoice> FixedOrderSelector::Select(std::span<const TaskAction> candidates,
                                                       const std::optional<TaskAction>& /*current*/,
                                                       const Hands& /*hands*/, const ActionCostFn& /*cost*/) {
  if (candidates.empty()) return std::nullopt;
  return ActionChoice{candidates.front(), std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace hrisim
