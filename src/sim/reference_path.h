// The reference an agent's driven path is compared with (docs/metrics.md#efficiency): the
// shortest collision-free path through its goals in the static map, for its radius, and the
// rotation that path needs. Computed once per configuration, when the scenario is loaded.
#pragma once

#include <limits>
#include <vector>

#include "common/types.h"
#include "planning/grid.h"

namespace hrisim {

struct ReferencePath {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double length_m = kNaN;      // NaN: no goal, or not reachable in the static map
  double rotation_rad = kNaN;  // |turn to the first leg| + Σ |turns between legs|
  std::vector<Vec2> points;    // start, corners, goals
};

// True when every point of the segment is in a free cell (`occupied` = 0) or off the map
// (cells off the map are open floor), checked at a quarter of a cell.
bool SegmentFree(const OccupancyGrid& grid, Vec2 a_m, Vec2 b_m);

// Shortest path from start through every waypoint in order on `grid`: per leg the straight
// segment when it is free, else Theta* over the 8-connected free cells (any-angle: a cell's
// parent may be any cell in free sight), shortened by pulling the string (each corner dropped
// while the segment past it stays free). The grid must cover
// start and waypoints; a start in an occupied cell (parked against a wall) may leave it.
ReferencePath ShortestPath(const OccupancyGrid& grid, const Pose2& start, const std::vector<Vec2>& waypoints);

// |turn from start_yaw to the first segment| + Σ |turns between segments| of a polyline.
double PolylineRotation(const std::vector<Vec2>& points, double start_yaw_rad);

}  // namespace hrisim
