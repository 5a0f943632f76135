// Global planner (issue 3's targets): one plan = evaluate the cost model + A*, on E1 (15 cm cells,
// target ≤ 2 ms) and on a 7 × 5 m kitchen at 5 cm (target ≤ 20 ms). The thesis' planner took
// ≈ 300 ms. Worlds are inline so the numbers do not move when models/ changes.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/social_planner.h"
#include "planning/grid.h"
#include "world/world.h"
#include "planning/cost_models/registry.h"

namespace hrisim {
namespace {

// E1: walls on x = −1 and 4.5, y = −0.5 and 5.0.
constexpr const char* kE1Xml = R"(<mujoco><worldbody>
    <geom type="plane" size="4 4 0.1"/>
    <geom type="box" pos="1.75 -0.5 0.75" size="2.8 0.05 0.75"/>
    <geom type="box" pos="1.75 5.0 0.75" size="2.8 0.05 0.75"/>
    <geom type="box" pos="-1 2.25 0.75" size="0.05 2.8 0.75"/>
    <geom type="box" pos="4.5 2.25 0.75" size="0.05 2.8 0.75"/>
  </worldbody></mujoco>)";

// Kitchen, 7 × 5 m: counter with sink along the top wall, a tall fridge in the corner, a table
// on four legs in the middle, a side counter on the right wall.
constexpr const char* kKitchenXml = R"(<mujoco><worldbody>
    <geom type="plane" size="4 3 0.1"/>
    <geom type="box" pos="3.5 0 1" size="3.55 0.05 1"/>
    <geom type="box" pos="3.5 5 1" size="3.55 0.05 1"/>
    <geom type="box" pos="0 2.5 1" size="0.05 2.55 1"/>
    <geom type="box" pos="7 2.5 1" size="0.05 2.55 1"/>
    <geom name="counter" type="box" pos="3.6 4.7 0.45" size="2.4 0.3 0.45"/>
    <geom name="fridge" type="box" pos="0.45 4.6 0.9" size="0.4 0.35 0.9"/>
    <geom name="side_counter" type="box" pos="6.7 1.6 0.45" size="0.3 1.0 0.45"/>
    <body name="table" pos="3.8 2.2 0">
      <geom type="box" pos="0 0 0.73" size="0.8 0.5 0.02"/>
      <geom type="cylinder" pos="0.7 0.4 0.36" size="0.03 0.36"/>
      <geom type="cylinder" pos="-0.7 0.4 0.36" size="0.03 0.36"/>
      <geom type="cylinder" pos="0.7 -0.4 0.36" size="0.03 0.36"/>
      <geom type="cylinder" pos="-0.7 -0.4 0.36" size="0.03 0.36"/>
    </body>
  </worldbody></mujoco>)";

OccupancyGrid Rasterize(const char* xml, double cell_size_m) {
  const ModelPtr model = LoadMjcfString(xml, "bench model");
  const mjModel* m = model.get();
  GridConfig cfg;
  cfg.cell_size_m = cell_size_m;
  OccupancyGrid grid = RasterizeStatic(m, cfg);
  return grid;
}

HumanEstimate Human(Vec2 p, Vec2 v, double yaw_rad) {
  HumanEstimate h;
  h.position_m = p;
  h.velocity_mps = v;
  h.yaw_rad = yaw_rad;
  return h;
}

struct Case {
  const char* world;
  std::vector<HumanEstimate> humans;
  Vec2 start_m, goal_m;
};

const OccupancyGrid& Grid(const std::string& world) {
  static const OccupancyGrid e1 = Rasterize(kE1Xml, 0.15);
  static const OccupancyGrid kitchen = Rasterize(kKitchenXml, 0.05);
  return world == "e1" ? e1 : kitchen;
}

void BM_Plan(benchmark::State& state, std::string model, Case c) {
  const OccupancyGrid& grid = Grid(c.world);
  SocialPlanner planner(MakeCostModel(model));
  PlanResult r;
  for (auto _ : state) {
    r = planner.Plan(grid, c.humans, c.start_m, c.goal_m);
    benchmark::DoNotOptimize(r.cost);
  }
  if (!r.found()) state.SkipWithError(r.failure.c_str());
  state.counters["expansions"] = r.expansions;
  state.counters["cells"] = grid.num_cells();
  state.counters["length_m"] = r.length_m;
}

// E1 at the moment of conflict: interferer 0.6 m above the robot's line, walking down.
const Case kE1Crossing{"e1", {Human({1.5, 3.0}, {0.0, -0.2}, -kPi / 2)}, {0.6, 2.4}, {3.5, 2.4}};
// E1 with a walker coming head-on: the costly case for the directional search.
const Case kE1HeadOn{"e1", {Human({2.4, 2.4}, {-0.2, 0.0}, kPi)}, {0.6, 2.4}, {3.5, 2.4}};
// Kitchen: from the door side to the counter's far end, past a person at the sink and one
// walking along the table towards the robot.
const Case kKitchen{
    "kitchen", {Human({3.0, 3.9}, {0.0, 0.0}, kPi / 2), Human({5.0, 1.2}, {-0.5, 0.0}, kPi)}, {0.6, 0.6}, {5.8, 3.9}};

BENCHMARK_CAPTURE(BM_Plan, e1_crossing_static, "static", kE1Crossing)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, e1_crossing_context, "context", kE1Crossing)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, e1_headon_static, "static", kE1HeadOn)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, e1_headon_context, "context", kE1HeadOn)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, kitchen_static, "static", kKitchen)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, kitchen_optimistic_predictive, "optimistic_predictive", kKitchen)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, kitchen_context, "context", kKitchen)->Unit(benchmark::kMillisecond);

void BM_RasterizeKitchen(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Rasterize(kKitchenXml, 0.05).num_cells());
}
BENCHMARK(BM_RasterizeKitchen)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hrisim
