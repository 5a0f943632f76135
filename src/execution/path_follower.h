// Waypoint follower (thesis §3.2.4, §3.3.1; docs/models.md#path-follower): turn towards the next waypoint, then drive
// forward; no sideways or backward motion. While driving it steers by pure pursuit on a point
// ahead on the path: a heading PD law on grid paths made the base wobble ±2° at 0.5 m/s.
#pragma once

#include <vector>

#include "common/types.h"

namespace hrisim {

struct PathFollowerConfig {
  double waypoint_tolerance_m = 0.05;  // §3.3.1: waypoints followed with a tolerance of 5 cm
  // The "next waypoint" is the point this far ahead along the path from the robot's projection
  // (grid paths have a waypoint every cell; aiming at each cell centre makes a 15-cm zig-zag),
  // or lookahead_time_s of travel at the current speed, whichever is longer.
  double lookahead_m = 0.3;
  double lookahead_time_s = 1.2;
  double turn_in_place_rad = 0.5;    // heading error above which the robot stops and turns
  double heading_kp = 2.5;           // [1/s], turning in place and at very low speed
  double approach_gain_per_s = 1.0;  // v ≤ gain · remaining distance, to stop at the goal
};

struct FollowCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  bool goal_reached = false;
};

class PathFollower {
 public:
  explicit PathFollower(PathFollowerConfig config = {}) : config_(config) {}
  // A new path restarts the progress along it (replanning).
  void SetPath(std::vector<Vec2> path_m);
  void Clear() { path_.clear(); }
  bool has_path() const { return path_.size() >= 2; }
  const std::vector<Vec2>& path() const { return path_; }
  // Arc length already covered on the current path.
  double progress_m() const { return progress_s_m_; }
  // speed_limit_mps comes from velocity adaptation.
  FollowCommand Compute(const Pose2& pose, double speed_limit_mps);
  // The path ahead of the robot: its projection onto the path, then the rest.
  std::vector<Vec2> Remaining(const Pose2& pose) const;

 private:
  PathFollowerConfig config_;
  std::vector<Vec2> path_;
  std::size_t segment_ = 0;
  double progress_s_m_ = 0.0;
  double last_v_mps_ = 0.0;
};

}  // namespace hrisim
