// Occupancy grid: conversions and the analytic rasterization of MJCF geometry.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "planning/grid.h"
#include "world/world.h"

namespace hrisim {
namespace {

// Inline MJCF compiled from memory (world/world.h), kept alive for a test.
class Model {
 public:
  explicit Model(const std::string& xml) : m_(LoadMjcfString(xml, "test model")) {}
  const mjModel* get() const { return m_.get(); }

 private:
  ModelPtr m_;
};

double RectDistance(Vec2 p_local, double hx, double hy) {
  const double dx = std::max(std::abs(p_local.x()) - hx, 0.0);
  const double dy = std::max(std::abs(p_local.y()) - hy, 0.0);
  return std::hypot(dx, dy);
}

TEST(NavGrid, WorldToCellReportsOffMapInsteadOfClamping) {
  const OccupancyGrid grid = MakeEmptyGrid({-1.0, -0.5}, {2.0, 1.0}, 0.5);
  EXPECT_EQ(grid.width, 6);
  EXPECT_EQ(grid.height, 3);
  Cell c{42, 42};
  EXPECT_TRUE(WorldToCell(grid, {-1.0, -0.5}, &c));
  EXPECT_EQ(c, (Cell{0, 0}));
  EXPECT_TRUE(WorldToCell(grid, {1.99, 0.99}, &c));
  EXPECT_EQ(c, (Cell{5, 2}));
  c = {42, 42};
  EXPECT_FALSE(WorldToCell(grid, {2.0, 0.0}, &c));
  EXPECT_FALSE(WorldToCell(grid, {-1.01, 0.0}, &c));
  EXPECT_FALSE(WorldToCell(grid, {0.0, 1.5}, &c));
  EXPECT_FALSE(WorldToCell(grid, {0.0, std::nan("")}, &c));
  EXPECT_EQ(c, (Cell{42, 42})) << "a failed conversion must not write a clamped cell";
  EXPECT_TRUE(CellCenter(grid, {1, 2}).isApprox(Vec2(-0.25, 0.75)));
}

TEST(NavGrid, RasterizesBoxCylinderAndRotatedBoxExactly) {
  const Model model(R"(<mujoco><worldbody>
      <geom type="plane" size="5 5 0.1"/>
      <geom name="box" type="box" pos="1 1 0.5" size="0.3 0.2 0.5"/>
      <geom name="cyl" type="cylinder" pos="3 1 0.4" size="0.25 0.4"/>
      <geom name="rot" type="box" pos="2 3 0.5" size="0.6 0.1 0.5" euler="0 0 30"/>
    </worldbody></mujoco>)");
  GridConfig cfg;
  cfg.cell_size_m = 0.05;
  cfg.inflation_m = 0.2;
  cfg.bounds = Bounds2{{0.0, 0.0}, {4.0, 4.0}};
  const OccupancyGrid grid = RasterizeStatic(model.get(), cfg);
  ASSERT_EQ(grid.width, 80);
  ASSERT_EQ(grid.height, 80);

  const double c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
  int occupied = 0, checked = 0;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Vec2 p = CellCenter(grid, {x, y});
      const Vec2 r = p - Vec2(2, 3);
      const double d = std::min({RectDistance(p - Vec2(1, 1), 0.3, 0.2), (p - Vec2(3, 1)).norm() - 0.25,
                                 RectDistance({c30 * r.x() + s30 * r.y(), -s30 * r.x() + c30 * r.y()}, 0.6, 0.1)});
      if (std::abs(d - cfg.inflation_m) < 1e-6) continue;  // on the boundary: either is exact
      ++checked;
      const bool expected = d < cfg.inflation_m;
      occupied += expected;
      ASSERT_EQ(grid.occupied[grid.Index({x, y})] != 0, expected)
          << "cell (" << x << ", " << y << ") at distance " << d;
    }
  }
  EXPECT_GT(occupied, 300);
  EXPECT_GT(checked, 6000);
  // The obstacle layer is the footprint itself: the box centre yes, a cell 0.15 m outside no.
  Cell c;
  ASSERT_TRUE(WorldToCell(grid, {1.0, 1.0}, &c));
  EXPECT_TRUE(grid.obstacle[grid.Index(c)]);
  ASSERT_TRUE(WorldToCell(grid, {1.46, 1.0}, &c));
  EXPECT_TRUE(grid.occupied[grid.Index(c)]);
  EXPECT_FALSE(grid.obstacle[grid.Index(c)]);
}

TEST(NavGrid, SkipsMovingVisualLowAndHighGeometryAndBoundsByDefault) {
  const Model model(R"(<mujoco><worldbody>
      <geom type="plane" size="5 5 0.1"/>
      <geom name="tall" type="box" pos="0 0 0.75" size="0.5 0.5 0.75"/>
      <geom name="counter" type="box" pos="3 0 0.45" size="0.5 0.3 0.45"/>
      <geom name="decal" type="box" pos="1.5 2 0.002" size="0.3 0.3 0.002"/>
      <geom name="lamp" type="sphere" pos="1.5 -2 2.5" size="0.2"/>
      <geom name="marker" type="sphere" pos="1.5 1 0.5" size="0.2" contype="0" conaffinity="0"/>
      <body name="furniture" pos="1.5 -1 0">
        <geom name="stool" type="cylinder" pos="0 0 0.3" size="0.2 0.3"/>
      </body>
      <body name="agent" pos="1.5 0 0.5"><freejoint/><geom type="capsule" size="0.2 0.3"/></body>
      <body name="scripted" pos="2 1 0.5" mocap="true"><geom type="box" size="0.2 0.2 0.5"/></body>
    </worldbody></mujoco>)");
  GridConfig cfg;
  cfg.cell_size_m = 0.05;
  cfg.inflation_m = 0.0;
  const OccupancyGrid grid = RasterizeStatic(model.get(), cfg);
  // Default bounds: the union of the blocking footprints (tall box, counter, stool).
  EXPECT_NEAR(grid.origin_m.x(), -0.5, 1e-9);
  EXPECT_NEAR(grid.origin_m.y(), -1.2, 1e-9);
  EXPECT_NEAR(grid.origin_m.x() + grid.width * grid.cell_size_m, 3.5, 1e-9);
  EXPECT_NEAR(grid.origin_m.y() + grid.height * grid.cell_size_m, 0.5, 1e-9);
  auto layer_at = [&](const std::vector<uint8_t>& layer, Vec2 p) {
    Cell c;
    if (!WorldToCell(grid, p, &c)) return -1;
    return static_cast<int>(layer[grid.Index(c)]);
  };
  EXPECT_EQ(layer_at(grid.occupied, {0.0, 0.0}), 1);
  EXPECT_EQ(layer_at(grid.occupied, {3.0, 0.0}), 1);
  EXPECT_EQ(layer_at(grid.occupied, {1.5, -1.0}), 1) << "jointless child bodies are furniture";
  EXPECT_EQ(layer_at(grid.occupied, {1.5, 0.0}), 0) << "a free body is not static";
  EXPECT_EQ(layer_at(grid.occluding, {0.0, 0.0}), 1) << "1.5 m tall hides the robot";
  EXPECT_EQ(layer_at(grid.occluding, {3.0, 0.0}), 0) << "a 0.9 m counter does not";

  // With explicit bounds that cover them, the decal, lamp, marker and mocap body stay free.
  cfg.bounds = Bounds2{{-1.0, -2.5}, {2.5, 2.5}};
  const OccupancyGrid wide = RasterizeStatic(model.get(), cfg);
  auto wide_at = [&](Vec2 p) {
    Cell c;
    EXPECT_TRUE(WorldToCell(wide, p, &c));
    return static_cast<int>(wide.occupied[wide.Index(c)]);
  };
  EXPECT_EQ(wide_at({1.5, 2.0}), 0) << "decal below min_blocking_height_m";
  EXPECT_EQ(wide_at({1.5, -2.0}), 0) << "lamp above max_blocking_height_m";
  EXPECT_EQ(wide_at({1.5, 1.0}), 0) << "visual-only marker";
  EXPECT_EQ(wide_at({2.0, 1.0}), 0) << "mocap body moves";
}

TEST(NavGrid, CapsuleLyingDownHasAStadiumFootprint) {
  const Model model(R"(<mujoco><worldbody>
      <geom type="capsule" fromto="0 0 0.3 1 0 0.3" size="0.1"/>
    </worldbody></mujoco>)");
  GridConfig cfg;
  cfg.cell_size_m = 0.02;
  cfg.inflation_m = 0.05;
  cfg.bounds = Bounds2{{-0.5, -0.5}, {1.5, 0.5}};
  const OccupancyGrid grid = RasterizeStatic(model.get(), cfg);
  for (int i = 0; i < grid.num_cells(); ++i) {
    const Vec2 p = CellCenter(grid, grid.CellOf(i));
    const double t = std::clamp(p.x(), 0.0, 1.0);
    const double d = (p - Vec2(t, 0.0)).norm() - 0.1;
    if (std::abs(d - 0.05) < 1e-6) continue;
    ASSERT_EQ(grid.occupied[i] != 0, d < 0.05) << p.transpose();
  }
}

TEST(NavGrid, NoGeometryAndNoBoundsIsAnError) {
  const Model model(R"(<mujoco><worldbody><geom type="plane" size="5 5 0.1"/></worldbody></mujoco>)");
  try {
    RasterizeStatic(model.get());
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GridConfig::bounds"), std::string::npos) << e.what();
  }
}

TEST(NavGrid, LineOfSightStopsAtOccludingCells) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {3, 3}, 0.1);
  for (int y = 10; y < 20; ++y) grid.occluding[grid.Index({15, y})] = 1;  // wall at x = 1.5..1.6
  EXPECT_FALSE(LineOfSight(grid, {0.5, 1.5}, {2.5, 1.5}));
  EXPECT_FALSE(LineOfSight(grid, {0.5, 1.2}, {2.5, 1.8}));
  EXPECT_TRUE(LineOfSight(grid, {0.5, 0.5}, {2.5, 0.5}));
  EXPECT_TRUE(LineOfSight(grid, {0.5, 1.5}, {1.45, 1.5})) << "the target's own cell does not hide it";
  EXPECT_TRUE(LineOfSight(grid, {0.5, 2.5}, {2.5, 2.5}));
}

}  // namespace
}  // namespace hrisim
