#include "sim/reference_path.h"

#include <cmath>
#include <queue>

namespace hrisim {
namespace {

// Theta* (Nash et al. 2007) over 8-connected free cells from a to b: Dijkstra whose parent may
// be any earlier cell in free sight, so the path's corners are not bound to the 8 directions.
// The corners are cell centres, a and b at the ends.
bool GridPath(const OccupancyGrid& g, Vec2 a, Vec2 b, std::vector<Vec2>* out) {
  Cell ca, cb;
  if (!WorldToCell(g, a, &ca) || !WorldToCell(g, b, &cb)) return false;
  const int n = g.num_cells();
  const int start = g.Index(ca), goal = g.Index(cb);
  auto point = [&](int k) { return k == start ? a : k == goal ? b : CellCenter(g, g.CellOf(k)); };
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[k]) continue;
    if (k == goal) break;
    const Cell c = g.CellOf(k);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell nb{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !g.Contains(nb)) continue;
        const int kn = g.Index(nb);
        if (g.occupied[kn] && kn != goal) continue;
        // A diagonal step may not cut the corner of an occupied cell.
        if (dx != 0 && dy != 0 && (g.occupied[g.Index({c.x + dx, c.y})] || g.occupied[g.Index({c.x, c.y + dy})]))
          continue;
        int from = k;
        const int up = parent[k];
        if (up >= 0 && SegmentFree(g, point(up), point(kn))) from = up;
        const double nd = dist[from] + (point(kn) - point(from)).norm();
        if (nd < dist[kn]) {
          dist[kn] = nd;
          parent[kn] = from;
          open.push({nd, kn});
        }
      }
  }
  if (std::isinf(dist[goal])) return false;
  std::vector<Vec2> rev;
  for (int k = goal; k != -1; k = parent[k]) rev.push_back(point(k));
  out->assign(rev.rbegin(), rev.rend());
  return true;
}

}  // namespace

bool SegmentFree(const OccupancyGrid& g, Vec2 a, Vec2 b) {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.25 * g.cell_size_m))));
  for (int s = 0; s <= steps; ++s) {
    Cell c;
    if (WorldToCell(g, a + (b - a) * (static_cast<double>(s) / steps), &c) && g.occupied[g.Index(c)]) return false;
  }
  return true;
}

double PolylineRotation(const std::vector<Vec2>& pts, double start_yaw_rad) {
  double total = 0.0, heading = start_yaw_rad;
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const Vec2 d = pts[k] - pts[k - 1];
    if (d.norm() < 1e-9) continue;
    const double yaw = std::atan2(d.y(), d.x());
    total += std::abs(WrapAngle(yaw - heading));
    heading = yaw;
  }
  return total;
}

ReferencePath ShortestPath(const OccupancyGrid& g, const Pose2& start, const std::vector<Vec2>& waypoints) {
  ReferencePath r;
  if (waypoints.empty()) return r;
  std::vector<Vec2> pts{start.position()};
  for (const Vec2& w : waypoints) {
    const Vec2 from = pts.back();
    // A start inside the inflated zone (parked against a wall) is left along the straight
    // segment only as far as it must: the grid search starts from its cell anyway.
    if (SegmentFree(g, from, w)) {
      pts.push_back(w);
      continue;
    }
    std::vector<Vec2> leg;
    if (!GridPath(g, from, w, &leg)) return r;
    // String pulling: from each kept point, jump to the farthest point still in free sight.
    std::size_t k = 0;
    while (k + 1 < leg.size()) {
      std::size_t next = k + 1;
      for (std::size_t m = leg.size() - 1; m > k + 1; --m)
        if (SegmentFree(g, leg[k], leg[m])) {
          next = m;
          break;
        }
      pts.push_back(leg[next]);
      k = next;
    }
  }
  r.length_m = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) r.length_m += (pts[k] - pts[k - 1]).norm();
  r.rotation_rad = PolylineRotation(pts, start.yaw_rad);
  r.points = std::move(pts);
  return r;
}

}  // namespace hrisim
