#include "crowd/spatial_grid.h"

#include <algorithm>
#include <cmath>

namespace hrisim {

namespace {
constexpr int kMaxCellsPerAxis = 4096;  // bounds memory for far-apart points; cells grow instead
}

void SpatialGrid::Rebuild(const std::vector<Vec2>& points_m, double cell_size_m) {
  points_ = &points_m;
  items_.assign(points_m.size(), 0);
  if (points_m.empty()) {
    width_ = height_ = 0;
    cell_start_.assign(1, 0);
    return;
  }
  Vec2 lo = points_m[0], hi = points_m[0];
  for (const Vec2& p : points_m) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  cell_m_ = std::max({cell_size_m, (hi.x() - lo.x()) / kMaxCellsPerAxis, (hi.y() - lo.y()) / kMaxCellsPerAxis, 1e-3});
  origin_m_ = lo;
  width_ = static_cast<int>((hi.x() - lo.x()) / cell_m_) + 1;
  height_ = static_cast<int>((hi.y() - lo.y()) / cell_m_) + 1;
  cell_start_.assign(static_cast<std::size_t>(width_) * height_ + 1, 0);
  cell_of_.resize(points_m.size());
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    const int cx = std::min(width_ - 1, static_cast<int>((points_m[i].x() - lo.x()) / cell_m_));
    const int cy = std::min(height_ - 1, static_cast<int>((points_m[i].y() - lo.y()) / cell_m_));
    cell_of_[i] = CellIndex(cx, cy);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points_m.size(); ++i) items_[fill_[cell_of_[i]]++] = static_cast<int>(i);
}

void SpatialGrid::Query(Vec2 p_m, double radius_m, std::vector<int>* out) const {
  out->clear();
  if (!points_ || width_ == 0) return;
  const double r2 = radius_m * radius_m;
  const int x0 = std::max(0, static_cast<int>(std::floor((p_m.x() - radius_m - origin_m_.x()) / cell_m_)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor((p_m.x() + radius_m - origin_m_.x()) / cell_m_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((p_m.y() - radius_m - origin_m_.y()) / cell_m_)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor((p_m.y() + radius_m - origin_m_.y()) / cell_m_)));
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      const int c = CellIndex(cx, cy);
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
        if (((*points_)[items_[k]] - p_m).squaredNorm() <= r2) out->push_back(items_[k]);
    }
}

void SpatialGrid::Nearest(Vec2 p_m, double radius_m, int k, int exclude,
                          std::vector<std::pair<double, int>>* out) const {
  out->clear();
  if (!points_ || width_ == 0 || k <= 0) return;
  const int x0 = std::max(0, static_cast<int>(std::floor((p_m.x() - radius_m - origin_m_.x()) / cell_m_)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor((p_m.x() + radius_m - origin_m_.x()) / cell_m_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((p_m.y() - radius_m - origin_m_.y()) / cell_m_)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor((p_m.y() + radius_m - origin_m_.y()) / cell_m_)));
  if (x0 > x1 || y0 > y1) return;
  const std::size_t k_max = static_cast<std::size_t>(k);
  // The range: radius² until k are found, then the k-th's d², shrinking; a candidate enters
  // when (d², index) precedes the last entry, so ties go to the lower index as in a full sort.
  const double radius2 = radius_m * radius_m;
  double range2 = radius2;
  out->resize(k_max);
  std::pair<double, int>* list = out->data();
  std::size_t count = 0;
  const Vec2* points = points_->data();
  auto consider = [&](int j) {
    if (j == exclude) return;
    const double d2 = (points[j] - p_m).squaredNorm();
    std::size_t at;
    if (count < k_max) {
      if (d2 > radius2) return;
      at = count++;
    } else {
      if (d2 > range2 || (d2 == range2 && j > list[count - 1].second)) return;
      at = count - 1;  // the last one drops out
    }
    for (; at > 0 && (d2 < list[at - 1].first || (d2 == list[at - 1].first && j < list[at - 1].second)); --at)
      list[at] = list[at - 1];
    list[at] = {d2, j};
    if (count == k_max) range2 = list[count - 1].first;
  };
  // A cell is skipped when its box, widened against rounding, lies beyond the range.
  const double slack_m = 1e-9 * (cell_m_ + std::abs(p_m.x()) + std::abs(p_m.y()));
  auto visit = [&](int cx, int cy) {
    const double bx = origin_m_.x() + cx * cell_m_, by = origin_m_.y() + cy * cell_m_;
    const double dx = std::max({0.0, bx - slack_m - p_m.x(), p_m.x() - (bx + cell_m_ + slack_m)});
    const double dy = std::max({0.0, by - slack_m - p_m.y(), p_m.y() - (by + cell_m_ + slack_m)});
    if (dx * dx + dy * dy > range2) return;
    const int c = CellIndex(cx, cy);
    for (int s = cell_start_[c]; s < cell_start_[c + 1]; ++s) consider(items_[s]);
  };
  const int cx = std::clamp(static_cast<int>(std::floor((p_m.x() - origin_m_.x()) / cell_m_)), x0, x1);
  const int cy = std::clamp(static_cast<int>(std::floor((p_m.y() - origin_m_.y()) / cell_m_)), y0, y1);
  const int rings = std::max({cx - x0, x1 - cx, cy - y0, y1 - cy});
  for (int r = 0; r <= rings; ++r) {
    // Every cell of ring r (Chebyshev distance r from p's cell) is at least (r − 1) cells away.
    const double gap_m = (r - 1) * cell_m_ - slack_m;
    if (r > 1 && gap_m * gap_m > range2) break;
    for (int y = std::max(y0, cy - r); y <= std::min(y1, cy + r); ++y) {
      const bool edge_row = y == cy - r || y == cy + r;
      if (edge_row) {
        for (int x = std::max(x0, cx - r); x <= std::min(x1, cx + r); ++x) visit(x, y);
      } else {
        if (cx - r >= x0) visit(cx - r, y);
        if (r > 0 && cx + r <= x1) visit(cx + r, y);
      }
    }
  }
  out->resize(count);
}

}  // namespace hrisim
