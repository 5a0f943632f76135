// The static geometry as wall segments for crowd models (docs/crowds.md#obstacles): the world's
// base-blocking geoms rasterized by RasterizeStatic (the occupancy grid's rasterization, no
// inflation), their cell boundaries facing free floor merged into straight segments, each with
// the normal pointing to the free side. The social force model repels from the nearest point
// of each segment (Helbing & Molnár 1995's wall term); ORCA makes an obstacle line of it.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "common/types.h"
#include "planning/grid.h"

namespace hrisim {

struct WallSegment {
  Vec2 a_m = Vec2::Zero();
  Vec2 b_m = Vec2::Zero();
  Vec2 normal = Vec2::UnitY();  // towards the free side
};

class ObstacleSegments {
 public:
  ObstacleSegments() = default;
  // From an obstacle layer (cells where geometry is); boundaries facing free or off-map cells.
  explicit ObstacleSegments(const OccupancyGrid& grid, double bucket_m = 1.0, double max_range_m = 3.0);
  // The world's static geometry at cell_size_m (empty when the world has none).
  static ObstacleSegments FromWorld(const mjModel* m, double cell_size_m = 0.05, double max_range_m = 3.0);

  // Segments that may lie within range_m (≤ max_range_m) of p, with their closest points; only
  // segments p is on the free side of.
  void Near(Vec2 p_m, double range_m, std::vector<Vec2>* closest_m) const;
  // The same segments themselves (indices into segments()), for models that need the whole
  // segment (the power law's time to collision with it).
  void NearSegments(Vec2 p_m, double range_m, std::vector<int>* indices) const;
  const std::vector<WallSegment>& segments() const { return segments_; }
  double max_range_m() const { return max_range_m_; }

 private:
  std::vector<WallSegment> segments_;
  Vec2 origin_m_ = Vec2::Zero();
  double bucket_m_ = 1.0, max_range_m_ = 3.0;
  int width_ = 0, height_ = 0;
  std::vector<std::vector<int>> buckets_;  // per bucket: segments within max_range_m of it
};

// The static geometry that blocks a base (RasterizeStatic's choice of geoms) as counter-clockwise
// convex polygons, each footprint exactly (a disc or a capsule's rounded ends as the
// circumscribed polygon of `circle_sides` sides, so conservative): ORCA's obstacles
// (crowd/orca.h, RVO2's representation). Empty when the world has none.
std::vector<std::vector<Vec2>> StaticObstaclePolygons(const mjModel* m, int circle_sides = 16);

// The point of segment [a, b] closest to p.
Vec2 ClosestOnSegment(Vec2 a_m, Vec2 b_m, Vec2 p_m);

}  // namespace hrisim
