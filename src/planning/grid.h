// The planning grid over the floor (thesis §2.5; docs/models.md#occupancy-grid): cells of size ε marked blocked where
// the robot base cannot be, built from the world's static MJCF geometry.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/types.h"

namespace hrisim {

// Integer cell coordinates; (0, 0) is the cell whose lower-left corner is the grid origin.
struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell&) const = default;
};

// Row-major grid, index = y * width + x. Three layers of the same size:
struct OccupancyGrid {
  Vec2 origin_m = Vec2::Zero();  // world position of the lower-left corner of cell (0, 0)
  double cell_size_m = 0.15;     // ε
  int width = 0;                 // cells along x
  int height = 0;                // cells along y
  // 1 where the robot's centre may not be: within inflation_m of a base-blocking footprint.
  std::vector<uint8_t> occupied;
  // 1 where base-blocking geometry touches the cell (no inflation): for pictures.
  std::vector<uint8_t> obstacle;
  // 1 where geometry tall enough to hide the robot from a person touches the cell: hidden zones
  // test line of sight against this layer, not against the inflated one, or walls would hide
  // the strip of floor in front of them.
  std::vector<uint8_t> occluding;

  int num_cells() const { return width * height; }
  int Index(Cell c) const { return c.y * width + c.x; }
  Cell CellOf(int index) const { return {index % width, index / width}; }
  bool Contains(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
};

// World → cell. Returns false (and leaves *out untouched) when p is off the map: callers must
// say "off the map" instead of silently planning from the border cell (nav2's worldToMap).
bool WorldToCell(const OccupancyGrid& grid, Vec2 p_m, Cell* out);
Vec2 CellCenter(const OccupancyGrid& grid, Cell c);

// Calls visit(cell) for each cell strictly between the cells of from_m and to_m, in order along
// the segment (exact traversal, Amanatides & Woo 1987; cells may be off the map); stops and
// returns false as soon as visit returns false.
template <typename Visit>
bool TraverseSegment(const OccupancyGrid& grid, Vec2 from_m, Vec2 to_m, Visit&& visit) {
  const Vec2 a = (from_m - grid.origin_m) / grid.cell_size_m;
  const Vec2 b = (to_m - grid.origin_m) / grid.cell_size_m;
  int x = static_cast<int>(std::floor(a.x()));
  int y = static_cast<int>(std::floor(a.y()));
  const int x_end = static_cast<int>(std::floor(b.x()));
  const int y_end = static_cast<int>(std::floor(b.y()));
  const Vec2 d = b - a;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = d.x() > 0 ? 1 : -1;
  const int step_y = d.y() > 0 ? 1 : -1;
  double t_max_x = d.x() != 0.0 ? ((step_x > 0 ? x + 1 : x) - a.x()) / d.x() : kInf;
  double t_max_y = d.y() != 0.0 ? ((step_y > 0 ? y + 1 : y) - a.y()) / d.y() : kInf;
  const double t_delta_x = d.x() != 0.0 ? std::abs(1.0 / d.x()) : kInf;
  const double t_delta_y = d.y() != 0.0 ? std::abs(1.0 / d.y()) : kInf;
  const int steps = std::abs(x_end - x) + std::abs(y_end - y);
  for (int i = 0; i < steps; ++i) {
    if (t_max_x < t_max_y) {
      x += step_x;
      t_max_x += t_delta_x;
    } else {
      y += step_y;
      t_max_y += t_delta_y;
    }
    if (x == x_end && y == y_end) break;
    if (!visit(Cell{x, y})) return false;
  }
  return true;
}

// True unless an `occluding` cell lies strictly between the cells of from_m and to_m. Cells off
// the map do not occlude.
bool LineOfSight(const OccupancyGrid& grid, Vec2 from_m, Vec2 to_m);
// Whether an `occluding` cell lies within range_m of c (by cell box, padded by two cells): when
// not, every LineOfSight from c to a point within range_m is clear (the traversal stays in the
// box of its end cells).
bool OccludingNear(const OccupancyGrid& grid, Vec2 c_m, double range_m);

// An empty (all free) grid covering [min_m, max_m]; for tests and synthetic worlds.
OccupancyGrid MakeEmptyGrid(Vec2 min_m, Vec2 max_m, double cell_size_m);

struct Bounds2 {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();
};

struct GridConfig {
  double cell_size_m = 0.15;          // ε; E1 uses 15 cm (docs/models.md#occupancy-grid)
  double inflation_m = kB21Radius_m;  // robot radius: B21 base diameter 0.52 m (docs/models.md#b21)
  // Geometry blocks the base when its vertical extent overlaps [min, max]: floor decals below
  // 1 cm and lamps above 2 m do not; a table top at 0.75 m does (the B21 is ≈ 1.2 m tall).
  double min_blocking_height_m = 0.01;
  double max_blocking_height_m = 2.0;
  // Base-blocking geometry whose top is at least this high hides the robot from a person
  // (hidden zones, Fig 2.11c). A counter at 0.9 m leaves a B21's upper body visible.
  double min_occluding_height_m = 1.0;
  // Geoms with contype = conaffinity = 0 are visual only (markers); the robot drives through them.
  bool include_visual_only = false;
  // Default: the bounding box of the rasterized geometry's footprints.
  std::optional<Bounds2> bounds;
};

// Floor footprint of one geom: the convex polygon `hull` (CCW; 1 or 2 points allowed) grown by
// `radius_m`, plus the geom's vertical extent.
struct Footprint {
  std::vector<Vec2> hull;
  double radius_m = 0.0;
  double z_min_m = 0.0;
  double z_max_m = 0.0;
};

// One static geom as RasterizeStatic sees it (the kinds and bodies it describes below).
struct StaticGeomFootprint {
  int geom = -1;
  Footprint footprint;
  bool visual_only = false;  // contype = conaffinity = 0
};

// Every static geom's footprint (at qpos0; static bodies do not move), visual-only ones
// included: the grid's obstacles, and the top-down map of the results browser.
std::vector<StaticGeomFootprint> StaticFootprints(const mjModel* m);

// The distance from p to the nearest static geometry that blocks a base (RasterizeStatic's
// choice of geoms with cfg's heights; 0 inside it, infinity when there is none): where a person
// may be placed (docs/crowds.md#placement).
double StaticClearance(const std::vector<StaticGeomFootprint>& footprints, Vec2 p_m,
                       const GridConfig& cfg = GridConfig());

// Rasterizes the static geometry analytically: geoms of bodies welded to the world (body 0 and
// jointless, non-mocap descendants, which is how furniture is usually written), except planes
// and height fields. Every geom becomes an exact floor footprint "convex polygon ⊕ disc":
// box / mesh → convex hull of its projected vertices; sphere → disc; capsule → projected
// segment ⊕ disc; upright cylinder → disc; tilted cylinder → hull of circumscribed rim
// polygons; ellipsoid → its oriented bounding box (both conservative). A cell is occupied if
// its centre is within inflation_m of a footprint. Measured ≈ 10× faster than downward ray
// casting, and exact. Throws std::invalid_argument if there is nothing to bound the map.
OccupancyGrid RasterizeStatic(const mjModel* m, const GridConfig& cfg = {});

// The 16-neighbourhood of Fig 2.10a (8 neighbours + 8 knight moves), ordered counter-clockwise
// by angle starting at +x. The angles are not uniform, but the order is: a turn from k to j is
// ≤ 90° exactly when their circular index distance is ≤ 4. The even indices form the
// 8-neighbourhood.
inline constexpr int kNumDirections = 16;
inline constexpr std::array<std::array<int, 2>, kNumDirections> kNeighborOffsets = {{
    {1, 0},
    {2, 1},
    {1, 1},
    {1, 2},
    {0, 1},
    {-1, 2},
    {-1, 1},
    {-2, 1},
    {-1, 0},
    {-2, -1},
    {-1, -1},
    {-1, -2},
    {0, -1},
    {1, -2},
    {1, -1},
    {2, -1},
}};
// Which of those the search may use (Fig 2.10): 8; all 16; or, except when leaving the start
// cell, only the 9 whose turn from the incoming edge is ≤ 90° (Fig 2.10b, ContextCost §3.3.3).
// The thesis counts "10 of 16"; the ≤ 90° rule it states admits 9 for every incoming direction
// (straight, ±26.6°, ±45°, ±63.4°, ±90°), and we follow the rule.
enum class Neighborhood { kEight, kSixteen, kForwardSixteen };
inline bool IsKnightMove(int direction) { return direction % 2 == 1; }
// Unit vector of direction k.
Vec2 DirectionVector(int direction);

}  // namespace hrisim
