#include "common/geometry.h"

#include <algorithm>
#include <limits>

namespace hrisim {
namespace {

// Closest point on segment ab to p, as the parameter u ∈ [0, 1].
double SegmentParam(Vec2 a, Vec2 b, Vec2 p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
}

}  // namespace

double PathLength(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

PathProjection ProjectOntoPath(const std::vector<Vec2>& path, Vec2 p, std::size_t from) {
  PathProjection best;
  if (path.empty()) return best;
  best.point_m = path.front();
  best.distance_m = (p - path.front()).norm();
  if (path.size() == 1) return best;
  best.distance_m = std::numeric_limits<double>::infinity();
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    if (i >= from) {
      const double u = SegmentParam(path[i], path[i + 1], p);
      const Vec2 q = path[i] + u * (path[i + 1] - path[i]);
      const double d = (p - q).norm();
      if (d < best.distance_m) best = {i, s + u * len, q, d};
    }
    s += len;
  }
  return best;
}

Vec2 PointAtArcLength(const std::vector<Vec2>& path, double s_m) {
  if (path.empty()) return Vec2::Zero();
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    if (s + len >= s_m && len > 0) return path[i] + std::max(0.0, s_m - s) / len * (path[i + 1] - path[i]);
    s += len;
  }
  return path.back();
}

std::vector<Vec2> SubPath(const std::vector<Vec2>& path, double s0, double s1) {
  std::vector<Vec2> out;
  if (path.empty()) return out;
  out.push_back(PointAtArcLength(path, s0));
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    s += (path[i + 1] - path[i]).norm();
    if (s > s0 && s < s1) out.push_back(path[i + 1]);
  }
  out.push_back(PointAtArcLength(path, s1));
  return out;
}

double DistanceToPath(const std::vector<Vec2>& path, Vec2 p) { return ProjectOntoPath(path, p).distance_m; }

double MaxDeviation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0.0;
  for (const Vec2& p : a) worst = std::max(worst, DistanceToPath(b, p));
  return worst;
}

}  // namespace hrisim
