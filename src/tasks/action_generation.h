// Action generation for pick-and-place goals (thesis Listing 4.1 lines 4–11, Listing 5.1):
// from the open goals and what the hands hold, the atomic actions that could come next.
#pragma once

#include <span>
#include <vector>

#include "tasks/task_types.h"

namespace hrisim {

// For each open goal AT(x, y), in goal order:
//   - the robot carries x            → place x at y;
//   - else the hands are free for x  → pick x where it is (a two-handed item needs both hands);
// and while the robot carries several items only the place actions ("dropping either at its
// target locations", §4.1.6). Goals are skipped when the hands cannot serve them yet.
std::vector<TaskAction> GenerateActions(std::span<const TaskGoal> open_goals, const Hands& hands);

}  // namespace hrisim
