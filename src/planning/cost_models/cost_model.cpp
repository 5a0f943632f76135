#include "planning/cost_models/cost_model.h"

#include <algorithm>

namespace hrisim {

float CostLayer::MaxSocial(int cell) const {
  if (!directional) return social[cell];
  const float* v = &social[cell * kNumDirections];
  return *std::max_element(v, v + kNumDirections);
}

void CostLayer::Reset(const OccupancyGrid& grid, bool directional_layer, float social_scale) {
  scale = social_scale;
  width = grid.width;
  height = grid.height;
  directional = directional_layer;
  blocked.assign(grid.num_cells(), 0);
  social.assign(static_cast<size_t>(grid.num_cells()) * (directional ? kNumDirections : 1), 0.0f);
}

}  // namespace hrisim
