#include "tasks/action_generation.h"

namespace hrisim {

std::vector<TaskAction> GenerateActions(std::span<const TaskGoal> open_goals, const Hands& hands) {
  std::vector<TaskAction> out;
  // Two hands make "carrying several" and "no hand free" the same today; the rule is kept
  // explicit so that a third hand (or a tray) would not silently allow a third pick.
  const bool places_only = hands.CarriedCount() >= 2;
  for (const TaskGoal& g : open_goals) {
    if (hands.Carries(g.item)) {
      out.push_back({ActionKind::kPlace, g.id, g.item, g.to.name, g.to.approach});
    } else if (!places_only && hands.CanTake(g.needs_both_hands)) {
      out.push_back({ActionKind::kPick, g.id, g.item, g.from.name, g.from.approach});
    }
  }
  return out;
}

}  // namespace hrisim
