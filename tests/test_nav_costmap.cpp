// The cost-map picture: a PNG of the cost field, humans, path and expansions.
#include <gtest/gtest.h>
#include <lodepng.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "planning/social_planner.h"
#include "planning/costmap_image.h"
#include "planning/cost_models/registry.h"

namespace hrisim {
namespace {

TEST(NavCostmapImage, DrawsCostsHumanPathAndWritesAtomically) {
  OccupancyGrid grid = MakeEmptyGrid({-1.0, -0.5}, {4.5, 5.0}, 0.15);
  for (int y = 0; y < grid.height; ++y) grid.occupied[grid.Index({0, y})] = grid.obstacle[grid.Index({0, y})] = 1;
  HumanEstimate h;
  h.position_m = {1.5, 3.0};
  h.velocity_mps = {0.0, -0.2};
  h.yaw_rad = -kPi / 2;
  const HumanEstimate humans[] = {h};
  SocialPlanner planner(MakeCostModel("static"));
  const PlanResult plan = planner.Plan(grid, humans, {0.6, 2.4}, {3.5, 2.4});
  ASSERT_TRUE(plan.found()) << plan.failure;
  ASSERT_FALSE(planner.expanded_cells().empty());

  constexpr int kPpc = 5;
  const RgbImage image = DrawCostmap(grid, planner.cost_layer(), humans, &plan, planner.expanded_cells(), kPpc);
  ASSERT_EQ(image.width_px, grid.width * kPpc);
  ASSERT_EQ(image.height_px, grid.height * kPpc);
  auto pixel = [&](Vec2 p_m) {
    const int x = static_cast<int>((p_m.x() - grid.origin_m.x()) / grid.cell_size_m * kPpc);
    const int y = image.height_px - 1 - static_cast<int>((p_m.y() - grid.origin_m.y()) / grid.cell_size_m * kPpc);
    const uint8_t* px = &image.rgb[(static_cast<size_t>(y) * image.width_px + x) * 3];
    return std::array<int, 3>{px[0], px[1], px[2]};
  };
  const auto human = pixel(h.position_m + Vec2(0.15, 0.0));
  EXPECT_GT(human[1], human[0] + 50) << "human disc is green";
  const auto wall = pixel({-0.95, 1.0});
  EXPECT_LT(wall[0], 100);
  const auto far_free = pixel({4.3, 0.0});
  EXPECT_EQ(far_free, (std::array<int, 3>{255, 255, 255})) << "free, zero cost, not expanded";
  const auto path = pixel(plan.path_m[plan.path_m.size() / 2]);
  EXPECT_GT(path[2], path[0] + 100) << "path is blue";
  const auto costly = pixel({1.5, 2.6});
  EXPECT_LT(costly[2], 200) << "social cost is drawn warm";

  const std::string out =
      (std::filesystem::temp_directory_path() / ("hrisim_nav_costmap_" + std::to_string(::getpid()) + ".png")).string();
  WriteCostmapPng(out, grid, planner.cost_layer(), humans, &plan, planner.expanded_cells(), kPpc);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  std::vector<unsigned char> decoded;
  unsigned w = 0, hgt = 0;
  ASSERT_EQ(lodepng::decode(decoded, w, hgt, out, LCT_RGB, 8), 0u);
  EXPECT_EQ(static_cast<int>(w), image.width_px);
  EXPECT_EQ(static_cast<int>(hgt), image.height_px);
  EXPECT_EQ(decoded, image.rgb);
  std::filesystem::remove(out);

  EXPECT_THROW(WritePng("/nonexistent-dir/x.png", image), std::runtime_error);
}

}  // namespace
}  // namespace hrisim
