#include "planning/costmap_image.h"

#include <lodepng.h>

#include "common/io.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hrisim {

namespace {

using Rgb = std::array<double, 3>;

Rgb Mix(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

// ColorBrewer YlOrRd, readable in print and distinct from the blue of paths and expansions.
Rgb CostColor(double c) {
  static constexpr std::array<Rgb, 4> kStops = {{{255, 255, 204}, {254, 217, 118}, {253, 141, 60}, {189, 0, 38}}};
  c = std::clamp(c, 0.0, 1.0) * (kStops.size() - 1);
  const int i = std::min(static_cast<int>(c), static_cast<int>(kStops.size()) - 2);
  return Mix(kStops[i], kStops[i + 1], c - i);
}

class Canvas {
 public:
  Canvas(const OccupancyGrid& grid, int ppc) : grid_(grid), ppc_(ppc) {
    image_.width_px = grid.width * ppc;
    image_.height_px = grid.height * ppc;
    image_.rgb.assign(static_cast<size_t>(image_.width_px) * image_.height_px * 3, 255);
  }

  void FillCell(int cell, const Rgb& c, double alpha = 1.0) {
    const Cell xy = grid_.CellOf(cell);
    const int top = (grid_.height - 1 - xy.y) * ppc_;
    for (int r = 0; r < ppc_; ++r) {
      for (int k = 0; k < ppc_; ++k) Blend(xy.x * ppc_ + k, top + r, c, alpha);
    }
  }

  // World metres → pixel coordinates (continuous).
  Vec2 ToPixel(Vec2 p_m) const {
    const Vec2 q = (p_m - grid_.origin_m) / grid_.cell_size_m * ppc_;
    return {q.x(), image_.height_px - q.y()};
  }

  void Disc(Vec2 centre_px, double radius_px, const Rgb& c, double alpha = 1.0) {
    const int x0 = static_cast<int>(std::floor(centre_px.x() - radius_px));
    const int x1 = static_cast<int>(std::ceil(centre_px.x() + radius_px));
    const int y0 = static_cast<int>(std::floor(centre_px.y() - radius_px));
    const int y1 = static_cast<int>(std::ceil(centre_px.y() + radius_px));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if ((Vec2(x + 0.5, y + 0.5) - centre_px).norm() <= radius_px) Blend(x, y, c, alpha);
      }
    }
  }

  void Line(Vec2 a_px, Vec2 b_px, double width_px, const Rgb& c) {
    const double len = (b_px - a_px).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.5)));
    for (int i = 0; i <= n; ++i) Disc(a_px + (b_px - a_px) * (static_cast<double>(i) / n), 0.5 * width_px, c);
  }

  void Square(Vec2 centre_px, double half_px, const Rgb& c) {
    for (int y = static_cast<int>(centre_px.y() - half_px); y <= static_cast<int>(centre_px.y() + half_px); ++y) {
      for (int x = static_cast<int>(centre_px.x() - half_px); x <= static_cast<int>(centre_px.x() + half_px); ++x) {
        Blend(x, y, c, 1.0);
      }
    }
  }

  RgbImage Take() { return std::move(image_); }

 private:
  void Blend(int x, int y, const Rgb& c, double alpha) {
    if (x < 0 || y < 0 || x >= image_.width_px || y >= image_.height_px) return;
    uint8_t* px = &image_.rgb[(static_cast<size_t>(y) * image_.width_px + x) * 3];
    for (int k = 0; k < 3; ++k) px[k] = static_cast<uint8_t>(std::lround(px[k] + (c[k] - px[k]) * alpha));
  }

  const OccupancyGrid& grid_;
  int ppc_;
  RgbImage image_;
};

}  // namespace

RgbImage DrawCostmap(const OccupancyGrid& grid, const CostLayer& costs, std::span<const HumanEstimate> humans,
                     const PlanResult* plan, std::span<const int> expanded_cells, int pixels_per_cell) {
  if (pixels_per_cell < 1) throw std::invalid_argument("DrawCostmap: pixels_per_cell must be >= 1");
  if (costs.width != grid.width || costs.height != grid.height) {
    throw std::invalid_argument("DrawCostmap: cost layer and grid sizes differ");
  }
  Canvas canvas(grid, pixels_per_cell);
  for (int i = 0; i < grid.num_cells(); ++i) {
    if (grid.obstacle[i]) {
      canvas.FillCell(i, {70, 70, 70});
    } else if (grid.occupied[i]) {
      canvas.FillCell(i, {190, 190, 190});
    } else if (costs.blocked[i]) {
      canvas.FillCell(i, {150, 100, 200});
    } else if (const float c = costs.MaxSocial(i); c > 0.0f) {
      canvas.FillCell(i, CostColor(c / costs.scale));
    }
  }
  for (int cell : expanded_cells) canvas.FillCell(cell, {90, 160, 255}, 0.3);

  const double px_per_m = pixels_per_cell / grid.cell_size_m;
  const double stroke_px = std::max(1.5, 0.4 * pixels_per_cell);
  for (const HumanEstimate& h : humans) {
    const Vec2 c = canvas.ToPixel(h.position_m);
    canvas.Disc(c, h.radius_m * px_per_m, {0, 150, 0}, 0.8);
    const Vec2 dir = h.moving() ? Vec2(h.velocity_mps.normalized()) : Heading(h.yaw_rad);
    const Vec2 tip_m = h.position_m + (h.radius_m + 0.35) * dir;
    const Vec2 side = Vec2(-dir.y(), dir.x());
    const Rgb black = {0, 0, 0};
    canvas.Line(c, canvas.ToPixel(tip_m), stroke_px, black);
    canvas.Line(canvas.ToPixel(tip_m), canvas.ToPixel(tip_m - 0.12 * dir + 0.08 * side), stroke_px, black);
    canvas.Line(canvas.ToPixel(tip_m), canvas.ToPixel(tip_m - 0.12 * dir - 0.08 * side), stroke_px, black);
  }
  if (plan != nullptr && plan->found() && !plan->path_m.empty()) {
    for (size_t i = 1; i < plan->path_m.size(); ++i) {
      canvas.Line(canvas.ToPixel(plan->path_m[i - 1]), canvas.ToPixel(plan->path_m[i]), stroke_px, {0, 90, 255});
    }
    const double half = std::max(2.0, 0.6 * pixels_per_cell);
    canvas.Square(canvas.ToPixel(plan->path_m.front()), half, {0, 170, 0});
    canvas.Square(canvas.ToPixel(plan->path_m.back()), half, {220, 0, 0});
  }
  return canvas.Take();
}

void WritePng(const std::string& path, const RgbImage& image) {
  // Encoded in memory, then written by the one checked writer: lodepng's own file output
  // ignores write errors, which left truncated PNGs under their final names on a full disk.
  std::vector<unsigned char> png;
  const unsigned error = lodepng::encode(png, image.rgb, static_cast<unsigned>(image.width_px),
                                         static_cast<unsigned>(image.height_px), LCT_RGB, 8);
  if (error != 0) throw std::runtime_error("cannot encode PNG '" + path + "': " + lodepng_error_text(error));
  WriteFileAtomic(path, std::string(png.begin(), png.end()));
}

void WriteCostmapPng(const std::string& path, const OccupancyGrid& grid, const CostLayer& costs,
                     std::span<const HumanEstimate> humans, const PlanResult* plan, std::span<const int> expanded_cells,
                     int pixels_per_cell) {
  WritePng(path, DrawCostmap(grid, costs, humans, plan, expanded_cells, pixels_per_cell));
}

}  // namespace hrisim
