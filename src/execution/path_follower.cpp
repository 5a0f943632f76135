#include "execution/path_follower.h"

#include <algorithm>
#include <cmath>

#include "common/geometry.h"

namespace hrisim {

void PathFollower::SetPath(std::vector<Vec2> path_m) {
  path_ = std::move(path_m);
  segment_ = 0;
  progress_s_m_ = 0.0;
}

std::vector<Vec2> PathFollower::Remaining(const Pose2& pose) const {
  if (path_.empty()) return {};
  const PathProjection pr = ProjectOntoPath(path_, pose.position(), segment_);
  std::vector<Vec2> out{pr.point_m};
  for (std::size_t i = pr.segment + 1; i < path_.size(); ++i) out.push_back(path_[i]);
  if (out.size() == 1) out.push_back(path_.back());
  return out;
}

FollowCommand PathFollower::Compute(const Pose2& pose, double speed_limit_mps) {
  FollowCommand c;
  if (path_.empty()) return c;
  const Vec2 p = pose.position();
  const Vec2 goal = path_.back();
  const double to_goal = (goal - p).norm();
  if (to_goal < config_.waypoint_tolerance_m) {
    c.goal_reached = true;
    return c;
  }
  const PathProjection pr = ProjectOntoPath(path_, p, segment_);
  segment_ = pr.segment;
  progress_s_m_ = pr.s_m;
  const double total = PathLength(path_);
  // Aim at the look-ahead point, but never past the goal; near the goal aim at the goal itself.
  const double lookahead = std::max(config_.lookahead_m, config_.lookahead_time_s * last_v_mps_);
  Vec2 target = PointAtArcLength(path_, std::min(total, pr.s_m + lookahead));
  if (to_goal < lookahead || (target - p).norm() < config_.waypoint_tolerance_m) target = goal;
  const Vec2 d = target - p;
  const double error = WrapAngle(std::atan2(d.y(), d.x()) - pose.yaw_rad);
  if (std::abs(error) >= config_.turn_in_place_rad) {
    c.omega_radps = config_.heading_kp * error;
    last_v_mps_ = 0.0;
    return c;
  }
  // Slower while still turning, so the robot does not cut corners of the plan.
  const double align = std::cos(error);
  c.v_mps = std::min(speed_limit_mps * align * align, config_.approach_gain_per_s * to_goal);
  // Pure pursuit: the arc through the target point, curvature 2 sin(error) / distance.
  const double pursuit = 2.0 * c.v_mps * std::sin(error) / std::max(d.norm(), 1e-3);
  const double low_speed = config_.heading_kp * error;  // at a standstill the arc gives no turn
  c.omega_radps = std::abs(pursuit) > std::abs(low_speed) || c.v_mps > 0.05 ? pursuit : low_speed;
  last_v_mps_ = c.v_mps;
  return c;
}

}  // namespace hrisim
