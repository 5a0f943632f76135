// The action-selector family (thesis §4.1.6): which action next. Chosen by name from the
// scenario; the built-in ones are in this folder, one file each, registered in builtin.cpp:
// the human-aware, cost-based selector of Listing 4.1 (opportunistic.h) and the baseline of §4.2
// that keeps the plan's fixed order (fixed_order.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>

#include "common/config.h"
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

// Made per trial; prepared (parameters parsed) once per scenario.
// `leg` rates the later legs of a completion (ActionRating::kCompletion); selectors that do not
// need it ignore it.
using ActionSelectorMaker = std::function<std::unique_ptr<ActionSelector>(LegCostFn leg)>;
using ActionSelectorFactory = std::function<ActionSelectorMaker(const ConfigNode& params)>;
}  // namespace hrisim
