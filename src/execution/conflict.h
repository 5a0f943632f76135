// Conflict geometry of the local planner (thesis §3.2.4, Eq. 3.1–3.3, Fig 3.8).
#pragma once

#include <span>
#include <vector>

#include "common/types.h"
#include "planning/human_estimate.h"

namespace hrisim {

// Eq. 3.1: the first l metres of the remaining path, from the robot's projection onto it.
// `remaining_m` starts at the robot's projection (PathFollower::Remaining).
std::vector<Vec2> ImmediateOccupancyPath(const std::vector<Vec2>& remaining_m, double length_m);

// Eq. 3.2–3.3: the agent's disc D(p, r) intersects the area of conflict A_c(T_l, r_robot), i.e.
// the agent's centre is closer than r_robot + r_agent to T_l.
bool InConflict(const std::vector<Vec2>& occupancy_path_m, double robot_radius_m, Vec2 agent_m, double agent_radius_m);

enum class ConflictKind {
  kNone,
  kGoal,             // Fig 3.8a: the agent occupies the goal, which lies on the occupancy path
  kPath,             // Fig 3.8b: the agent's disc lies on the immediate occupancy path
  kPotentialFuture,  // Fig 3.8c: projected linearly, the agent enters A_c within the horizon
};

struct ConflictConfig {
  double occupancy_length_m = 1.2;  // l ≥ d_social + d_stop; 1.2 m in the thesis' E2 (§3.2.4.3)
  double horizon_s = 3.0;           // linear projection of the others for potential conflicts
  double step_s = 0.25;
};

struct Conflict {
  ConflictKind kind = ConflictKind::kNone;
  int agent = -1;  // index into the agents span
};

// Which side of a moving human a plan passes (Fig 3.18: first in front of the interferer, later
// behind it). Relative to the moving human nearest to the plan's start: where the plan first
// crosses the line through the human along its velocity, ahead of the human (kFront: it would
// cross the human's projected path before the human gets there) or behind it (kBehind). kNone
// when no human moves or the plan does not cross that line.
enum class PassingSide { kNone = 0, kFront = 1, kBehind = -1 };
PassingSide PlanPassingSide(const std::vector<Vec2>& path_m, std::span<const HumanEstimate> humans);
const char* PassingSideName(PassingSide side);  // "front", "behind", "none"

// The most severe conflict (goal > path > potential future) with any of `agents`.
Conflict ClassifyConflict(const std::vector<Vec2>& remaining_m, Vec2 goal_m, double robot_radius_m,
                          std::span<const HumanEstimate> agents, const ConflictConfig& config);

}  // namespace hrisim
