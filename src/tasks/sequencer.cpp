#include "tasks/sequencer.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hrisim {

const char* SequencerStateName(SequencerState s) {
  switch (s) {
    case SequencerState::kIdle:
      return "idle";
    case SequencerState::kExecuting:
      return "executing";
    case SequencerState::kFailure:
      return "failure";
  }
  return "?";
}

Sequencer::Sequencer(std::unique_ptr<ActionSelector> selector, SequencerConfig config)
    : selector_(std::move(selector)), config_(config) {
  if (!selector_) throw std::invalid_argument("Sequencer: selector is null");
}

void Sequencer::AddGoal(TaskGoal goal) {
  if (FindGoal(goal.id)) throw std::invalid_argument("Sequencer: duplicate goal id " + std::to_string(goal.id));
  goals_.push_back(std::move(goal));
}

bool Sequencer::RemoveGoal(int goal_id) {
  const auto it = std::find_if(goals_.begin(), goals_.end(), [&](const TaskGoal& g) { return g.id == goal_id; });
  if (it == goals_.end()) return false;
  goals_.erase(it);
  if (current_ && current_->goal == goal_id) {
    current_.reset();
    current_dropped_ = true;
  }
  return true;
}

const TaskGoal* Sequencer::FindGoal(int id) const {
  for (const TaskGoal& g : goals_)
    if (g.id == id) return &g;
  return nullptr;
}

SequencerDecision Sequencer::Cycle(const Hands& hands, const ActionCostFn& cost, bool arms_busy) {
  using Kind = SequencerDecision::Kind;
  if (state_ == SequencerState::kFailure) return {};  // remain until reset
  const bool dropped = std::exchange(current_dropped_, false);
  if (state_ == SequencerState::kIdle) {
    if (goals_.empty()) return {dropped ? Kind::kStop : Kind::kNone, std::nullopt};
    state_ = SequencerState::kExecuting;
  }
  if (goals_.empty()) {
    state_ = SequencerState::kIdle;
    current_.reset();
    return {dropped ? Kind::kStop : Kind::kNone, std::nullopt};
  }
  if (current_ && (arms_busy || !config_.reselect_while_running))
    return {Kind::kContinue, ActionChoice{*current_, std::numeric_limits<double>::quiet_NaN()}};

  const std::vector<TaskAction> candidates = GenerateActions(goals_, hands);
  std::optional<ActionChoice> choice = selector_->Select(candidates, current_, hands, goals_, cost);
  if (!choice) {
    const bool was_running = current_.has_value() || dropped;
    current_.reset();
    return {was_running ? Kind::kStop : Kind::kNone, std::nullopt};
  }
  if (current_ && choice->action == *current_) return {Kind::kContinue, choice};
  const bool switching = current_.has_value();
  if (switching) ++preemptions_;  // processmodules.preemptAction(currentAction)
  current_ = choice->action;
  return {switching || dropped ? Kind::kPreempt : Kind::kStart, choice};
}

void Sequencer::ActionSucceeded() {
  if (!current_) return;
  const TaskAction done = *current_;
  current_.reset();
  if (done.kind != ActionKind::kPlace) return;
  const auto it = std::find_if(goals_.begin(), goals_.end(), [&](const TaskGoal& g) { return g.id == done.goal; });
  if (it == goals_.end()) return;
  const TaskGoal goal = *it;
  goals_.erase(it);
  if (monitor_.completed) monitor_.completed(goal);
  if (goals_.empty()) state_ = SequencerState::kIdle;
}

void Sequencer::ActionFailed(const std::string& why) {
  ++failures_;
  state_ = SequencerState::kFailure;
  if (current_) {
    if (const TaskGoal* g = FindGoal(current_->goal); g && monitor_.failed) monitor_.failed(*g, why);
  }
  current_.reset();
}

void Sequencer::Reset() {
  if (state_ == SequencerState::kFailure) state_ = SequencerState::kIdle;
}

}  // namespace hrisim
