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
  std::vector<int> cell_of(points_m.size());
  for (std::size_t i = 0; i < points_m.size(); ++i) {
    const int cx = std::min(width_ - 1, static_cast<int>((points_m[i].x() - lo.x()) / cell_m_));
    const int cy = std::min(height_ - 1, static_cast<int>((points_m[i].y() - lo.y()) / cell_m_));
    cell_of[i] = CellIndex(cx, cy);
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points_m.size(); ++i) items_[fill[cell_of[i]]++] = static_cast<int>(i);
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

}  // namespace hrisim
