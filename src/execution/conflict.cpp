#include "execution/conflict.h"

#include "common/geometry.h"

namespace hrisim {

std::vector<Vec2> ImmediateOccupancyPath(const std::vector<Vec2>& remaining_m, double length_m) {
  return SubPath(remaining_m, 0.0, length_m);
}

bool InConflict(const std::vector<Vec2>& occupancy_path_m, double robot_radius_m, Vec2 agent_m, double agent_radius_m) {
  return DistanceToPath(occupancy_path_m, agent_m) < robot_radius_m + agent_radius_m;
}

PassingSide PlanPassingSide(const std::vector<Vec2>& path, std::span<const HumanEstimate> humans) {
  if (path.size() < 2) return PassingSide::kNone;
  const HumanEstimate* nearest = nullptr;
  for (const HumanEstimate& h : humans) {
    if (h.moving() &&
        (!nearest || (h.position_m - path.front()).squaredNorm() < (nearest->position_m - path.front()).squaredNorm()))
      nearest = &h;
  }
  if (!nearest) return PassingSide::kNone;
  const Vec2 u = nearest->velocity_mps.normalized();
  // Signed distance of p from the human's line (left of its motion > 0).
  const auto side = [&](Vec2 p) {
    const Vec2 r = p - nearest->position_m;
    return u.x() * r.y() - u.y() * r.x();
  };
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double a = side(path[i - 1]), b = side(path[i]);
    if ((a > 0) == (b > 0) || a == b) continue;
    const Vec2 c = path[i - 1] + (a / (a - b)) * (path[i] - path[i - 1]);
    return (c - nearest->position_m).dot(u) >= 0.0 ? PassingSide::kFront : PassingSide::kBehind;
  }
  return PassingSide::kNone;
}

const char* PassingSideName(PassingSide side) {
  switch (side) {
    case PassingSide::kFront:
      return "front";
    case PassingSide::kBehind:
      return "behind";
    case PassingSide::kNone:
      return "none";
  }
  return "?";
}

Conflict ClassifyConflict(const std::vector<Vec2>& remaining_m, Vec2 goal_m, double robot_radius_m,
                          std::span<const HumanEstimate> agents, const ConflictConfig& config) {
  Conflict worst;
  const auto rank = [](ConflictKind k) {
    switch (k) {
      case ConflictKind::kGoal:
        return 3;
      case ConflictKind::kPath:
        return 2;
      case ConflictKind::kPotentialFuture:
        return 1;
      case ConflictKind::kNone:
        return 0;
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
