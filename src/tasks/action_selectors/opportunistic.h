// The `opportunistic` action selector: Listing 4.1's cheapest action by path cost γ, revised every
// cycle (§4.1.6), with the whole-task completion rating (docs/action-selection.md).
#pragma once

#include <optional>
#include <span>
#include <utility>

#include "tasks/action_selectors/action_selector.h"

namespace hrisim {

struct CostSelectorConfig {
  // Listing 4.1 line 20: added to every action other than the current one so that two nearly
  // equal actions do not make the robot oscillate. "Adjusted manually for each experiment"
  // (§4.1.6); in γ units (ω_δ = 10 per metre, PlannerConfig), 5 = half a metre of path.
  double hysteresis = 5.0;
  // Plus this fraction of the running action's path cost now (ActionCostFn, without its
  // completion): a threshold relative to the action's cost, for a path cost whose round-to-round
  // error grows with the path (the 16-neighbour grid's directions miss a straight line by up to
  // 13.3°, i.e. 2.75 % of its length). 0 = Listing 4.1's constant threshold alone.
  double hysteresis_fraction = 0.0;
  // Not in Listing 4.1: added to a place action while a hand is still free and a pick is among
  // the candidates, i.e. the extra trip that leaving the spare hand empty costs ("where possible
  // the robot should avoid unnecessary travel distances by using both its arms", §4.2). Listing
  // 4.1 rates only the path to the next pose, so without it B-A-G (Fig 4.8, A-30) arises only if
  // A happens to be nearer than G. 0 = Listing 4.1 verbatim.
  // Superseded by ActionRating::kCompletion, which charges that extra trip as the path it is;
  // kept for comparison with the earlier calibration.
  double spare_hand_place_cost = 0.0;
  ActionRating rating = ActionRating::kCompletion;
  // kCompletion searches every order of the remaining picks and places (memoised over which
  // goals are open, held or done); beyond this many open goals it rates the next action only.
  int max_completion_goals = 6;
};

// The cheapest way (γ by `leg`) to finish `open_goals` from `at` with `hands`, over every order of
// the actions GenerateActions allows; 0 when nothing is open, +inf when some leg has no path.
double CompletionCost(const Pose2& at, std::span<const TaskGoal> open_goals, const Hands& hands, const LegCostFn& leg);

// Listing 4.1 lines 12–25: the cheapest candidate, ties to the earlier goal. Unlike the listing
// (which would return nil), an all-unreachable set still yields the action to wait for.
// With ActionRating::kCompletion and a `leg` function, each candidate's cost is extended by the
// CompletionCost after it; without `leg` it rates as kNextAction.
class CostActionSelector : public ActionSelector {
 public:
  explicit CostActionSelector(CostSelectorConfig config = {}, LegCostFn leg = nullptr)
      : config_(config), leg_(std::move(leg)) {}
  const char* name() const override { return "opportunistic"; }
  bool revises_while_running() const override { return true; }
  std::optional<ActionChoice> Select(std::span<const TaskAction> candidates, const std::optional<TaskAction>& current,
                                     const Hands& hands, std::span<const TaskGoal> open_goals,
                                     const ActionCostFn& cost) override;
  const CostSelectorConfig& config() const { return config_; }

 private:
  CostSelectorConfig config_;
  LegCostFn leg_;
};

}  // namespace hrisim
