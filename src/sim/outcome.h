// How a trial and each agent in it ended, as types (docs/architecture.md "Trial outcomes"); the
// names are what trials.csv and summary.csv write, in this order.
#pragma once

#include <array>
#include <optional>
#include <ostream>
#include <string_view>

namespace hrisim {

enum class TrialOutcome {
  kSuccess,   // every agent with a goal reached it
  kTimeout,   // timing.timeout_s passed first
  kDeadlock,  // no robot with an open goal made progress within timing.deadlock_window_s
  kNoPath,    // a robot's planner found no path to its goal for its fail_timeout_s
  kError,     // an exception or a MuJoCo instability; the message says which
};
inline constexpr std::array<TrialOutcome, 5> kTrialOutcomes = {TrialOutcome::kSuccess, TrialOutcome::kTimeout,
                                                               TrialOutcome::kDeadlock, TrialOutcome::kNoPath,
                                                               TrialOutcome::kError};

constexpr std::string_view TrialOutcomeName(TrialOutcome o) {
  switch (o) {
    case TrialOutcome::kSuccess:
      return "success";
    case TrialOutcome::kTimeout:
      return "timeout";
    case TrialOutcome::kDeadlock:
      return "deadlock";
    case TrialOutcome::kNoPath:
      return "no_path";
    case TrialOutcome::kError:
      return "error";
  }
  return "?";
}

inline std::optional<TrialOutcome> ParseTrialOutcome(std::string_view name) {
  for (TrialOutcome o : kTrialOutcomes)
    if (TrialOutcomeName(o) == name) return o;
  return std::nullopt;
}

enum class AgentOutcome {
  kReached,     // reached its last goal
  kNotReached,  // has a goal it did not reach
  kNoGoal,      // has nothing to reach (a script without moves, a person standing)
};

constexpr std::string_view AgentOutcomeName(AgentOutcome o) {
  switch (o) {
    case AgentOutcome::kReached:
      return "reached";
    case AgentOutcome::kNotReached:
      return "not_reached";
    case AgentOutcome::kNoGoal:
      return "no_goal";
  }
  return "?";
}

inline std::ostream& operator<<(std::ostream& os, TrialOutcome o) { return os << TrialOutcomeName(o); }
inline std::ostream& operator<<(std::ostream& os, AgentOutcome o) { return os << AgentOutcomeName(o); }

}  // namespace hrisim
