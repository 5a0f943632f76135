// Physics floor and trial overhead (issue 2's targets): steps/s per world, model and integrator,
// and one trial's wall time against pure stepping for the same simulated duration (≤ 1.3×).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "batch/sweep.h"
#include "sim/trial.h"
#include "world/contact_filter.h"
#include "world/integrator.h"
#include "world/sleep.h"
#include "test_paths.h"

namespace hrisim {
namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(HRISIM_SOURCE_DIR) + "/scenarios/go-to-goal/" + name + ".yaml";
}

// "crossing" → scenarios/go-to-goal/crossing.yaml; "e1-crossing:context" → that variant of
// scenarios/e1-crossing.yaml (the real planners).
const Scenario& Cached(const std::string& name) {
  // One parsed scenario per name for the whole benchmark run (the world is read-only).
  static std::map<std::string, Sweep> cache;
  auto it = cache.find(name);
  const std::size_t colon = name.find(':');
  if (it == cache.end()) {
    const std::string path = colon == std::string::npos
                                 ? ScenarioPath(name)
                                 : std::string(HRISIM_SOURCE_DIR) + "/scenarios/" + name.substr(0, colon) + ".yaml";
    it = cache.emplace(name, LoadSweep(path)).first;
  }
  return FindConfiguration(it->second, colon == std::string::npos ? "" : name.substr(colon + 1)).scenario;
}

void BM_MjStep(benchmark::State& state, std::string name) {
  const Scenario& s = Cached(name);
  const mjModel* m = s.world->model();
  mjData* d = mj_makeData(m);
  for (auto _ : state) {
    mj_step(m, d);
    if (d->time > 30.0) {
      state.PauseTiming();
      mj_resetData(m, d);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
  mj_deleteData(d);
}

// Robot models alone in the lab, driving a circle: wheeled vs planar cost, per integrator.
void BM_RobotModelStep(benchmark::State& state, std::string model, Integrator integrator) {
  static std::map<std::string, Scenario> cache;
  if (!cache.count(model)) {
    const std::string dir = "/tmp/hrisim-bench-" + model;
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/s.yaml") << "world: " << HRISIM_SOURCE_DIR << "/models/worlds/lab.xml\nagents:\n"
                                   << "  - {name: r, kind: robot, model: " << model
                                   << ", start: [6, -3], goal: [7, -3], controller: {type: go_to_goal}}\n";
    cache.emplace(model, LoadScenario(dir + "/s.yaml"));
  }
  const Scenario& s = cache.at(model);
  const mjModel* m = s.world->model();
  PhysicsStepper stepper(m, integrator);
  mjData* d = mj_makeData(m);
  for (auto _ : state) {
    CommandBaseVelocity(s.world->agents()[0], d, 0.3, 0.2);
    stepper.Step(d);
  }
  state.SetItemsProcessed(state.iterations());
  mj_deleteData(d);
}

// E2b's two wheeled B21 driving curves in the room with the table, with the box midphase
// (world/contact_filter.h) and with MuJoCo's own filter only: the walls' and the table's share.
void BM_CurvedRoomStep(benchmark::State& state, bool midphase) {
  const Scenario& s = Cached("e2b-curved-room:A");
  const mjModel* m = s.world->model();
  PhysicsStepper stepper(m, s.timing.integrator);
  const mjfConFilt saved = mjcb_contactfilter;
  mjcb_contactfilter = midphase ? &BoxMidphaseFilter : nullptr;
  mjData* d = mj_makeData(m);
  for (auto _ : state) {
    for (const AgentHandle& h : s.world->agents()) CommandBaseVelocity(h, d, 0.2, 0.1);
    stepper.Step(d);
    if (d->time > 20.0) {
      state.PauseTiming();
      mj_resetData(m, d);
      state.ResumeTiming();
    }
  }
  mjcb_contactfilter = saved;
  state.SetItemsProcessed(state.iterations());
  mj_deleteData(d);
}

// The same physics inputs (servo targets, mocap poses) replayed with bare steps of the
// scenario's integrator and sleeping items: the difference to the trial's wall time is
// everything hrisim adds (perception, control, metrics).
void BM_TrialVsPureStepping(benchmark::State& state, std::string name) {
  using Clock = std::chrono::steady_clock;
  const Scenario& s = Cached(name);
  const mjModel* m = s.world->model();
  std::vector<mjtNum> inputs;  // per step: ctrl then mocap_pos then mocap_quat
  const int width = m->nu + 7 * m->nmocap;
  {
    Trial capture(s, 1);
    while (!capture.finished()) {
      capture.Step();
      const mjData* d = capture.data();
      inputs.insert(inputs.end(), d->ctrl, d->ctrl + m->nu);
      inputs.insert(inputs.end(), d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
      inputs.insert(inputs.end(), d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
    }
  }
  const long steps = static_cast<long>(inputs.size()) / width;
  double trial_s = 0.0, pure_s = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const TrialResult r = RunTrial(s, 1);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(r.sim_time_s);
    // The trial's own physics: its integrator and its sleeping items (a per-trial model).
    ItemSleep sleep(*s.world, SleepConfig{.enabled = s.timing.sleeping_items});
    mjData* d = mj_makeData(sleep.model());
    PhysicsStepper stepper(sleep.model(), s.timing.integrator);
    const auto t2 = Clock::now();
    for (long i = 0; i < steps; ++i) {
      const mjtNum* in = inputs.data() + i * width;
      std::copy(in, in + m->nu, d->ctrl);
      std::copy(in + m->nu, in + m->nu + 3 * m->nmocap, d->mocap_pos);
      std::copy(in + m->nu + 3 * m->nmocap, in + width, d->mocap_quat);
      sleep.BeforeStep(d);
      stepper.Step(d);
      sleep.AfterStep(d);
    }
    const auto t3 = Clock::now();
    mj_deleteData(d);
    trial_s += std::chrono::duration<double>(t1 - t0).count();
    pure_s += std::chrono::duration<double>(t3 - t2).count();
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["trial_ms"] = 1e3 * trial_s / state.iterations();
  state.counters["pure_step_ms"] = 1e3 * pure_s / state.iterations();
  state.counters["trial_over_pure"] = trial_s / pure_s;
}

// Whole trials of a thesis experiment, one per configuration (variant × sweep point) with the
// sweep's seeds: trials per second and the real-time factor (simulated s per wall s) on one
// core, the figures `hrisim reproduce` prints per experiment over all its workers
// (docs/performance.md#the-benchmark).
void BM_ExperimentTrials(benchmark::State& state, std::string id) {
  static std::map<std::string, Sweep> sweeps;
  if (!sweeps.count(id)) {
    SweepOverrides one;
    one.trials = 1;
    sweeps.emplace(id, LoadSweep(std::string(HRISIM_SOURCE_DIR) + "/scenarios/" + id + ".yaml", one));
  }
  const Sweep& sweep = sweeps.at(id);
  double sim_s = 0.0, trials = 0.0;
  for (auto _ : state)
    for (const TrialSpec& t : ListTrials(sweep)) {
      const TrialResult r = RunTrial(sweep.configurations[t.configuration].scenario, t.seed);
      sim_s += r.sim_time_s;
      trials += 1.0;
    }
  state.counters["trials_per_s"] = benchmark::Counter(trials, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_MjStep, crossing, "crossing");
BENCHMARK_CAPTURE(BM_MjStep, corridor, "corridor");
BENCHMARK_CAPTURE(BM_MjStep, curved_room, "curved-room");
BENCHMARK_CAPTURE(BM_MjStep, kitchen, "kitchen");
BENCHMARK_CAPTURE(BM_MjStep, lab, "lab");
BENCHMARK_CAPTURE(BM_RobotModelStep, b21_implicit, "b21", Integrator::kImplicit);
BENCHMARK_CAPTURE(BM_RobotModelStep, b21_implicitfast, "b21", Integrator::kImplicitFast);
BENCHMARK_CAPTURE(BM_RobotModelStep, b21_planar_implicit, "b21_planar", Integrator::kImplicit);
BENCHMARK_CAPTURE(BM_RobotModelStep, b21_planar_implicitfast, "b21_planar", Integrator::kImplicitFast);
BENCHMARK_CAPTURE(BM_CurvedRoomStep, midphase, true);
BENCHMARK_CAPTURE(BM_CurvedRoomStep, mujoco_filter_only, false);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, crossing, "crossing")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, kitchen, "kitchen")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, lab, "lab")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, e1_static, "e1-crossing:static")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, e1_context, "e1-crossing:context")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TrialVsPureStepping, e5_context, "e5-lab-crossing:context")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExperimentTrials, e1, "e1-crossing")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExperimentTrials, e2a, "e2a-corridor")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExperimentTrials, e2b, "e2b-curved-room")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExperimentTrials, e3, "e3-kitchen")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ExperimentTrials, e4, "e4-opportunism")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace hrisim
