// Crowds (docs/crowds.md#performance): a whole trial of 50 social-force pedestrians and a robot
// in the crowd corridor against real time (target ≥ 20×, one core), and the crowd's own step
// at 10, 50 and 200 pedestrians, through the spatial grid and, for comparison, with every
// pedestrian a neighbour of every other (the all-pairs cost the grid avoids).
#include <time.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include "agents/crowd.h"
#include "sim/trial.h"
#include "test_paths.h"

namespace hrisim {
namespace {

// n pedestrians shuttling through the corridor (half each way) and, optionally, a robot.
std::string CorridorYaml(int n, const std::string& robot_controller) {
  std::string y = fmt::format("world: {}/models/worlds/crowd_corridor.xml\ntiming: {{timeout_s: 60}}\nagents:\n",
                              HRISIM_SOURCE_DIR);
  if (!robot_controller.empty())
    y += "  - {name: robot, kind: robot, start: robot_west, goal: robot_east, limits: {max_speed_mps: 0.5, "
         "max_accel_mps2: 0.5, max_turn_rate_radps: 1.0}, controller: " +
         robot_controller + "}\n";
  for (int k = 0; k < n; ++k) {
    const bool east = k % 2 == 0;
    const int i = k / 2;
    const double x = east ? -0.5 - 0.7 * (i / 5) : 20.5 + 0.7 * (i / 5);
    const double y0 = -1.6 + 0.8 * (i % 5);
    y += fmt::format(
        "  - {{name: p{}, kind: human, start: [{}, {}], behaviour: {{type: social_force, goals: [{}, {}], "
        "cycle: true, goal_jitter_m: [1.2, 1.5], wait_s: [0, 4], start_jitter_s: 10}}}}\n",
        k, x, y0, east ? "east_area" : "west_area", east ? "west_area" : "east_area");
  }
  return y;
}

const Scenario& CachedCorridor(int n, const std::string& robot) {
  static std::map<std::string, Scenario> cache;
  const std::string key = fmt::format("{}-{}", n, robot);
  if (!cache.count(key)) {
    const std::string dir = fmt::format("/tmp/hrisim-bench-crowd-{}", ::getpid());
    std::filesystem::create_directories(dir);
    const std::string path = fmt::format("{}/c{}.yaml", dir, cache.size());
    std::ofstream(path) << CorridorYaml(n, robot);
    cache.emplace(key, LoadScenario(path));
  }
  return cache.at(key);
}

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// A trial of up to 60 s; counters: simulated seconds per second of this thread's CPU time (one
// core; on a shared machine wall time measures the other processes too) and per wall second.
void BM_CrowdCorridorTrial(benchmark::State& state, int n, std::string robot) {
  const Scenario& s = CachedCorridor(n, robot);
  double wall_s = 0, cpu_s = 0, sim_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ThreadCpuSeconds();
    const TrialResult r = RunTrial(s, 1);
    cpu_s += ThreadCpuSeconds() - c0;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim_s += r.sim_time_s;
  }
  state.counters["sim_s"] = sim_s / state.iterations();
  state.counters["x_realtime_cpu"] = sim_s / cpu_s;
  state.counters["x_realtime_wall"] = sim_s / wall_s;
}

// A walled 60 m × 60 m hall (the trial sizes MuJoCo's buffers for the people) with n people of one
// model at 0.5 per m² in two flows crossing it (the `crowds` key) and a hanp robot with the
// context cost model driving through both, 10 s; counters as BM_CrowdCorridorTrial.
const Scenario& CachedHall(int n, const std::string& model) {
  static std::map<std::string, Scenario> cache;
  const std::string key = fmt::format("{}-{}", n, model);
  if (!cache.count(key)) {
    const std::string dir = fmt::format("/tmp/hrisim-bench-crowd-{}", ::getpid());
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/hall.xml") << R"(<mujoco model="hall">
  <compiler angle="radian"/>
  <option timestep="0.002" integrator="implicit"/>
  <size njmax="300" nconmax="150" nstack="300000"/>
  <worldbody>
    <geom name="floor" type="plane" size="30 30 0.1"/>
    <geom name="wall_s" type="box" pos="0 -30 0.5" size="30 0.1 0.5"/>
    <geom name="wall_n" type="box" pos="0 30 0.5" size="30 0.1 0.5"/>
    <geom name="wall_w" type="box" pos="-30 0 0.5" size="0.1 30 0.5"/>
    <geom name="wall_e" type="box" pos="30 0 0.5" size="0.1 30 0.5"/>
  </worldbody>
</mujoco>
)";
    const double width_m = (n / 2) / (0.5 * 50.0);  // each flow's area: n / 2 people, 50 m long
    const std::string path = fmt::format("{}/hall-{}.yaml", dir, key);
    std::ofstream(path) << fmt::format(
        R"(world: hall.xml
models_dir: {0}/models
timing: {{timeout_s: 10}}
agents:
  - {{name: robot, kind: robot, start: [0, -28, 90], goal: [0, 28], limits: {{max_speed_mps: 0.6}},
     controller: {{type: hanp, cost_model: context, cell_size_m: 0.15, replan_rate_hz: 10,
                  velocity_mode: {{type: keep_distance, min_distance_m: 1.3}}}}}}
crowds:
  - {{name: e, count: {1}, area: [[{2}, -25], [-1, 25]], goals: [[[20, -25], [28, 25]], [[-28, -25], [-20, 25]]],
     behaviour: {{type: {3}, cycle: true}}}}
  - {{name: w, count: {1}, area: [[1, -25], [{4}, 25]], goals: [[[-28, -25], [-20, 25]], [[20, -25], [28, 25]]],
     behaviour: {{type: {3}, cycle: true}}}}
)",
        HRISIM_SOURCE_DIR, n / 2, -1 - width_m, model, 1 + width_m);
    cache.emplace(key, LoadScenario(path));
  }
  return cache.at(key);
}

void BM_HallCrowdTrial(benchmark::State& state, std::string model) {
  const Scenario& s = CachedHall(static_cast<int>(state.range(0)), model);
  double cpu_s = 0, sim_s = 0;
  for (auto _ : state) {
    const double c0 = ThreadCpuSeconds();
    const TrialResult r = RunTrial(s, 1);
    cpu_s += ThreadCpuSeconds() - c0;
    sim_s += r.sim_time_s;
  }
  state.counters["sim_s"] = sim_s / state.iterations();
  state.counters["x_realtime_cpu"] = sim_s / cpu_s;
}

// The crowd alone: n members in the corridor, 20 ms steps; per crowd step.
void BM_CrowdStep(benchmark::State& state, bool all_pairs) {
  const int n = static_cast<int>(state.range(0));
  const Scenario& s = CachedCorridor(2, "");
  auto walls = std::make_shared<const ObstacleSegments>(ObstacleSegments::FromWorld(s.world->model()));
  Crowd crowd;
  for (int k = 0; k < n; ++k) {
    CrowdMemberConfig c;
    const bool east = k % 2 == 0;
    // Spread along the corridor (density as in a 20 m corridor with n people).
    c.start = {0.5 + 19.0 * ((k * 0.618) - std::floor(k * 0.618)), -1.7 + 3.4 * ((k * 0.377) - std::floor(k * 0.377)),
               0};
    c.goals_m = {east ? Vec2(22, 0) : Vec2(-2, 0), east ? Vec2(-2, 0) : Vec2(22, 0)};
    c.cycle = true;
    c.goal_jitter_m = {1.2, 1.5};
    c.walls = walls;
    if (all_pairs) c.interaction_range_m = 100;  // every member within range: the all-pairs cost
    crowd.Join(c);
  }
  for (int k = 0; k < n; ++k) {
    Rng rng(MixSeed(1, k));
    crowd.Reset(k, rng);
  }
  double t = 0;
  for (auto _ : state) {
    t += 0.02;
    benchmark::DoNotOptimize(crowd.PoseAt(0, t));
  }
  state.SetItemsProcessed(state.iterations());
}

// n members of one model at a fixed density, 0.5 people per m² on a square lattice of side
// √(2n) m, alternate rows walking east and west across it and back (cycle): every member sees
// the same neighbourhood whatever n, so the cost per person-step should stay flat. Per crowd
// step after 100 steps (2 s) of warm-up; counters: µs per person-step.
void BM_FixedDensityStep(benchmark::State& state, CrowdModel model) {
  const int n = static_cast<int>(state.range(0));
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing_m = std::sqrt(2.0), side_m = per_row * spacing_m;
  Crowd crowd;
  for (int k = 0; k < n; ++k) {
    CrowdMemberConfig c;
    c.model = model;
    const int row = k / per_row, col = k % per_row;
    const double y = row * spacing_m;
    c.start = {(col + 0.5) * spacing_m, y, 0};
    const bool east = row % 2 == 0;
    c.goals_m = {Vec2(east ? side_m + 1 : -1, y), Vec2(east ? -1 : side_m + 1, y)};
    c.cycle = true;
    crowd.Join(c);
  }
  for (int k = 0; k < n; ++k) {
    Rng rng(MixSeed(1, k));
    crowd.Reset(k, rng);
  }
  double t = 0;
  for (int s = 0; s < 100; ++s) benchmark::DoNotOptimize(crowd.PoseAt(0, t += 0.02));
  for (auto _ : state) benchmark::DoNotOptimize(crowd.PoseAt(0, t += 0.02));
  state.counters["us_per_person_step"] =
      benchmark::Counter(1e-6 * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// RVO2's circle swap (van den Berg et al. 2011): n ORCA members 0.8 m apart on a circle, each
// walking to the antipode, hrisim's default ORCA parameters (docs/performance.md puts RVO2's own
// time for the same case beside it). The first 500 steps (10 s), per crowd step.
void BM_OrcaCircleSwapStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double radius_m = 0.8 * n / (2 * kPi);
  Crowd crowd;
  for (int k = 0; k < n; ++k) {
    CrowdMemberConfig c;
    c.model = CrowdModel::kOrca;
    const Vec2 p = radius_m * Heading(2 * kPi * k / n);
    c.start = {p.x(), p.y(), 0};
    c.goals_m = {-p};
    c.speed_sd_mps = 0;
    crowd.Join(c);
  }
  for (int k = 0; k < n; ++k) {
    Rng rng(MixSeed(1, k));
    crowd.Reset(k, rng);
  }
  double t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(crowd.PoseAt(0, t += 0.02));
  state.counters["us_per_person_step"] =
      benchmark::Counter(1e-6 * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK_CAPTURE(BM_CrowdCorridorTrial, sf50_go_to_goal, 50, "{type: go_to_goal}")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_CrowdCorridorTrial, sf50_hanp_context, 50,
                  "{type: hanp, cost_model: context, cell_size_m: 0.15, replan_rate_hz: 10, velocity_mode: {type: "
                  "keep_distance, min_distance_m: 1.3}}")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_CrowdCorridorTrial, sf50_no_robot, 50, "")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_CrowdStep, grid, false)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CrowdStep, all_pairs, true)->Arg(10)->Arg(50)->Arg(200)->Unit(benchmark::kMicrosecond);
// BM_OrcaStep, BM_SocialForceStep, BM_PowerLawStep: the fixed-density crowd.
void BM_OrcaStep(benchmark::State& state) { BM_FixedDensityStep(state, CrowdModel::kOrca); }
void BM_SocialForceStep(benchmark::State& state) { BM_FixedDensityStep(state, CrowdModel::kSocialForce); }
void BM_PowerLawStep(benchmark::State& state) { BM_FixedDensityStep(state, CrowdModel::kPowerLaw); }
BENCHMARK(BM_OrcaStep)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SocialForceStep)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Arg(2000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PowerLawStep)->Arg(50)->Arg(100)->Arg(200)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_HallCrowdTrial, orca_hanp, "orca")->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_HallCrowdTrial, social_force_hanp, "social_force")
    ->Arg(1000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK(BM_OrcaCircleSwapStep)->Arg(50)->Arg(100)->Arg(200)->Arg(250)->Iterations(500)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace hrisim
