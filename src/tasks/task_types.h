// The vocabulary of chapter 4's pick-and-place tasks (thesis §4.1.6): goals AT(item, location),
// the robot's two idealized hands, and the atomic pick / place actions that serve a goal.
#pragma once

#include <array>
#include <string>

#include "common/types.h"

namespace hrisim {

// A place where the base stands to act: an approach pose in front of a surface.
struct TaskLocation {
  std::string name;  // the label in observed sequences (Fig 4.8: "A", "B", "G")
  Pose2 approach;    // base pose; yaw faces the surface
};

// Where an item is put down: its bottom centre on the supporting surface.
struct PlacePoint {
  Vec2 position_m = Vec2::Zero();
  double z_m = 0.0;  // surface height
  double yaw_rad = 0.0;
};

// AT(item, to): `item` should rest at `place` (§4.1.6). The prototype's plans are assumed
// correct and feasible: the item is graspable from `from` and placeable at `to`.
struct TaskGoal {
  int id = -1;    // unique within a sequencer; also the goal's order in the plan
  int item = -1;  // index into World::items()
  std::string item_name;
  bool needs_both_hands = false;  // a plate (§4.3, Listing 5.1 line 32; docs/models.md#grippers)
  TaskLocation from;              // where the item is picked
  TaskLocation to;                // where it is placed
  PlacePoint place;
};

// Two hands, one item each; a two-handed item occupies both (Listing 5.1; docs/models.md#grippers).
struct Hands {
  static constexpr int kEmpty = -1;
  std::array<int, 2> item = {kEmpty, kEmpty};  // World::items() index per hand

  bool Carries(int it) const { return item[0] == it || item[1] == it; }
  int FreeCount() const { return (item[0] == kEmpty) + (item[1] == kEmpty); }
  // Distinct items held (a plate in both hands counts once).
  int CarriedCount() const {
    if (item[0] != kEmpty && item[0] == item[1]) return 1;
    return (item[0] != kEmpty) + (item[1] != kEmpty);
  }
  bool CanTake(bool both_hands) const { return FreeCount() >= (both_hands ? 2 : 1); }
  // Puts `it` into the free hand(s); false when they are not free.
  bool Take(int it, bool both_hands);
  // Empties the hands holding `it`; false when it is not held.
  bool Release(int it);
};

enum class ActionKind { kPick, kPlace };
const char* ActionKindName(ActionKind k);

// An atomic action {item, location, goal} of Listing 4.1: the base first drives to `pose`.
struct TaskAction {
  ActionKind kind = ActionKind::kPick;
  int goal = -1;  // TaskGoal::id it serves
  int item = -1;
  std::string location;  // label of where it happens
  Pose2 pose;            // approach pose

  // Same action = same kind for the same goal (Listing 4.1 line 18 "action != currentAction").
  bool operator==(const TaskAction& o) const { return kind == o.kind && goal == o.goal; }
};

inline bool Hands::Take(int it, bool both_hands) {
  if (!CanTake(both_hands)) return false;
  for (int& h : item)
    if (h == kEmpty) {
      h = it;
      if (!both_hands) return true;
    }
  return true;
}

inline bool Hands::Release(int it) {
  bool held = false;
  for (int& h : item)
    if (h == it) {
      h = kEmpty;
      held = true;
    }
  return held;
}

inline const char* ActionKindName(ActionKind k) { return k == ActionKind::kPick ? "pick" : "place"; }

}  // namespace hrisim
