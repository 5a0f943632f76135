#include "planning/grid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace hrisim {

bool WorldToCell(const OccupancyGrid& grid, Vec2 p_m, Cell* out) {
  const double fx = (p_m.x() - grid.origin_m.x()) / grid.cell_size_m;
  const double fy = (p_m.y() - grid.origin_m.y()) / grid.cell_size_m;
  // Compare as doubles first: casting a huge or NaN value to int is undefined.
  if (!(fx >= 0.0 && fy >= 0.0 && fx < grid.width && fy < grid.height)) return false;
  out->x = static_cast<int>(fx);
  out->y = static_cast<int>(fy);
  return true;
}

Vec2 CellCenter(const OccupancyGrid& grid, Cell c) {
  return grid.origin_m + grid.cell_size_m * Vec2(c.x + 0.5, c.y + 0.5);
}

OccupancyGrid MakeEmptyGrid(Vec2 min_m, Vec2 max_m, double cell_size_m) {
  if (!(cell_size_m > 0.0) || !(max_m.x() > min_m.x()) || !(max_m.y() > min_m.y())) {
    throw std::invalid_argument("grid bounds [" + std::to_string(min_m.x()) + ", " + std::to_string(max_m.x()) +
                                "] x [" + std::to_string(min_m.y()) + ", " + std::to_string(max_m.y()) +
                                "] with cell size " + std::to_string(cell_size_m) + " m are empty");
  }
  OccupancyGrid grid;
  grid.origin_m = min_m;
  grid.cell_size_m = cell_size_m;
  // The small tolerance keeps a 5.5 m room at 0.05 m from growing a 111th column of rounding.
  grid.width = std::max(1, static_cast<int>(std::ceil((max_m.x() - min_m.x()) / cell_size_m - 1e-9)));
  grid.height = std::max(1, static_cast<int>(std::ceil((max_m.y() - min_m.y()) / cell_size_m - 1e-9)));
  grid.occupied.assign(grid.num_cells(), 0);
  grid.obstacle.assign(grid.num_cells(), 0);
  grid.occluding.assign(grid.num_cells(), 0);
  return grid;
}

bool LineOfSight(const OccupancyGrid& grid, Vec2 from_m, Vec2 to_m) {
  return TraverseSegment(grid, from_m, to_m,
                         [&](Cell c) { return !(grid.Contains(c) && grid.occluding[grid.Index(c)]); });
}

bool OccludingNear(const OccupancyGrid& grid, Vec2 c_m, double range_m) {
  const double eps = grid.cell_size_m;
  const auto lo = [&](double v, double o) { return static_cast<int>(std::floor((v - range_m - o) / eps)) - 2; };
  const auto hi = [&](double v, double o) { return static_cast<int>(std::floor((v + range_m - o) / eps)) + 2; };
  const int x0 = std::max(0, lo(c_m.x(), grid.origin_m.x())),
            x1 = std::min(grid.width - 1, hi(c_m.x(), grid.origin_m.x()));
  const int y0 = std::max(0, lo(c_m.y(), grid.origin_m.y())),
            y1 = std::min(grid.height - 1, hi(c_m.y(), grid.origin_m.y()));
  if (x0 > x1) return false;
  for (int y = y0; y <= y1; ++y) {
    const uint8_t* row = grid.occluding.data() + grid.Index({x0, y});
    if (std::any_of(row, row + (x1 - x0 + 1), [](uint8_t v) { return v != 0; })) return true;
  }
  return false;
}

Vec2 DirectionVector(int direction) {
  const auto& o = kNeighborOffsets[direction];
  return Vec2(o[0], o[1]).normalized();
}

namespace {

double Cross(Vec2 o, Vec2 a, Vec2 b) { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); }

// Andrew's monotone chain; returns CCW hull without repeated end point.
std::vector<Vec2> ConvexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return (a - b).norm() < 1e-12; }), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Distance from p to the convex polygon (0 inside).
double PolygonDistance(Vec2 p, const std::vector<Vec2>& hull) {
  if (hull.size() == 1) return (p - hull[0]).norm();
  if (hull.size() == 2) return PointSegmentDistance(p, hull[0], hull[1]);
  bool inside = true;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i];
    const Vec2 b = hull[(i + 1) % hull.size()];
    if (Cross(a, b, p) < 0.0) inside = false;
    best = std::min(best, PointSegmentDistance(p, a, b));
  }
  return inside ? 0.0 : best;
}

// Static = welded to the world and not carried by a mocap body (mocap bodies have no joints but
// are moved by the simulation, e.g. scripted humans).
bool IsStaticBody(const mjModel* m, int body) {
  if (m->body_weldid[body] != 0) return false;
  for (int b = body; b != 0; b = m->body_parentid[b]) {
    if (m->body_mocapid[b] >= 0) return false;
  }
  return true;
}

Footprint MakeFootprint(const mjModel* m, const mjData* d, int g) {
  const mjtNum* p = d->geom_xpos + 3 * g;
  const mjtNum* R = d->geom_xmat + 9 * g;  // row-major: world = R * local
  const mjtNum* s = m->geom_size + 3 * g;
  const Vec2 c(p[0], p[1]);
  const double axis_zz = R[8];  // z component of the geom's local z axis
  Footprint f;
  double half_z = 0.0;
  auto to_world = [&](double lx, double ly, double lz) {
    return Vec2(p[0] + R[0] * lx + R[1] * ly + R[2] * lz, p[1] + R[3] * lx + R[4] * ly + R[5] * lz);
  };
  auto box_hull = [&](double sx, double sy, double sz) {
    std::vector<Vec2> corners;
    for (int i = 0; i < 8; ++i) {
      corners.push_back(to_world((i & 1 ? sx : -sx), (i & 2 ? sy : -sy), (i & 4 ? sz : -sz)));
    }
    return ConvexHull(std::move(corners));
  };
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      f.hull = {c};
      f.radius_m = s[0];
      half_z = s[0];
      break;
    case mjGEOM_CAPSULE:
      f.hull = ConvexHull({to_world(0, 0, -s[1]), to_world(0, 0, s[1])});
      f.radius_m = s[0];
      half_z = s[0] + s[1] * std::abs(axis_zz);
      break;
    case mjGEOM_CYLINDER: {
      const double az = std::abs(axis_zz);
      half_z = s[1] * az + s[0] * std::sqrt(std::max(0.0, 1.0 - az * az));
      if (az > 1.0 - 1e-9) {
        f.hull = {c};
        f.radius_m = s[0];
      } else {
        // Polygons circumscribing the two rims contain their projections: conservative.
        constexpr int kSides = 32;
        const double r = s[0] / std::cos(kPi / kSides);
        std::vector<Vec2> pts;
        for (int i = 0; i < kSides; ++i) {
          const double a = 2.0 * kPi * i / kSides;
          pts.push_back(to_world(r * std::cos(a), r * std::sin(a), -s[1]));
          pts.push_back(to_world(r * std::cos(a), r * std::sin(a), s[1]));
        }
        f.hull = ConvexHull(std::move(pts));
      }
      break;
    }
    case mjGEOM_ELLIPSOID:
    case mjGEOM_BOX:
      f.hull = box_hull(s[0], s[1], s[2]);
      half_z = std::abs(R[6]) * s[0] + std::abs(R[7]) * s[1] + std::abs(R[8]) * s[2];
      break;
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      std::vector<Vec2> pts;
      double z_lo = std::numeric_limits<double>::infinity();
      double z_hi = -z_lo;
      for (int i = 0; i < m->mesh_vertnum[mesh]; ++i) {
        const float* v = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + i);
        pts.push_back(to_world(v[0], v[1], v[2]));
        const double z = p[2] + R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
        z_lo = std::min(z_lo, z);
        z_hi = std::max(z_hi, z);
      }
      f.hull = ConvexHull(std::move(pts));
      f.z_min_m = z_lo;
      f.z_max_m = z_hi;
      return f;
    }
    default:
      break;  // callers skip the other types
  }
  f.z_min_m = p[2] - half_z;
  f.z_max_m = p[2] + half_z;
  return f;
}

}  // namespace

std::vector<StaticGeomFootprint> StaticFootprints(const mjModel* m) {
  // Static bodies do not depend on qpos, so the kinematics at qpos0 give their world poses.
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(m), mj_deleteData);
  mj_kinematics(m, data.get());
  std::vector<StaticGeomFootprint> out;
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    if (type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER && type != mjGEOM_ELLIPSOID &&
        type != mjGEOM_BOX && type != mjGEOM_MESH) {
      continue;  // planes, height fields
    }
    if (!IsStaticBody(m, m->geom_bodyid[g])) continue;
    out.push_back({g, MakeFootprint(m, data.get(), g), m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0});
  }
  return out;
}

double StaticClearance(const std::vector<StaticGeomFootprint>& footprints, Vec2 p, const GridConfig& cfg) {
  double best = std::numeric_limits<double>::infinity();
  for (const StaticGeomFootprint& g : footprints) {
    const Footprint& f = g.footprint;
    if ((!cfg.include_visual_only && g.visual_only) || f.hull.empty()) continue;
    if (f.z_max_m < cfg.min_blocking_height_m || f.z_min_m > cfg.max_blocking_height_m) continue;
    best = std::min(best, std::max(0.0, PolygonDistance(p, f.hull) - f.radius_m));
  }
  return best;
}

OccupancyGrid RasterizeStatic(const mjModel* m, const GridConfig& cfg) {
  if (m == nullptr) throw std::invalid_argument("RasterizeStatic: model is null");
  if (!(cfg.cell_size_m > 0.0)) {
    throw std::invalid_argument("RasterizeStatic: cell_size_m must be > 0, got " + std::to_string(cfg.cell_size_m));
  }
  struct Obstacle {
    Footprint footprint;
    bool blocks_base = false;
    bool occludes = false;
  };
  std::vector<Obstacle> obstacles;
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (StaticGeomFootprint& g : StaticFootprints(m)) {
    if (!cfg.include_visual_only && g.visual_only) continue;
    Obstacle o;
    o.footprint = std::move(g.footprint);
    const Footprint& f = o.footprint;
    o.blocks_base = f.z_max_m >= cfg.min_blocking_height_m && f.z_min_m <= cfg.max_blocking_height_m;
    o.occludes = o.blocks_base && f.z_max_m >= cfg.min_occluding_height_m;
    if (!o.blocks_base || f.hull.empty()) continue;
    for (const Vec2& v : f.hull) {
      lo = lo.cwiseMin(v - Vec2::Constant(f.radius_m));
      hi = hi.cwiseMax(v + Vec2::Constant(f.radius_m));
    }
    obstacles.push_back(std::move(o));
  }

  Bounds2 bounds;
  if (cfg.bounds) {
    bounds = *cfg.bounds;
  } else if (obstacles.empty()) {
    throw std::invalid_argument(
        "RasterizeStatic: the model has no static obstacle geometry to bound the map; pass "
        "GridConfig::bounds");
  } else {
    bounds = {lo, hi};
  }
  OccupancyGrid grid = MakeEmptyGrid(bounds.min_m, bounds.max_m, cfg.cell_size_m);

  const double eps = grid.cell_size_m;
  for (const Obstacle& o : obstacles) {
    const Footprint& f = o.footprint;
    const double reach = f.radius_m + std::max(cfg.inflation_m, 0.5 * eps);
    Vec2 flo = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 fhi = -flo;
    for (const Vec2& v : f.hull) {
      flo = flo.cwiseMin(v);
      fhi = fhi.cwiseMax(v);
    }
    const int x0 = std::max(0, static_cast<int>(std::floor((flo.x() - reach - grid.origin_m.x()) / eps)));
    const int y0 = std::max(0, static_cast<int>(std::floor((flo.y() - reach - grid.origin_m.y()) / eps)));
    const int x1 = std::min(grid.width - 1, static_cast<int>(std::floor((fhi.x() + reach - grid.origin_m.x()) / eps)));
    const int y1 = std::min(grid.height - 1, static_cast<int>(std::floor((fhi.y() + reach - grid.origin_m.y()) / eps)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double dist = PolygonDistance(CellCenter(grid, {x, y}), f.hull) - f.radius_m;
        const int i = grid.Index({x, y});
        if (dist <= cfg.inflation_m) grid.occupied[i] = 1;
        // "Touches the cell", approximated by the inscribed disc: a thin wall between two cell
        // centres still marks the cells it passes through.
        if (dist <= 0.5 * eps) {
          grid.obstacle[i] = 1;
          if (o.occludes) grid.occluding[i] = 1;
        }
      }
    }
  }
  return grid;
}

}  // namespace hrisim
