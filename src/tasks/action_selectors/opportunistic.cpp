#include "tasks/action_selectors/opportunistic.h"

#include <fmt/core.h>

#include "common/params.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "tasks/action_generation.h"

#include "common/params.h"

namespace hrisim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Depth-first over the orders of the remaining picks and places, memoised on (which goals are
// open / held / done, which action pose the robot stands at): the hands follow from the held
// goals, so that pair is the whole state.
class CompletionSearch {
 public:
  CompletionSearch(std::span<const TaskGoal> goals, const LegCostFn& leg) : goals_(goals), leg_(leg) {
    status_.assign(goals_.size(), kOpen);
  }

  void Hold(int k) { status_[k] = kHeld; }

  // `at_key`: 0 for a start pose that is no action's, else 1 + the action's index (ActionKey).
  double Finish(const Pose2& at, uint32_t at_key) {
    std::vector<TaskGoal> open;
    Hands hands;
    uint64_t code = 0;
    for (std::size_t k = 0; k < goals_.size(); ++k) {
      code = code * 3 + status_[k];
      if (status_[k] == kDone) continue;
      open.push_back(goals_[k]);
      if (status_[k] == kHeld) hands.Take(goals_[k].item, goals_[k].needs_both_hands);
    }
    if (open.empty()) return 0.0;
    const uint64_t key = (code << 8) | at_key;
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    double best = kInf;
    for (const TaskAction& a : GenerateActions(open, hands)) {
      const double leg = Leg(at, a.pose);
      if (!std::isfinite(leg)) continue;
      const int k = IndexOf(a.goal);
      const uint8_t before = status_[k];
      status_[k] = a.kind == ActionKind::kPick ? kHeld : kDone;
      const double rest = Finish(a.pose, ActionKey(a, k));
      status_[k] = before;
      best = std::min(best, leg + rest);
    }
    memo_.emplace(key, best);
    return best;
  }

  int IndexOf(int goal_id) const {
    for (std::size_t k = 0; k < goals_.size(); ++k)
      if (goals_[k].id == goal_id) return static_cast<int>(k);
    return -1;
  }
  static uint32_t ActionKey(const TaskAction& a, int k) {
    return 1 + 2 * static_cast<uint32_t>(k) + (a.kind == ActionKind::kPlace ? 1 : 0);
  }

 private:
  static constexpr uint8_t kOpen = 0, kHeld = 1, kDone = 2;
  double Leg(const Pose2& from, const Pose2& to) const {
    if ((from.position() - to.position()).norm() < 1e-9) return 0.0;
    return leg_(from, to);
  }

  std::span<const TaskGoal> goals_;
  const LegCostFn& leg_;
  std::vector<uint8_t> status_;
  std::unordered_map<uint64_t, double> memo_;
};

// The completion after doing `a` now: from a's pose, with a's effect on the hands and goals.
double CompletionAfter(const TaskAction& a, std::span<const TaskGoal> open_goals, const Hands& hands,
                       const LegCostFn& leg) {
  std::vector<TaskGoal> rest(open_goals.begin(), open_goals.end());
  const auto it = std::find_if(rest.begin(), rest.end(), [&](const TaskGoal& g) { return g.id == a.goal; });
  if (it == rest.end()) return 0.0;  // not one of these goals: nothing to add
  Hands after = hands;
  if (a.kind == ActionKind::kPick) {
    after.Take(a.item, it->needs_both_hands);
  } else {
    after.Release(a.item);
    rest.erase(it);
  }
  return CompletionCost(a.pose, rest, after, leg);
}

}  // namespace

double CompletionCost(const Pose2& at, std::span<const TaskGoal> open_goals, const Hands& hands, const LegCostFn& leg) {
  CompletionSearch search(open_goals, leg);
  for (std::size_t k = 0; k < open_goals.size(); ++k)
    if (hands.Carries(open_goals[k].item)) search.Hold(static_cast<int>(k));
  return search.Finish(at, 0);
}

std::optional<ActionChoice> CostActionSelector::Select(std::span<const TaskAction> candidates,
                                                       const std::optional<TaskAction>& current, const Hands& hands,
                                                       std::span<const TaskGoal> open_goals, const ActionCostFn& cost) {
  if (candidates.empty()) return std::nullopt;
  const bool spare_hand =
      hands.FreeCount() > 0 && std::any_of(candidates.begin(), candidates.end(),
                                           [](const TaskAction& a) { return a.kind == ActionKind::kPick; });
  const bool completion = config_.rating == ActionRating::kCompletion && leg_ && !open_goals.empty() &&
                          static_cast<int>(open_goals.size()) <= config_.max_completion_goals;
  const auto rated = [&](const TaskAction& a) {
    const double c = cost(a);
    if (!std::isfinite(c) || !completion) return c;
    return c + CompletionAfter(a, open_goals, hands, leg_);
  };
  // The threshold a switch must beat: the constant plus the fraction of the running action's
  // own path cost (the part of the rating that is re-planned every round; a completion is
  // planned once on the static map and does not vary between rounds).
  double threshold = config_.hysteresis;
  if (current && config_.hysteresis_fraction > 0)
    for (const TaskAction& a : candidates)
      if (a == *current) {
        const double c = cost(a);
        if (std::isfinite(c)) threshold += config_.hysteresis_fraction * c;
      }
  std::optional<ActionChoice> best;
  double best_cost = kInf;
  for (const TaskAction& a : candidates) {
    double c = rated(a);
    if (!std::isfinite(c)) continue;
    if (!(current && a == *current)) c += threshold;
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

// The `opportunistic` entry (registered in builtin.cpp).
Registry<ActionSelectorFactory>::Entry OpportunisticSelectorEntry() {
  using C = CostSelectorConfig;
  const Param<C> rating{
      "rating", "", "completion: path now + cheapest finish on the map (§4.2); next_action: Listing 4.1 verbatim",
      [](const ConfigNode& n, C& c) {
        const std::string v = n.AsString();
        if (v == "completion")
          c.rating = ActionRating::kCompletion;
        else if (v == "next_action")
          c.rating = ActionRating::kNextAction;
        else
          n.Fail(fmt::format("unknown rating '{}'; known: completion, next_action", v));
      },
      [](const C& c) -> std::string { return c.rating == ActionRating::kCompletion ? "completion" : "next_action"; }};
  const ParamTable<C> table{
      rating,
      ParamField("hysteresis", &C::hysteresis, "γ",
                 "added to every action but the current one (Listing 4.1 line 20; tuned per experiment, §4.1.6)"),
      ParamField("hysteresis_fraction", &C::hysteresis_fraction, "",
                 "plus this fraction of the running action's path cost (docs/action-selection.md)"),
      ParamField("spare_hand_place_cost", &C::spare_hand_place_cost, "γ",
                 "added to a place while a hand is free and a pick is possible (superseded by completion; 0 = off)")};
  return {"opportunistic", "the cheapest action by path cost γ to its pose, revised every cycle (Listing 4.1, §4.1.6)",
          table.Describe(), [table](const ConfigNode& node) -> ActionSelectorMaker {
            C c;
            table.Parse(node, &c);
            if (c.hysteresis < 0 || c.hysteresis_fraction < 0 || c.spare_hand_place_cost < 0)
              node.Fail("hysteresis, hysteresis_fraction and spare_hand_place_cost must be >= 0");
            return [c](LegCostFn leg) { return std::make_unique<CostActionSelector>(c, std::move(leg)); };
          }};
}

}  // namespace hrisim
