// Polyline helpers shared by the local planner: arc length, projection, sub-paths.
#pragma once

#include <vector>

#include "common/types.h"

namespace hrisim {

struct PathProjection {
  std::size_t segment = 0;  // index of the segment's first point
  double s_m = 0.0;         // arc length from path[0] to the projection
  Vec2 point_m = Vec2::Zero();
  double distance_m = 0.0;  // from the query point to the path
};

double PathLength(const std::vector<Vec2>& path_m);
// Closest point of the polyline to p; searching from segment `from` on (paths are followed
// forwards, so the robot never projects back onto a part it has passed).
PathProjection ProjectOntoPath(const std::vector<Vec2>& path_m, Vec2 p_m, std::size_t from = 0);
// Point at arc length s_m (clamped to the ends).
Vec2 PointAtArcLength(const std::vector<Vec2>& path_m, double s_m);
// The part of the path between arc lengths [s0, s1], including both end points.
std::vector<Vec2> SubPath(const std::vector<Vec2>& path_m, double s0_m, double s1_m);
// Distance from p to the polyline.
double DistanceToPath(const std::vector<Vec2>& path_m, Vec2 p_m);
// Largest distance from any point of `a` to the polyline `b` (a one-sided Hausdorff distance).
double MaxDeviation(const std::vector<Vec2>& a_m, const std::vector<Vec2>& b_m);

}  // namespace hrisim
