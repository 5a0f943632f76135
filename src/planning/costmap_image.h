// The cost-map picture (issue 3): what a researcher looks at first when a planner misbehaves.
// Top-down, +x right, +y up, one square of pixels per grid cell.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planning/global_planners/astar.h"
#include "planning/cost_models/cost_model.h"
#include "planning/grid.h"
#include "planning/human_estimate.h"

namespace hrisim {

struct RgbImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;  // row-major from the top row, 3 bytes per pixel
};

// Legend: white = free and cost 0; yellow → orange → dark red = social cost σ from 0 to its scale (for a
// directional layer, the max over entering directions); light blue tint = expanded by the
// search; purple = a human's blocked collision disc; light grey = inflation; dark grey = the
// obstacles themselves; green disc + black arrow = human and its heading (velocity if moving,
// else facing); blue line = the path, green square = start, red square = goal.
// `plan` may be null; `expanded_cells` may be empty.
RgbImage DrawCostmap(const OccupancyGrid& grid, const CostLayer& costs, std::span<const HumanEstimate> humans,
                     const PlanResult* plan, std::span<const int> expanded_cells, int pixels_per_cell = 4);

// Writes path + ".tmp", then renames it onto path, so readers never see a half-written file.
// Throws std::runtime_error with lodepng's error text or the filesystem error.
void WritePng(const std::string& path, const RgbImage& image);

void WriteCostmapPng(const std::string& path, const OccupancyGrid& grid, const CostLayer& costs,
                     std::span<const HumanEstimate> humans, const PlanResult* plan, std::span<const int> expanded_cells,
                     int pixels_per_cell = 4);

}  // namespace hrisim
