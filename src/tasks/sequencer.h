// The sequencer layer (thesis §4.1.6, Fig 4.5 and the loop listed beside it; Listing 5.2): keeps
// the set of open goals AT(item, location), which the layer above may change at any time, and
// in every cycle asks the action selector for the action to run, pre-empting the running one
// when a different action wins. States IDLE (no goals), EXECUTING, FAILURE (until reset).
//
// The sequencer does not move anything: the process modules (the robot controller: navigation
// and grippers) run the action it decides on and report back success or failure.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tasks/action_generation.h"
#include "tasks/action_selectors/action_selector.h"

namespace hrisim {

enum class SequencerState { kIdle, kExecuting, kFailure };
const char* SequencerStateName(SequencerState s);

struct SequencerConfig {
  // Opportunistic (§4.1.6): every cycle re-runs the selector and pre-empts the running action
  // when another wins. false: the baseline's early commitment (§4.2), a new selection only
  // once the running action has ended, so decisions are revised only on failure.
  bool reselect_while_running = true;
};

// What the process modules are to do after a cycle.
struct SequencerDecision {
  enum class Kind {
    kNone,      // nothing to do (idle, failed, or no action can be generated)
    kContinue,  // keep running choice->action
    kStart,     // start choice->action; nothing was running
    kPreempt,   // stop the running action and start choice->action (an intention switch)
    kStop,      // stop the running action; nothing replaces it
  };
  Kind kind = Kind::kNone;
  std::optional<ActionChoice> choice;
};

// monitors.notifyComplete / notifyFail of the listing: how the layer above hears of its goals.
struct GoalMonitor {
  std::function<void(const TaskGoal&)> completed;
  std::function<void(const TaskGoal&, const std::string& why)> failed;
};

class Sequencer {
 public:
  Sequencer(std::unique_ptr<ActionSelector> selector, SequencerConfig config = {});

  // eventhandler.readGoals: the open-goal set may change while the sequencer runs.
  void AddGoal(TaskGoal goal);
  // Withdraws a goal; if the running action served it, that action is dropped (kStop next cycle).
  bool RemoveGoal(int goal_id);
  void set_monitor(GoalMonitor monitor) { monitor_ = std::move(monitor); }

  // One iteration of the loop. `arms_busy`: a pick or place is under way and may not be
  // interrupted (Listing 5.2's b21-arms-busy valve); the running action then continues.
  SequencerDecision Cycle(const Hands& hands, const ActionCostFn& cost, bool arms_busy = false);

  // Process-module reports about the running action. A place that succeeds achieves its goal
  // (checkGoal), which is removed and reported complete; a failure moves to FAILURE.
  void ActionSucceeded();
  void ActionFailed(const std::string& why);
  // eventhandler.readReset: FAILURE → IDLE; the goals stay open.
  void Reset();

  SequencerState state() const { return state_; }
  const std::optional<TaskAction>& current() const { return current_; }
  const std::vector<TaskGoal>& open_goals() const { return goals_; }
  const ActionSelector& selector() const { return *selector_; }
  int preemptions() const { return preemptions_; }  // intention switches
  int failures() const { return failures_; }

 private:
  const TaskGoal* FindGoal(int id) const;

  std::unique_ptr<ActionSelector> selector_;
  SequencerConfig config_;
  GoalMonitor monitor_;
  std::vector<TaskGoal> goals_;  // open goals, in the order added (the plan's order)
  SequencerState state_ = SequencerState::kIdle;
  std::optional<TaskAction> current_;
  bool current_dropped_ = false;
  int preemptions_ = 0;
  int failures_ = 0;
};

}  // namespace hrisim
