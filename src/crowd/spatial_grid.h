// A uniform grid over points (docs/crowds.md#neighbours): rebuilt once per crowd step by a
// counting sort, then queried for the points within a radius or for the k nearest, so a
// crowd's neighbour search costs O(n · k) instead of O(n²). Cells cover the points' bounding
// box only; the buffers are kept from one rebuild to the next.
#pragma once

#include <cstdint>
#include <utility>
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
  // The k points nearest p_m within radius_m (d² ≤ radius²) other than `exclude`, as (d², index)
  // nearest first, ties by index: exactly the first k of all of them fully sorted, found without
  // sorting them as RVO2's Agent::insertAgentNeighbor does (van den Berg et al.'s reference
  // library, docs/crowds.md#neighbours): an insertion into a sorted list of at most k whose last
  // entry shrinks the range, over the cells in rings outward from p_m's cell, a cell or ring
  // beyond the range skipped. Into *out (cleared first).
  void Nearest(Vec2 p_m, double radius_m, int k, int exclude, std::vector<std::pair<double, int>>* out) const;

 private:
  int CellIndex(int cx, int cy) const { return cy * width_ + cx; }
  const std::vector<Vec2>* points_ = nullptr;
  Vec2 origin_m_ = Vec2::Zero();
  double cell_m_ = 1.0;
  int width_ = 0, height_ = 0;
  std::vector<int> cell_start_;      // width·height + 1 offsets into items_
  std::vector<int> items_;           // point indices sorted by cell, ascending within a cell
  std::vector<int> cell_of_, fill_;  // Rebuild's scratch
};

}  // namespace hrisim
