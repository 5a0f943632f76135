#include "nav/conflict.h"

#include "nav/path.h"

namespace hrisim {

std::vector<Vec2> ImmediateOccupancyPath(const std::vector<Vec2>& remaining_m, double length_m) {
  return SubPath(remaining_m, 0.0, length_m);
}

bool InConflict(const std::vector<Vec2>& occupancy_path_m, double robot_radius_m, Vec2 agent_m,
                double agent_radius_m) {
  return DistanceToPath(occupancy_path_m, agent_m) < robot_radius_m + agent_radius_m;
}

Conflict ClassifyConflict(const std::vector<Vec2>& remaining_m, Vec2 goal_m, double robot_radius_m,
                          std::span<const HumanEstimate> agents, const ConflictConfig& config) {
  Conflict worst;
  const auto rank = [](ConflictKind k) {
    switch (k) {
      case ConflictKind::kGoal: return 3;
      case ConflictKind::kPath: return 2;
      case ConflictKind::kPotentialFuture: return 1;
      case ConflictKind::kNone: return 0;
    }
    return 0;
  };
  const std::vector<Vec2> t_l = ImmediateOccupancyPath(remaining_m, config.occupancy_length_m);
  // An occupied goal only blocks once it lies on the immediate occupancy path: far away, the
  // occupant may well leave before the robot arrives (E2's robots start on each other's goals).
  const bool goal_near = PathLength(remaining_m) <= config.occupancy_length_m;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const HumanEstimate& a = agents[i];
    ConflictKind kind = ConflictKind::kNone;
    if (goal_near && (a.position_m - goal_m).norm() < robot_radius_m + a.radius_m) {
      kind = ConflictKind::kGoal;
    } else if (InConflict(t_l, robot_radius_m, a.position_m, a.radius_m)) {
      kind = ConflictKind::kPath;
    } else if (a.moving()) {
      for (double t = config.step_s; t <= config.horizon_s + 1e-9; t += config.step_s) {
        if (InConflict(t_l, robot_radius_m, a.position_m + t * a.velocity_mps, a.radius_m)) {
          kind = ConflictKind::kPotentialFuture;
          break;
        }
      }
    }
    if (rank(kind) > rank(worst.kind)) worst = {kind, static_cast<int>(i)};
  }
  return worst;
}

}  // namespace hrisim
