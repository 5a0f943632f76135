#include "crowd/obstacle_segments.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hrisim {

Vec2 ClosestOnSegment(Vec2 a_m, Vec2 b_m, Vec2 p_m) {
  const Vec2 d = b_m - a_m;
  const double l2 = d.squaredNorm();
  if (l2 < 1e-18) return a_m;
  return a_m + std::clamp((p_m - a_m).dot(d) / l2, 0.0, 1.0) * d;
}

ObstacleSegments::ObstacleSegments(const OccupancyGrid& g, double bucket_m, double max_range_m)
    : bucket_m_(bucket_m), max_range_m_(max_range_m) {
  auto blocked = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < g.width && y < g.height && g.obstacle[y * g.width + x];
  };
  const double e = g.cell_size_m;
  const Vec2 o = g.origin_m;
  // Horizontal boundaries: between rows y-1 and y; a run of cells with the same facing merges.
  for (int y = 0; y <= g.height; ++y)
    for (int facing : {+1, -1}) {  // +1: obstacle below, free above (normal +y)
      int run = -1;
      for (int x = 0; x <= g.width; ++x) {
        const bool edge =
            x < g.width && (facing > 0 ? blocked(x, y - 1) && !blocked(x, y) : blocked(x, y) && !blocked(x, y - 1));
        if (edge && run < 0) run = x;
        if (!edge && run >= 0) {
          segments_.push_back({o + Vec2(run * e, y * e), o + Vec2(x * e, y * e), Vec2(0, facing)});
          run = -1;
        }
      }
    }
  for (int x = 0; x <= g.width; ++x)
    for (int facing : {+1, -1}) {
      int run = -1;
      for (int y = 0; y <= g.height; ++y) {
        const bool edge =
            y < g.height && (facing > 0 ? blocked(x - 1, y) && !blocked(x, y) : blocked(x, y) && !blocked(x - 1, y));
        if (edge && run < 0) run = y;
        if (!edge && run >= 0) {
          segments_.push_back({o + Vec2(x * e, run * e), o + Vec2(x * e, y * e), Vec2(facing, 0)});
          run = -1;
        }
      }
    }
  // Buckets over the map plus the range around it.
  origin_m_ = o - Vec2(max_range_m_, max_range_m_);
  width_ = static_cast<int>(std::ceil((g.width * e + 2 * max_range_m_) / bucket_m_));
  height_ = static_cast<int>(std::ceil((g.height * e + 2 * max_range_m_) / bucket_m_));
  buckets_.assign(static_cast<std::size_t>(width_) * height_, {});
  const double reach = max_range_m_ + bucket_m_ * std::sqrt(0.5);  // bucket centre to corner
  for (int by = 0; by < height_; ++by)
    for (int bx = 0; bx < width_; ++bx) {
      const Vec2 c = origin_m_ + bucket_m_ * Vec2(bx + 0.5, by + 0.5);
      for (std::size_t s = 0; s < segments_.size(); ++s)
        if ((ClosestOnSegment(segments_[s].a_m, segments_[s].b_m, c) - c).norm() <= reach)
          buckets_[by * width_ + bx].push_back(static_cast<int>(s));
    }
}

ObstacleSegments ObstacleSegments::FromWorld(const mjModel* m, double cell_size_m, double max_range_m) {
  GridConfig cfg;
  cfg.cell_size_m = cell_size_m;
  cfg.inflation_m = 0.0;
  try {
    return ObstacleSegments(RasterizeStatic(m, cfg), 1.0, max_range_m);
  } catch (const std::invalid_argument&) {
    return ObstacleSegments();  // no static geometry
  }
}

namespace {

double Cross(Vec2 o, Vec2 a, Vec2 b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

// Andrew's monotone chain: the convex hull, counter-clockwise, without collinear points.
std::vector<Vec2> HullCcw(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](Vec2 a, Vec2 b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], pts[i]) <= 1e-12) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && Cross(h[k - 2], h[k - 1], pts[i - 1]) <= 1e-12) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

std::vector<std::vector<Vec2>> StaticObstaclePolygons(const mjModel* m, int circle_sides) {
  const GridConfig cfg;
  std::vector<std::vector<Vec2>> out;
  for (const StaticGeomFootprint& g : StaticFootprints(m)) {
    const Footprint& f = g.footprint;
    if ((!cfg.include_visual_only && g.visual_only) || f.hull.empty()) continue;
    if (f.z_max_m < cfg.min_blocking_height_m || f.z_min_m > cfg.max_blocking_height_m) continue;
    std::vector<Vec2> pts;
    if (f.radius_m > 0) {
      const double r = f.radius_m / std::cos(kPi / circle_sides);  // circumscribed
      for (const Vec2& v : f.hull)
        for (int k = 0; k < circle_sides; ++k) pts.push_back(v + r * Heading(2 * kPi * (k + 0.5) / circle_sides));
    } else {
      pts = f.hull;
    }
    std::vector<Vec2> hull = HullCcw(std::move(pts));
    if (!hull.empty()) out.push_back(std::move(hull));
  }
  return out;
}

void ObstacleSegments::Near(Vec2 p, double range_m, std::vector<Vec2>* closest) const {
  closest->clear();
  if (buckets_.empty()) return;
  const int bx = static_cast<int>(std::floor((p.x() - origin_m_.x()) / bucket_m_));
  const int by = static_cast<int>(std::floor((p.y() - origin_m_.y()) / bucket_m_));
  if (bx < 0 || by < 0 || bx >= width_ || by >= height_) return;  // farther than max_range_m from all geometry
  const double r = std::min(range_m, max_range_m_);
  for (int s : buckets_[by * width_ + bx]) {
    const WallSegment& w = segments_[s];
    if ((p - w.a_m).dot(w.normal) < -1e-9) continue;  // behind this face
    const Vec2 q = ClosestOnSegment(w.a_m, w.b_m, p);
    if ((q - p).norm() > r) continue;
    // A corner is the closest point of both its faces: count it once.
    bool seen = false;
    for (const Vec2& c : *closest) seen = seen || (c - q).squaredNorm() < 1e-12;
    if (!seen) closest->push_back(q);
  }
}

void ObstacleSegments::NearSegments(Vec2 p, double range_m, std::vector<int>* indices) const {
  indices->clear();
  if (buckets_.empty()) return;
  const int bx = static_cast<int>(std::floor((p.x() - origin_m_.x()) / bucket_m_));
  const int by = static_cast<int>(std::floor((p.y() - origin_m_.y()) / bucket_m_));
  if (bx < 0 || by < 0 || bx >= width_ || by >= height_) return;
  const double r = std::min(range_m, max_range_m_);
  for (int s : buckets_[by * width_ + bx]) {
    const WallSegment& w = segments_[s];
    if ((p - w.a_m).dot(w.normal) < -1e-9) continue;  // behind this face
    if ((ClosestOnSegment(w.a_m, w.b_m, p) - p).norm() <= r) indices->push_back(s);
  }
}

}  // namespace hrisim
