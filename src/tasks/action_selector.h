// Which action next (thesis §4.1.6): the human-aware, cost-based selector of Listing 4.1, and
// the baseline of §4.2 that keeps the plan's fixed order. Chosen by name from the scenario.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "common/config.h"
#include "common/registry.h"
#include "tasks/task_types.h"

namespace hrisim {

// Expected cost of doing `action` now (Listing 4.1 line 17); +inf when it cannot be done now
// (no path to its pose). The controller supplies it (path cost γ, tasks/action_cost.h).
using ActionCostFn = std::function<double(const TaskAction&)>;
// Cost of driving from one action pose to another on the map alone, no humans (γ, the same
// planner and cost model as ActionCostFn); +inf when there is no path. Rates the later legs of
// a completion (CostSelectorConfig::rating), which happen when the humans seen now have moved.
using LegCostFn = std::function<double(const Pose2& from, const Pose2& to)>;

// How a candidate action is rated (docs/action-selection.md).
enum class ActionRating {
  // Listing 4.1 verbatim: the cost of the action's own path only.
  kNextAction,
  // The action's cost now (as kNextAction, with the humans as perceived) plus the cost of the
  // cheapest order in which the open goals can be finished after it, on the map without humans
  // (LegCostFn). §4.2 defines the "optimal" sequences of Fig 4.8 by the whole task: do the
  // tasks away from the busy human first, and "avoid unnecessary travel distances by using both
  // its arms"; a next-leg rating agrees with them only where the layout happens to make the
  // nearest pose also the first step of the cheapest order.
  kCompletion,
};

struct ActionChoice {
  TaskAction action;
  // As rated, hysteresis included; NaN when the selector does not rate; +inf when no candidate
  // is reachable now (then the choice is the one to wait for: the running action if it is
  // still a candidate, else the first).
  double cost = 0.0;
};

class ActionSelector {
 public:
  virtual ~ActionSelector() = default;
  virtual const char* name() const = 0;
  // Whether the sequencer asks again while an action runs (and pre-empts it when another wins,
  // Fig 4.5), or only when it ends or fails (the fixed-order baseline of §4.2).
  virtual bool revises_while_running() const = 0;
  // `candidates` come from GenerateActions (goal order). nullopt when there are none.
  // `open_goals` are those the candidates were generated from.
  virtual std::optional<ActionChoice> Select(std::span<const TaskAction> candidates,
                                             const std::optional<TaskAction>& current, const Hands& hands,
                                             std::span<const TaskGoal> open_goals, const ActionCostFn& cost) = 0;
};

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

// Made per trial; prepared (parameters parsed) once per scenario.
// `leg` rates the later legs of a completion (ActionRating::kCompletion); selectors that do not
// need it ignore it.
using ActionSelectorMaker = std::function<std::unique_ptr<ActionSelector>(LegCostFn leg)>;
using ActionSelectorFactory = std::function<ActionSelectorMaker(const ConfigNode& params)>;
// The action selectors: `opportunistic` and `fixed_order` (action_selector.cpp) and any a
// program adds.
Registry<ActionSelectorFactory>& ActionSelectors();
// `action_selector: NAME` or `{type: NAME, ...parameters}`.
ActionSelectorMaker PrepareActionSelector(const ConfigNode& node);

}  // namespace hrisim
