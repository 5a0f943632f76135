// `theta_star` (Basic Theta*, Nash et al. 2007): any-angle paths, straight where the grid is
// open, never longer than astar's 16-neighbour path by more than a cell, and never through a wall.
#include <gtest/gtest.h>

#include "common/config.h"
#include "common/params.h"
#include "planning/cost_models/registry.h"
#include "planning/global_planners/astar.h"
#include "planning/global_planners/registry.h"

namespace hrisim {
namespace {

std::unique_ptr<GlobalPlanner> ThetaStar() {
  return GlobalPlanners().Find("theta_star").make(DefaultsNode("planner"), {})();
}

TEST(ThetaStar, OpenFloorGivesTheStraightSegment) {
  const OccupancyGrid grid = MakeEmptyGrid({0, 0}, {6, 4}, 0.15);
  CostLayer layer;
  layer.Reset(grid, false);
  const PlanResult r = ThetaStar()->Plan(grid, layer, {0.3, 0.4}, {5.1, 3.3});
  ASSERT_TRUE(r.found()) << r.failure;
  ASSERT_EQ(r.path_m.size(), 2u) << "one segment: start and goal";
  EXPECT_NEAR(r.length_m, (Vec2(5.1, 3.3) - Vec2(0.3, 0.4)).norm(), 1e-12);
}

TEST(ThetaStar, AroundAWallNoLongerThanAstar) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {6, 4}, 0.15);
  for (int y = 0; y < 20; ++y) grid.occupied[grid.Index({18, y})] = 1;  // a wall with a gap at the top
  CostLayer layer;
  layer.Reset(grid, false);
  const Vec2 start(0.5, 0.5), goal(5.5, 0.5);
  const PlanResult theta = ThetaStar()->Plan(grid, layer, start, goal);
  const PlanResult astar = MakeAstar(Neighborhood::kSixteen)->Plan(grid, layer, start, goal);
  ASSERT_TRUE(theta.found() && astar.found());
  EXPECT_LE(theta.length_m, astar.length_m + grid.cell_size_m);
  EXPECT_LT(theta.path_m.size(), astar.path_m.size()) << "fewer corners than the grid path";
  // Every segment clear of the wall (the conformance test checks the points only).
  for (size_t i = 1; i < theta.path_m.size(); ++i) {
    for (int k = 0; k <= 100; ++k) {
      const Vec2 p = theta.path_m[i - 1] + (theta.path_m[i] - theta.path_m[i - 1]) * (k / 100.0);
      Cell c;
      ASSERT_TRUE(WorldToCell(grid, p, &c));
      EXPECT_FALSE(grid.occupied[grid.Index(c)]) << "segment " << i << " at " << p.transpose();
    }
  }
}

TEST(ThetaStar, RefusedWithDirectionDependentCosts) {
  const std::unique_ptr<CostModel> context = MakeCostModel("context");
  std::string msg;
  try {
    PrepareGlobalPlanner(ParseYamlString("theta_star", "s.yaml"), *context);
  } catch (const ConfigError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("direction-dependent"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(astar)"), std::string::npos) << "names the planners that read them: " << msg;
}

}  // namespace
}  // namespace hrisim
