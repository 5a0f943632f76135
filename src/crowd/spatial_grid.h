// A uniform grid over points (docs/crowds.md#neighbours): rebuilt once per crowd step by a
// counting sort, then queried for the points within a radius, so a crowd's neighbour search
// costs O(n · k) instead of O(n²). Cells cover the points' bounding box only.
#pragma once

#include <cstdint>
#include <vector>

#include "common/types.h"

namespace hrisim {

class SpatialGrid {
 public:
  // cell_size_m: at least the largest query radius, so a query visits 3 × 3 cells.
  void Rebuild(const std::vector<Vec2>& points_m, double cell_size_m);
  // Indices of the points within radius_m of p (excluding none), ascending per cell visit
  // order; appended to *out (cleared first).
  void Query(Vec2 p_m, double radius_m, std::vector<int>* out) const;

 private:
  int CellIndex(int cx, int cy) const { return cy * width_ + cx; }
  const std::vector<Vec2>* points_ = nullptr;
  Vec2 origin_m_ = Vec2::Zero();
  double cell_m_ = 1.0;
  int width_ = 0, height_ = 0;
  std::vector<int> cell_start_;  // width·height + 1 offsets into items_
  std::vector<int> items_;       // point indices sorted by cell, ascending within a cell
};

}  // namespace hrisim
