// Planners from outside (docs/external-planners.md), on E1's crossing (scenarios/e1-crossing.yaml
// geometry, 20 Hz control):
//   BM_ControlStep/<controller>: one control step of the robot — state out, command in — with the
//     Python example over the process protocol, the C example plugin, and the built-in go_to_goal
//     for scale (issue 15's targets: median ≤ 100 µs Python, ≤ 2 µs C; --jobs 1 means one
//     planner process, one thread). Reported as the median of repetitions.
//   BM_E1Trial/<controller>: one whole E1 trial driven by each, and by the Python example without
//     slowing down, which makes go_to_goal's very trial: that pair's ratio is what the protocol
//     costs a trial at 20 Hz (measured back to back, the machine is shared).
#include <string>

#include <benchmark/benchmark.h>

#include "sim/scenario.h"
#include "sim/trial.h"
#include "test_paths.h"

namespace hrisim {
namespace {

std::string Controller(int which) {
  const std::string src = HRISIM_SOURCE_DIR;
  switch (which) {
    case 0:
      return "{type: external, command: [python3, " + src + "/examples/planners/straight_to_goal.py]}";
    case 1:
      return std::string("{type: plugin, library: ") + HRISIM_EXAMPLE_PLUGIN + "}";
    case 2:
      return "{type: go_to_goal}";
    default:  // the Python example without slowing down: go_to_goal's rule, the same trial to the bit
      return "{type: external, command: [python3, " + src +
             "/examples/planners/straight_to_goal.py], config: {ahead_rad: -1}}";
  }
}

const char* kNames[] = {"python_external", "c_plugin", "go_to_goal", "python_as_go_to_goal"};

const Scenario& Crossing(int which) {
  static Scenario scenarios[4];
  static bool loaded[4] = {false, false, false, false};
  if (!loaded[which]) {
    const std::string src = HRISIM_SOURCE_DIR;
    const std::string path = "/tmp/hrisim-bench-external-" + std::to_string(which) + ".yaml";
    FILE* f = std::fopen(path.c_str(), "w");
    std::fprintf(f, R"(name: bench-external
world: %s/models/worlds/crossing_room.xml
seed: 1
timing: {physics_dt_s: 0.002, control_rate_hz: 20, timeout_s: 120}
agents:
  - {name: robot, kind: robot, model: b21, start: robot_start, goal: robot_goal,
     limits: {max_speed_mps: 0.2, max_accel_mps2: 0.5}, controller: %s}
  - name: interferer
    kind: human
    start: human_start
    behaviour: {type: script, steps: [{move_to: human_goal, speed_mps: 0.2}]}
)",
                 src.c_str(), Controller(which).c_str());
    std::fclose(f);
    scenarios[which] = LoadScenario(path);
    loaded[which] = true;
  }
  return scenarios[which];
}

void BM_ControlStep(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  state.SetLabel(kNames[which]);
  const Scenario& s = Crossing(which);
  Trial trial(s, 1);  // its own robot, begun: the process is up and reset
  std::vector<std::unique_ptr<Agent>> agents = BuildAgents(s);
  Rng rng(1);
  agents[0]->Reset(rng);
  agents[0]->Begin({s.name, 1});
  Perception p = trial.perception();
  p.self = 0;
  for (auto _ : state) {
    p.t_s += 0.05;  // the tracker wants time to pass
    agents[0]->Control(p);
  }
  agents[0]->End("abandoned");
}
BENCHMARK(BM_ControlStep)->DenseRange(0, 2)->Repetitions(5)->ReportAggregatesOnly(true)->Unit(benchmark::kMicrosecond);

void BM_E1Trial(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  state.SetLabel(kNames[which]);
  const Scenario& s = Crossing(which);
  double sim_s = 0;
  for (auto _ : state) {
    const TrialResult r = RunTrial(s, 1);
    if (r.outcome != TrialOutcome::kSuccess) state.SkipWithError(r.message.c_str());
    sim_s += r.sim_time_s;
  }
  state.counters["sim_s_per_trial"] = benchmark::Counter(sim_s, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_E1Trial)->DenseRange(0, 3)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hrisim
