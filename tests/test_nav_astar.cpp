// A* over the grid (thesis §2.5, Fig 2.10, Eq. 2.3) against a reference Dijkstra.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <vector>

#include "planning/global_planners/astar.h"
#include "planning/global_planners/registry.h"

namespace hrisim {
namespace {

// Reference: textbook Dijkstra over (cell, incoming direction) states, with the neighbour rules
// written out independently of the planner: diagonals may not cut a blocked corner, knight moves
// may not cross a blocked cell; forward-restricted moves turn at most 90° except from the start.
double ReferenceCost(const OccupancyGrid& grid, const CostLayer& costs, Cell start, Cell goal, Neighborhood hood,
                     const PlannerConfig& cfg) {
  const int n = grid.num_cells();
  auto free_cell = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= grid.width || y >= grid.height) return false;
    const int i = grid.Index({x, y});
    return !grid.occupied[i] && !costs.blocked[i];
  };
  std::vector<double> dist(static_cast<size_t>(n) * 17, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  const int s0 = grid.Index(start) * 17 + 16;
  dist[s0] = 0.0;
  queue.push({0.0, s0});
  while (!queue.empty()) {
    const auto [d, s] = queue.top();
    queue.pop();
    if (d > dist[s]) continue;
    const int cell = s / 17, in = s % 17;
    if (cell == grid.Index(goal)) return d;
    const int x = cell % grid.width, y = cell / grid.width;
    for (int k = 0; k < 16; ++k) {
      const int dx = kNeighborOffsets[k][0], dy = kNeighborOffsets[k][1];
      const bool knight = std::abs(dx) + std::abs(dy) == 3;
      if (hood == Neighborhood::kEight && knight) continue;
      if (hood == Neighborhood::kForwardSixteen && in != 16) {
        const double turn = std::acos(std::clamp(DirectionVector(k).dot(DirectionVector(in)), -1.0, 1.0));
        if (turn > kPi / 2 + 1e-9) continue;
      }
      if (!free_cell(x + dx, y + dy)) continue;
      const int sx = (dx > 0) - (dx < 0), sy = (dy > 0) - (dy < 0);
      if (dx != 0 && dy != 0 && !knight && (!free_cell(x + sx, y) || !free_cell(x, y + sy))) continue;
      if (std::abs(dx) == 2 && (!free_cell(x + sx, y) || !free_cell(x + sx, y + sy))) continue;
      if (std::abs(dy) == 2 && (!free_cell(x, y + sy) || !free_cell(x + sx, y + sy))) continue;
      const int next = grid.Index({x + dx, y + dy});
      const double len = grid.cell_size_m * std::hypot(dx, dy);
      const double per_len = cfg.social_cost_length_m > 0 ? len / cfg.social_cost_length_m : 1.0;
      const double c = cfg.distance_weight_per_m * len + cfg.social_weight * per_len * costs.Social(next, k);
      const int ns = next * 17 + (hood == Neighborhood::kForwardSixteen ? k : 16);
      if (d + c < dist[ns]) {
        dist[ns] = d + c;
        queue.push({d + c, ns});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

OccupancyGrid RandomGrid(std::mt19937& rng, int w, int h, double obstacle_fraction) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {w * 0.15, h * 0.15}, 0.15);
  std::bernoulli_distribution obstacle(obstacle_fraction);
  for (int i = 0; i < grid.num_cells(); ++i) grid.occupied[i] = obstacle(rng);
  return grid;
}

CostLayer RandomCosts(std::mt19937& rng, const OccupancyGrid& grid, bool directional) {
  CostLayer costs;
  costs.Reset(grid, directional);
  std::uniform_real_distribution<float> cost(0.0f, 1.0f);
  std::bernoulli_distribution zero(0.4), human(0.03);
  for (float& c : costs.social) c = zero(rng) ? 0.0f : cost(rng);
  for (auto& b : costs.blocked) b = human(rng);
  return costs;
}

std::vector<double> TurnsDeg(const PlanResult& r) {
  std::vector<double> turns;
  for (size_t i = 2; i < r.cells.size(); ++i) {
    const Vec2 a(r.cells[i - 1].x - r.cells[i - 2].x, r.cells[i - 1].y - r.cells[i - 2].y);
    const Vec2 b(r.cells[i].x - r.cells[i - 1].x, r.cells[i].y - r.cells[i - 1].y);
    turns.push_back(std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / kPi);
  }
  return turns;
}

TEST(NavAstar, CostEqualsReferenceDijkstraOnRandomGrids) {
  std::mt19937 rng(20140101);
  int compared = 0, found = 0, restriction_mattered = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Neighborhood hood =
        std::array{Neighborhood::kEight, Neighborhood::kSixteen, Neighborhood::kForwardSixteen}[trial % 3];
    PlannerConfig cfg;
    cfg.neighborhood = hood;
    cfg.social_cost_length_m = (trial / 3) % 2 == 0 ? 0.15 : 0.0;
    const OccupancyGrid grid = RandomGrid(rng, 24, 18, 0.22);
    const CostLayer costs = RandomCosts(rng, grid, (trial / 6) % 2 == 1);
    std::uniform_int_distribution<int> ux(0, grid.width - 1), uy(0, grid.height - 1);
    Cell start{ux(rng), uy(rng)}, goal{ux(rng), uy(rng)};
    OccupancyGrid g = grid;
    g.occupied[g.Index(start)] = 0;
    g.occupied[g.Index(goal)] = 0;
    CostLayer c = costs;
    c.blocked[g.Index(goal)] = 0;
    GridPlanner planner(cfg);
    const PlanResult r = planner.Plan(g, c, CellCenter(g, start), CellCenter(g, goal));
    const double reference = ReferenceCost(g, c, start, goal, hood, cfg);
    ++compared;
    if (std::isinf(reference)) {
      EXPECT_FALSE(r.found()) << "trial " << trial;
      EXPECT_NE(r.failure.find("no path"), std::string::npos) << r.failure;
      continue;
    }
    ++found;
    ASSERT_TRUE(r.found()) << "trial " << trial << ": " << r.failure;
    EXPECT_NEAR(r.cost, reference, 1e-9 * std::max(1.0, reference)) << "trial " << trial;
    // The returned cell sequence really costs what it claims and respects the neighbourhood.
    if (hood == Neighborhood::kForwardSixteen) {
      for (double t : TurnsDeg(r)) EXPECT_LE(t, 90.0 + 1e-9) << "trial " << trial;
      restriction_mattered += reference > ReferenceCost(g, c, start, goal, Neighborhood::kSixteen, cfg) + 1e-9;
    }
    if (hood == Neighborhood::kEight) {
      for (size_t i = 1; i < r.cells.size(); ++i) {
        EXPECT_LE(std::abs(r.cells[i].x - r.cells[i - 1].x), 1);
        EXPECT_LE(std::abs(r.cells[i].y - r.cells[i - 1].y), 1);
      }
    }
  }
  EXPECT_EQ(compared, 60);
  EXPECT_GE(found, 30) << "too few solvable instances to mean anything";
  // Some forward-restricted instances must need the (cell, direction) search, or the test
  // would not check it.
  EXPECT_GT(restriction_mattered, 0);
}

// Growing the search from the goal, or breaking ties mirrored or by a draw, changes only which of
// the equally cheap paths is returned: the cost is still the reference's.
TEST(NavAstar, SearchDirectionAndTieSideKeepTheOptimalCost) {
  std::mt19937 rng(20141225);
  int found = 0;
  for (int trial = 0; trial < 40; ++trial) {
    PlannerConfig cfg;
    cfg.neighborhood = trial % 2 == 0 ? Neighborhood::kEight : Neighborhood::kSixteen;
    cfg.search_from_goal = (trial / 2) % 2 == 1;
    cfg.tie_side = std::array{PlannerConfig::TieSide::kFixed, PlannerConfig::TieSide::kMirrored,
                              PlannerConfig::TieSide::kRandom}[(trial / 4) % 3];
    OccupancyGrid g = RandomGrid(rng, 24, 18, 0.22);
    CostLayer c = RandomCosts(rng, g, trial % 3 == 0);
    std::uniform_int_distribution<int> ux(0, g.width - 1), uy(0, g.height - 1);
    const Cell start{ux(rng), uy(rng)}, goal{ux(rng), uy(rng)};
    g.occupied[g.Index(start)] = 0;
    g.occupied[g.Index(goal)] = 0;
    c.blocked[g.Index(goal)] = 0;
    GridPlanner planner(cfg);
    planner.SetTieDraw(trial % 5 < 2);
    const PlanResult r = planner.Plan(g, c, CellCenter(g, start), CellCenter(g, goal));
    const double reference = ReferenceCost(g, c, start, goal, *cfg.neighborhood, cfg);
    if (std::isinf(reference)) {
      EXPECT_FALSE(r.found()) << "trial " << trial;
      continue;
    }
    ++found;
    ASSERT_TRUE(r.found()) << "trial " << trial << ": " << r.failure;
    EXPECT_NEAR(r.cost, reference, 1e-9 * std::max(1.0, reference)) << "trial " << trial;
    ASSERT_GE(r.cells.size(), 1u);
    EXPECT_EQ(r.cells.front(), start) << "trial " << trial;
    EXPECT_EQ(r.cells.back(), goal) << "trial " << trial;
  }
  EXPECT_GE(found, 20);
}

// A corridor along x, 5 cells wide, with a costly blob on its centre line: a detour through
// free space costs the same wherever it starts. From the start the search takes it as late as
// possible, from the goal as early as possible; mirrored ties take the other side.
TEST(NavAstar, FreeSpaceDetourIsLateFromTheStartEarlyFromTheGoal) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {40 * 0.15, 5 * 0.15}, 0.15);
  CostLayer costs;
  costs.Reset(grid, false);
  for (int x = 26; x <= 30; ++x) costs.social[grid.Index({x, 2})] = 100.0f;
  const Vec2 a = CellCenter(grid, {1, 2}), b = CellCenter(grid, {38, 2});
  auto first_off_line = [](const PlanResult& r) {
    for (const Cell& c : r.cells)
      if (c.y != 2) return c;
    return Cell{-1, -1};
  };
  PlannerConfig forward;
  PlannerConfig reverse;
  reverse.search_from_goal = true;
  const PlanResult late = GridPlanner(forward).Plan(grid, costs, a, b);
  const PlanResult early = GridPlanner(reverse).Plan(grid, costs, a, b);
  ASSERT_TRUE(late.found() && early.found());
  EXPECT_NEAR(late.cost, early.cost, 1e-9 * late.cost);
  EXPECT_GE(first_off_line(late).x, 20);
  EXPECT_LE(first_off_line(early).x, 5);
  PlannerConfig mirrored = forward;
  mirrored.tie_side = PlannerConfig::TieSide::kMirrored;
  const PlanResult other = GridPlanner(mirrored).Plan(grid, costs, a, b);
  ASSERT_TRUE(other.found());
  EXPECT_NEAR(other.cost, late.cost, 1e-9 * late.cost);
  EXPECT_EQ(first_off_line(other).y - 2, -(first_off_line(late).y - 2));
}

TEST(NavAstar, SixteenNeighboursGiveShorterPathsThanEightInOpenRooms) {
  const OccupancyGrid grid = MakeEmptyGrid({0, 0}, {6, 4}, 0.15);
  CostLayer costs;
  costs.Reset(grid, false);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0.2, 5.8), uy(0.2, 3.8);
  int strictly_shorter = 0;
  for (int i = 0; i < 20; ++i) {
    const Vec2 a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
    PlannerConfig eight, sixteen;
    eight.neighborhood = Neighborhood::kEight;
    sixteen.neighborhood = Neighborhood::kSixteen;
    const PlanResult r8 = GridPlanner(eight).Plan(grid, costs, a, b);
    const PlanResult r16 = GridPlanner(sixteen).Plan(grid, costs, a, b);
    ASSERT_TRUE(r8.found() && r16.found());
    EXPECT_LE(r16.cost, r8.cost + 1e-9);
    strictly_shorter += r16.cost < r8.cost - 0.1;
  }
  EXPECT_GE(strictly_shorter, 15);
  // A knight-move line: 16 neighbours go straight, 8 must bend.
  PlannerConfig eight, sixteen;
  eight.neighborhood = Neighborhood::kEight;
  sixteen.neighborhood = Neighborhood::kSixteen;
  const Vec2 a = CellCenter(grid, {2, 2}), b = CellCenter(grid, {32, 17});
  const PlanResult r8 = GridPlanner(eight).Plan(grid, costs, a, b);
  const PlanResult r16 = GridPlanner(sixteen).Plan(grid, costs, a, b);
  EXPECT_NEAR(r16.length_m, (b - a).norm(), 1e-9);
  EXPECT_GT(r8.length_m, r16.length_m + 0.3);
}

TEST(NavAstar, ClosedRoomOffMapAndBlockedEndsFailClearly) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {3, 3}, 0.15);
  for (int k = 5; k <= 14; ++k) {  // a closed square of walls around cells 6..13
    grid.occupied[grid.Index({k, 5})] = grid.occupied[grid.Index({k, 14})] = 1;
    grid.occupied[grid.Index({5, k})] = grid.occupied[grid.Index({14, k})] = 1;
  }
  CostLayer costs;
  costs.Reset(grid, false);
  GridPlanner planner;
  const PlanResult closed = planner.Plan(grid, costs, {1.5, 1.5}, {0.3, 0.3});
  EXPECT_FALSE(closed.found());
  EXPECT_NE(closed.failure.find("no path"), std::string::npos) << closed.failure;
  EXPECT_GT(closed.expansions, 0);
  EXPECT_TRUE(closed.path_m.empty());

  const PlanResult off = planner.Plan(grid, costs, {-0.2, 1.0}, {0.3, 0.3});
  EXPECT_FALSE(off.found());
  EXPECT_NE(off.failure.find("start (-0.200, 1.000) is off the map"), std::string::npos) << off.failure;
  const PlanResult goal_off = planner.Plan(grid, costs, {0.3, 0.3}, {0.3, 3.01});
  EXPECT_NE(goal_off.failure.find("goal (0.300, 3.010) is off the map"), std::string::npos) << goal_off.failure;
  const PlanResult in_wall = planner.Plan(grid, costs, {0.3, 0.3}, CellCenter(grid, {5, 9}));
  EXPECT_NE(in_wall.failure.find("goal"), std::string::npos);
  EXPECT_NE(in_wall.failure.find("obstacle"), std::string::npos) << in_wall.failure;
  costs.blocked[grid.Index({1, 1})] = 1;
  const PlanResult human_goal = planner.Plan(grid, costs, {2.8, 0.3}, CellCenter(grid, {1, 1}));
  EXPECT_NE(human_goal.failure.find("collision disc"), std::string::npos) << human_goal.failure;
  // Leaving a blocked start cell is allowed.
  const PlanResult leave = planner.Plan(grid, costs, CellCenter(grid, {1, 1}), {2.8, 0.3});
  EXPECT_TRUE(leave.found()) << leave.failure;
}

TEST(NavAstar, KnightMovesDoNotJumpOverBlockedCells) {
  OccupancyGrid grid = MakeEmptyGrid({0, 0}, {0.6, 0.45}, 0.15);  // 4 x 3
  grid.occupied[grid.Index({1, 0})] = 1;
  CostLayer costs;
  costs.Reset(grid, false);
  GridPlanner planner;
  const PlanResult r = planner.Plan(grid, costs, CellCenter(grid, {0, 0}), CellCenter(grid, {2, 1}));
  ASSERT_TRUE(r.found()) << r.failure;
  EXPECT_GT(r.cells.size(), 2u) << "jumped over (1, 0)";
  for (const Cell& c : r.cells) EXPECT_FALSE(c == (Cell{1, 0}));
  grid.occupied[grid.Index({1, 0})] = 0;
  const PlanResult direct = planner.Plan(grid, costs, CellCenter(grid, {0, 0}), CellCenter(grid, {2, 1}));
  EXPECT_EQ(direct.cells.size(), 2u);
}

TEST(NavAstar, PathEndsAtExactPositionsAndReplanningReusesBuffers) {
  const OccupancyGrid grid = MakeEmptyGrid({-1, -0.5}, {4.5, 5.0}, 0.15);
  CostLayer costs;
  costs.Reset(grid, false);
  GridPlanner planner;
  const Vec2 start(0.6, 2.4), goal(3.5, 2.4);
  const PlanResult first = planner.Plan(grid, costs, start, goal);
  ASSERT_TRUE(first.found());
  EXPECT_EQ(first.path_m.front(), start);
  EXPECT_EQ(first.path_m.back(), goal);
  EXPECT_NEAR(first.length_m, 2.9, 0.02);  // via cell centres 2.5 cm off the line
  std::set<int> unique(planner.expanded_cells().begin(), planner.expanded_cells().end());
  EXPECT_EQ(unique.size(), planner.expanded_cells().size());
  EXPECT_EQ(planner.expanded_cells().front(), first.cells.empty() ? -1 : grid.Index(first.cells.front()));
  const PlanResult second = planner.Plan(grid, costs, start, goal);
  EXPECT_EQ(second.cost, first.cost);
  EXPECT_EQ(second.expansions, first.expansions);
  EXPECT_EQ(second.path_m, first.path_m);
  // Same cell: a two-point path.
  const PlanResult same = planner.Plan(grid, costs, {0.6, 2.4}, {0.62, 2.41});
  ASSERT_TRUE(same.found());
  EXPECT_EQ(same.path_m.size(), 2u);
  EXPECT_EQ(same.cost, 0.0);
}

}  // namespace
}  // namespace hrisim
