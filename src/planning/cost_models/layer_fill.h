// Filling a CostLayer around humans: what the built-in cost models share.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "planning/cost_models/builtin_params.h"
#include "planning/cost_models/cost_model.h"

namespace hrisim {

// Calls fn(cell_index, cell_centre) for the free cells whose centre lies within range_m of c.
template <typename Fn>
void ForFreeCellsNear(const OccupancyGrid& grid, Vec2 c, double range_m, Fn&& fn) {
  const double eps = grid.cell_size_m;
  const int x0 = std::max(0, static_cast<int>(std::floor((c.x() - range_m - grid.origin_m.x()) / eps)));
  const int y0 = std::max(0, static_cast<int>(std::floor((c.y() - range_m - grid.origin_m.y()) / eps)));
  const int x1 = std::min(grid.width - 1, static_cast<int>(std::floor((c.x() + range_m - grid.origin_m.x()) / eps)));
  const int y1 = std::min(grid.height - 1, static_cast<int>(std::floor((c.y() + range_m - grid.origin_m.y()) / eps)));
  const double r2 = range_m * range_m;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int i = grid.Index({x, y});
      if (grid.occupied[i]) continue;
      const Vec2 p = CellCenter(grid, {x, y});
      if ((p - c).squaredNorm() <= r2) fn(i, p);
    }
  }
}

inline double CollisionRadius(const HumanEstimate& h, const CostModelParams& params) {
  return h.radius_m + params.robot_radius_m;
}

inline void BlockCollisionDiscs(const OccupancyGrid& grid, std::span<const HumanEstimate> humans,
                                const CostModelParams& params, CostLayer* out) {
  for (const HumanEstimate& h : humans) {
    ForFreeCellsNear(grid, h.position_m, CollisionRadius(h, params), [&](int i, Vec2) { out->blocked[i] = 1; });
  }
}

// σ = max over humans (Eq. 2.2) of zeta(h, p), raised to human_cell_cost inside collision discs
// when `optimistic`.
template <typename Zeta>
void AccumulateSocial(const OccupancyGrid& grid, std::span<const HumanEstimate> humans, const CostModelParams& params,
                      bool optimistic, Zeta&& zeta_and_range, CostLayer* out) {
  for (const HumanEstimate& h : humans) {
    // Not a structured binding: Debian 12's clang 14 cannot capture one in a lambda
    // (scripts/fuzz.sh builds with it).
    const auto zeta_range = zeta_and_range(h);
    const auto& zeta = zeta_range.first;
    const double range_m = zeta_range.second;
    ForFreeCellsNear(grid, h.position_m, range_m, [&](int i, Vec2 p) {
      out->social[i] = std::max(out->social[i], static_cast<float>(params.social_scale * zeta(p)));
    });
    if (optimistic) {
      const float c = static_cast<float>(params.social_scale * params.human_cell_cost);
      ForFreeCellsNear(grid, h.position_m, CollisionRadius(h, params),
                       [&](int i, Vec2) { out->social[i] = std::max(out->social[i], c); });
    }
  }
}

}  // namespace hrisim
